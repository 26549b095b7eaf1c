#pragma once
// Realisations in parallel on the machine's cores. Every study builds its realisation r from its seed alone
// and writes its result into slot r, so a study's tables are the same, bit for bit, whatever the number of
// jobs and whatever order the threads finish in.
#include <functional>
#include <string>

namespace acda::sim {

/// The number of jobs `requested` means: itself when >= 1; all hardware threads when 0 (at least 1).
/// Throws acda::InvalidArgument naming `key` when negative.
int resolve_jobs(int requested, const std::string& key = "jobs");

/// Called after each completed task, from one thread at a time: (completed, total).
using IndexProgress = std::function<void(int completed, int total)>;

/// Calls task(i) for every i in [0, count) on min(jobs, count) threads (jobs as resolve_jobs). Each i runs
/// exactly once; the tasks must share no mutable state. The first exception a task throws is rethrown here
/// once every thread has stopped (the remaining tasks are skipped).
void for_each_index(int count, int jobs, const std::function<void(int index)>& task,
                    const IndexProgress& progress = {});

}  // namespace acda::sim
