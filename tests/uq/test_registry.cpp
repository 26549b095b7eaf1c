// The registry of components (acda/registry.hpp) and typed choices (acda/choice.hpp): names in, the same
// factory out; unknown names refused listing the known ones; a second registration refused; a name left out
// of the build answering why.
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "acda/choice.hpp"
#include "acda/registry.hpp"

namespace acda {
namespace {

using IntRegistry = Registry<std::function<int()>>;

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  return "(nothing thrown)";
}

TEST(Registry, GivesBackTheFactoryRegisteredUnderAName) {
  IntRegistry registry("number");
  registry.add("one", "the number 1", [] { return 1; });
  registry.add("two", "the number 2", [] { return 2; });
  EXPECT_EQ(registry.factory("field", "one")(), 1);
  EXPECT_EQ(registry.factory("field", "two")(), 2);
  EXPECT_TRUE(registry.contains("two"));
  EXPECT_FALSE(registry.contains("three"));
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"one", "two"}));  // in registration order
}

TEST(Registry, RefusesAnUnknownNameListingTheKnownOnes) {
  IntRegistry registry("number");
  registry.add("one", "the number 1", [] { return 1; });
  registry.add("two", "the number 2", [] { return 2; });
  EXPECT_EQ(message_of([&] { registry.factory("control.number", "three"); }),
            "control.number = \"three\": must be one of one, two");
}

TEST(Registry, RefusesASecondRegistrationOfAName) {
  IntRegistry registry("number");
  registry.add("one", "the number 1", [] { return 1; });
  const std::string message = message_of([&] { registry.add("one", "another 1", [] { return 11; }); });
  EXPECT_NE(message.find("number one"), std::string::npos) << message;
  EXPECT_NE(message.find("registered once"), std::string::npos) << message;
  EXPECT_EQ(registry.factory("field", "one")(), 1);  // the first stays
  registry.add_unavailable("left-out", "not built", "built without it");
  EXPECT_THROW(registry.add("left-out", "now built", [] { return 0; }), InvalidArgument);
}

TEST(Registry, RefusesAnEmptyNameAnEmptyFactoryAndAnEmptyReason) {
  IntRegistry registry("number");
  EXPECT_THROW(registry.add("", "no name", [] { return 0; }), InvalidArgument);
  EXPECT_THROW(registry.add("none", "no factory", {}), InvalidArgument);
  EXPECT_THROW(registry.add_unavailable("gone", "no reason", ""), InvalidArgument);
  EXPECT_TRUE(registry.entries().empty());
}

TEST(Registry, ANameLeftOutOfTheBuildSaysWhyAndIsNotListedAsAvailable) {
  IntRegistry registry("number");
  registry.add("one", "the number 1", [] { return 1; });
  registry.add_unavailable("big", "a big number", "built without big numbers");
  EXPECT_FALSE(registry.contains("big"));
  EXPECT_EQ(registry.names(), std::vector<std::string>{"one"});
  ASSERT_EQ(registry.entries().size(), 2u);
  EXPECT_FALSE(registry.entries()[1].available());
  EXPECT_EQ(message_of([&] { registry.factory("field", "big"); }),
            "field = \"big\": is not available in this build (built without big numbers)");
}

enum class Colour { kRed, kGreen };

}  // namespace

template <>
struct ChoiceNames<Colour> {
  static constexpr std::pair<Colour, std::string_view> entries[] = {{Colour::kRed, "red"},
                                                                    {Colour::kGreen, "green"}};
};

namespace {

TEST(Choice, ReadsAndWritesTheOneNameOfEachForm) {
  for (const Colour colour : {Colour::kRed, Colour::kGreen})
    EXPECT_EQ(parse_choice<Colour>("colour", choice_text(colour)), colour);
  EXPECT_EQ(choice_text(Colour::kGreen), "green");
  EXPECT_EQ(choice_names<Colour>(), (std::vector<std::string>{"red", "green"}));
}

TEST(Choice, RefusesAnUnknownNameListingTheKnownOnes) {
  EXPECT_EQ(message_of([] { parse_choice<Colour>("paint.colour", "blue"); }),
            "paint.colour = \"blue\": must be one of red, green");
  EXPECT_THROW(parse_choice<Colour>("paint.colour", "Red"), InvalidArgument);  // names are exact
}

}  // namespace
}  // namespace acda
