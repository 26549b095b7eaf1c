#pragma once
// The processes of one run: this process alone, or the ranks of an MPI job (when built with ACDA_WITH_MPI
// and started by mpirun). A study's realisations are split into consecutive blocks of seeds, one per rank;
// every rank gets every rank's results (all-gather), merges them in seed order -- the same tables as a run
// on one machine -- and only rank 0 writes files and prints.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace acda::app {

/// MPI_Init / MPI_Finalize around main() when built with MPI; nothing otherwise.
class ProcessSession {
 public:
  ProcessSession(int& argc, char**& argv);
  ~ProcessSession();
  ProcessSession(const ProcessSession&) = delete;
  ProcessSession& operator=(const ProcessSession&) = delete;
};

int process_rank();   ///< 0 without MPI
int process_count();  ///< 1 without MPI
inline bool is_root_process() {
  return process_rank() == 0;
}

/// Every rank's `mine`, in rank order, on every rank.
std::vector<std::string> all_gather(const std::string& mine);

/// This rank's block of `realizations` consecutive seeds from `first_seed`: [first, first + count); count
/// may be 0 when there are more ranks than realisations.
struct SeedBlock {
  std::uint64_t first_seed = 1;
  int count = 0;
};
SeedBlock seed_block(std::uint64_t first_seed, int realizations, int rank, int ranks);

/// Runs `run` on this rank's block, gathers every rank's result (through `to_text` / `from_text`) and
/// merges them in seed order. With one process: run(first_seed, realizations) itself.
template <class Result>
Result spread_over_processes(std::uint64_t first_seed, int realizations,
                             const std::function<Result(std::uint64_t first_seed, int count)>& run,
                             const std::function<std::string(const Result&)>& to_text,
                             const std::function<Result(const std::string&)>& from_text,
                             const std::function<Result(std::vector<Result>)>& merge) {
  if (process_count() == 1)
    return run(first_seed, realizations);
  const SeedBlock block = seed_block(first_seed, realizations, process_rank(), process_count());
  std::optional<Result> mine;
  if (block.count > 0)
    mine = run(block.first_seed, block.count);
  const std::vector<std::string> texts = all_gather(mine ? to_text(*mine) : std::string());
  std::vector<Result> parts;  // in rank order, which is seed order; this rank's own keeps its trace
  for (std::size_t rank = 0; rank < texts.size(); ++rank) {
    if (static_cast<int>(rank) == process_rank() && mine)
      parts.push_back(std::move(*mine));
    else if (!texts[rank].empty())
      parts.push_back(from_text(texts[rank]));
  }
  return merge(std::move(parts));
}

/// spread_over_processes of a study whose options `spec` have first_seed and realizations: `run` is given a
/// copy of them for this rank's block of seeds.
template <class Result, class Spec, class Run>
Result spread_seed_blocks(const Spec& spec, const Run& run,
                          const std::function<std::string(const Result&)>& to_text,
                          const std::function<Result(const std::string&)>& from_text,
                          const std::function<Result(std::vector<Result>)>& merge) {
  return spread_over_processes<Result>(
      spec.first_seed, spec.realizations,
      [&](std::uint64_t first_seed, int count) {
        Spec block = spec;
        block.first_seed = first_seed;
        block.realizations = count;
        return run(block);
      },
      to_text, from_text, merge);
}

}  // namespace acda::app
