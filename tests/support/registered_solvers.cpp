// Every test of this suite sees the solver back-ends by name, as the acda executable does.
#include <gtest/gtest.h>

#include "acda/solvers/register.hpp"

namespace {

class RegisteredSolvers : public ::testing::Environment {
 public:
  void SetUp() override { acda::solvers::register_solvers(); }
};

[[maybe_unused]] ::testing::Environment* const kRegisteredSolvers =
    ::testing::AddGlobalTestEnvironment(new RegisteredSolvers);

}  // namespace
