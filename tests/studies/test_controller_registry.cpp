// The registry of antenna controllers: Table II's rows by name, a user's controller run beside the
// library's.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "acda/studies/table2.hpp"

namespace acda::studies {
namespace {

/// A user's controller: the antenna held on the world heading it starts with.
class WorldHoldController final : public control::AntennaController {
 public:
  std::string name() const override { return "world-hold"; }
  double command(const control::ControllerInput& input) override {
    return control::hold_world_heading_rate(input);
  }
};

TEST(ControllerRegistry, HoldsTheLibrarysControllers) {
  for (const char* name : {"oracle", "learned-rssi", "learned-fused", "gps-alignment", "hold"})
    EXPECT_TRUE(controller_registry().contains(name)) << name;
  EXPECT_EQ(table2_controllers(),
            (std::vector<std::string>{"oracle", "learned-rssi", "learned-fused", "gps-alignment"}));
}

TEST(ControllerRegistry, AnUnknownOrRepeatedNameIsRefused) {
  try {
    controller_arms({"oracle", "lead-pursuit"}, ControlSettings{});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "table2.controllers");
    EXPECT_NE(std::string(error.what()).find("must be one of oracle, learned-rssi"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(controller_arms({"oracle", "oracle"}, ControlSettings{}), InvalidArgument);
  EXPECT_THROW(controller_registry().add(
                   "oracle", "again",
                   [](const ControllerRequest&) { return std::make_unique<WorldHoldController>(); }),
               InvalidArgument);
}

TEST(ControllerRegistry, AUsersControllerRunsInTableTwoBesideTheLibrarys) {
  controller_registry().add("world-hold", "the antenna held on its world heading",
                            [](const ControllerRequest&) { return std::make_unique<WorldHoldController>(); });
  Table2Spec spec;
  spec.controllers = {"oracle", "world-hold", "gps-alignment"};
  spec.realizations = 3;
  const sim::ExperimentResult result = run_table2(sim::Scenario{}, spec);
  ASSERT_EQ(result.arms, spec.controllers);
  // The oracle is the upper limit of every controller on every seed (paired).
  for (const char* name : {"world-hold", "gps-alignment"}) {
    const std::size_t arm = result.arm_index(name);
    for (std::size_t r = 0; r < result.seeds.size(); ++r)
      EXPECT_GE(result.metrics[0][r].rssi_true_mean_dbm, result.metrics[arm][r].rssi_true_mean_dbm) << name;
  }
}

}  // namespace
}  // namespace acda::studies
