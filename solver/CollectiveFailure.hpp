#pragma once
/*
 * CollectiveFailure: a DivergenceError raised by some ranks of a communicator, raised on
 * all of them.
 *
 * A kernel that finds the flow unphysical in the cells it owns (a control volume emptied
 * by its mass flux) throws on that rank alone; the other ranks would go on to the next
 * collective call and wait there for ever. divergesTogether runs the work, then every rank
 * learns by one reduction whether any rank threw, and all throw the message of the lowest
 * rank that did (the cause, from the rank that saw it).
 */
#include <mpi.h>

#include <optional>
#include <string>

#include "core/Errors.hpp"

namespace slosh6 {

/// Throw, on every rank of comm, the message of the lowest rank whose `failure` is set.
void raiseIfAnyFailed(MPI_Comm comm, const std::optional<std::string>& failure);

/// Run work(); a DivergenceError it throws on any rank is thrown on every rank.
template <class Work>
void divergesTogether(MPI_Comm comm, Work&& work) {
  std::optional<std::string> failure;
  try {
    work();
  } catch (const DivergenceError& e) {
    failure = e.what();
  }
  raiseIfAnyFailed(comm, failure);
}

}  // namespace slosh6
