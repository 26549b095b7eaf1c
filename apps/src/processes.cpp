#include "processes.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef ACDA_HAVE_MPI
#include <mpi.h>
#endif

namespace acda::app {

#ifdef ACDA_HAVE_MPI

namespace {

/// Started by mpirun (OpenMPI's or a PMI launcher's environment)? A plain `acda ...` then never starts MPI:
/// no MPI cost for one process, and no MPI runtime under the sanitizers of the test build.
bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

bool mpi_running() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized != 0 && finalized == 0;
}

}  // namespace

ProcessSession::ProcessSession(int& argc, char**& argv) {
  if (launched_by_mpirun())
    MPI_Init(&argc, &argv);
}

ProcessSession::~ProcessSession() {
  if (mpi_running())
    MPI_Finalize();
}

int process_rank() {
  int rank = 0;
  if (mpi_running())
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int process_count() {
  int size = 1;
  if (mpi_running())
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

std::vector<std::string> all_gather(const std::string& mine) {
  const int ranks = process_count();
  const int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD);
  long total = 0;
  for (int r = 0; r < ranks; ++r) {
    offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += lengths[static_cast<std::size_t>(r)];
  }
  if (total > 2147483647L)
    throw std::runtime_error("all_gather: more than 2 GiB of results");
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Allgatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                 MPI_COMM_WORLD);
  std::vector<std::string> texts;
  for (int r = 0; r < ranks; ++r)
    texts.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                               static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
  return texts;
}

#else

ProcessSession::ProcessSession(int&, char**&) {}
ProcessSession::~ProcessSession() = default;
int process_rank() {
  return 0;
}
int process_count() {
  return 1;
}
std::vector<std::string> all_gather(const std::string& mine) {
  return {mine};
}

#endif

SeedBlock seed_block(std::uint64_t first_seed, int realizations, int rank, int ranks) {
  const auto begin = static_cast<long>(realizations) * rank / ranks;
  const auto end = static_cast<long>(realizations) * (rank + 1) / ranks;
  return {first_seed + static_cast<std::uint64_t>(begin), static_cast<int>(end - begin)};
}

}  // namespace acda::app
