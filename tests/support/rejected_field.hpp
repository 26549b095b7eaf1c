#pragma once
// The field an options check rejects: the tests of each validate() compare it with the field they broke.
#include <string>
#include <utility>

#include "acda/error.hpp"

namespace acda::testing_support {

/// Runs `check`; the field of the acda::InvalidArgument it throws, or "" when it throws none.
template <class Check>
std::string rejected_field(Check&& check) {
  try {
    std::forward<Check>(check)();
  } catch (const InvalidArgument& e) {
    return e.field();
  }
  return "";
}

}  // namespace acda::testing_support
