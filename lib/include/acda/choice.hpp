#pragma once
// Typed choices: every option that picks one of a fixed set of forms is an enum, with one table of names per
// enum (as Ceres' types.h): the one place its text is read and written. A config file, a command line or a
// Python dict names the form; parse_choice turns the name into the enum or refuses it, listing the names.
//
// To make an enum a choice, specialise ChoiceNames next to it:
//   template <> struct ChoiceNames<WindowPolicy> {
//     static constexpr std::pair<WindowPolicy, std::string_view> entries[] = {
//         {WindowPolicy::kHeld, "held"}, {WindowPolicy::kTrackOptimum, "track"}};
//   };
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acda/error.hpp"

namespace acda {

/// Specialised for each choice enum with `entries`: every enumerator with its one name.
template <class Enum>
struct ChoiceNames;

template <class Enum>
concept Choice = requires {
  ChoiceNames<Enum>::entries;
};

/// The names of every form, in the table's order.
template <Choice Enum>
std::vector<std::string> choice_names() {
  std::vector<std::string> names;
  for (const auto& [value, name] : ChoiceNames<Enum>::entries)
    names.emplace_back(name);
  return names;
}

/// "a, b, c": the names joined, for messages.
inline std::string joined_names(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// The name of `value`. An enumerator missing from the table is a programming error: "?".
template <Choice Enum>
std::string_view choice_text(Enum value) {
  for (const auto& [entry, name] : ChoiceNames<Enum>::entries)
    if (entry == value)
      return name;
  return "?";
}

/// The form named `text`. Throws InvalidArgument(field, "\"text\"", "must be one of <names>").
template <Choice Enum>
Enum parse_choice(const std::string& field, std::string_view text) {
  for (const auto& [value, name] : ChoiceNames<Enum>::entries)
    if (name == text)
      return value;
  throw InvalidArgument(field, "\"" + std::string(text) + "\"",
                        "must be one of " + joined_names(choice_names<Enum>()));
}

}  // namespace acda
