#include "output_number.hpp"

#include <charconv>

namespace acda::app {

std::string number_text(double value) {
  char buffer[32];  // the longest shortest form of a double is 24 characters
  const std::to_chars_result end = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, end.ptr);
}

}  // namespace acda::app
