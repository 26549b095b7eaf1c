#pragma once
// Counts bounded by what the machine can hold: a count the user gives (steps, particles, samples) is refused,
// naming its key, when what it allocates would not fit in the machine's physical memory, before any work; and
// a block of seeds that would wrap past 2^64 - 1.
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "acda/error.hpp"
#include "acda/require.hpp"

namespace acda {

/// Seeds first_seed, first_seed + 1, ..., first_seed + count - 1 (count >= 1) are all below 2^64: throws
/// acda::InvalidArgument naming `field` (the first seed's) when the last would wrap past 2^64 - 1.
inline void require_seed_range(const std::string& field, std::uint64_t first_seed, long long count) {
  constexpr std::uint64_t kLast = ~std::uint64_t{0};
  if (count >= 1 && first_seed > kLast - static_cast<std::uint64_t>(count - 1))
    throw InvalidArgument(field, std::to_string(first_seed),
                          "with " + std::to_string(count) +
                              " realisations the last seed would pass 2^64 - 1 = " + std::to_string(kLast) +
                              ": at most " + std::to_string(kLast - static_cast<std::uint64_t>(count - 1)));
}

/// The machine's physical memory in bytes (sysconf); 0 when the system does not say.
inline double machine_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

/// "1.5 GiB"
inline std::string gibibytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GiB", bytes / 1073741824.0);
  return text;
}

/// Throws acda::InvalidArgument naming `field` (whose value is `count`) when count * bytes_each, the memory
/// `what` takes, exceeds the machine's physical memory. Does nothing where the memory is unknown.
inline void require_fits_in_memory(const std::string& field, double count, double bytes_each,
                                   const std::string& what) {
  const double memory = machine_memory_bytes(), needed = count * bytes_each;
  if (memory > 0.0 && !(needed <= memory))
    throw InvalidArgument(field, to_text(count),
                          what + " would take about " + gibibytes(needed) + ", more than this machine's " +
                              gibibytes(memory) + " of memory");
}

}  // namespace acda
