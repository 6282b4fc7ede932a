#include "CollectiveFailure.hpp"

#include <vector>

namespace slosh6 {

void raiseIfAnyFailed(MPI_Comm comm, const std::optional<std::string>& failure) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int first = failure ? rank : size;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  int length = rank == first ? static_cast<int>(failure->size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  std::vector<char> text(static_cast<std::size_t>(length));
  if (rank == first) text.assign(failure->begin(), failure->end());
  MPI_Bcast(text.data(), length, MPI_CHAR, first, comm);
  throw DivergenceError(std::string(text.begin(), text.end()));
}

}  // namespace slosh6
