#pragma once
// Numbers as text for output files: the shortest text that reads back to the same double.
#include <string>

namespace acda::app {

/// std::to_chars' shortest round-trip form: 0.1 -> "0.1", 5.8e9 -> "5.8e+09", 45 -> "45".
std::string number_text(double value);

/// printf's `pattern` applied to the arguments, for text people read ("%.3f" of a mean); at most 511
/// characters.
std::string format_text(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

}  // namespace acda::app
