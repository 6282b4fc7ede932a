// A divergence found on some ranks is raised on all of them, with the lowest failing
// rank's message, and nothing is raised when no rank fails (CollectiveFailure.hpp). Run on
// 1 and 2 ranks: on 1 rank the last rank is rank 0.
#include <gtest/gtest.h>
#include <mpi.h>

#include <string>

#include "CollectiveFailure.hpp"

namespace slosh6 {
namespace {

int commRank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int commSize() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

/// The message every rank gets when `fails(rank)` decides which ranks throw "rank R".
std::string raisedMessage(bool (*fails)(int rank, int size)) {
  try {
    divergesTogether(MPI_COMM_WORLD, [&] {
      if (fails(commRank(), commSize())) {
        throw DivergenceError("rank " + std::to_string(commRank()));
      }
    });
  } catch (const DivergenceError& e) {
    return e.what();
  }
  return "none";
}

TEST(CollectiveFailure, OneRankFailingStopsEvery) {
  const std::string last = "rank " + std::to_string(commSize() - 1);
  EXPECT_EQ(raisedMessage([](int rank, int size) { return rank == size - 1; }), last);
}

TEST(CollectiveFailure, LowestFailingRankSpeaks) {
  EXPECT_EQ(raisedMessage([](int, int) { return true; }), "rank 0");
}

TEST(CollectiveFailure, NoFailureRaisesNothing) {
  EXPECT_EQ(raisedMessage([](int, int) { return false; }), "none");
}

}  // namespace
}  // namespace slosh6
