#include "output_number.hpp"

#include <charconv>
#include <cstdarg>
#include <cstdio>

namespace acda::app {

std::string number_text(double value) {
  char buffer[32];  // the longest shortest form of a double is 24 characters
  const std::to_chars_result end = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, end.ptr);
}

std::string format_text(const char* pattern, ...) {
  char text[512];
  va_list arguments;
  va_start(arguments, pattern);
  std::vsnprintf(text, sizeof text, pattern, arguments);
  va_end(arguments);
  return text;
}

}  // namespace acda::app
