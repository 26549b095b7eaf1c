#pragma once
// The kinds of value a config key can hold, and how each is read from TOML and written back.
// A new kind of value: add an alternative to ConfigField and its branch in config_value.cpp.
#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <toml++/toml.h>

#include "acda/choice.hpp"
#include "acda/model/gps.hpp"
#include "acda/model/maneuver_process.hpp"
#include "acda/model/mobility.hpp"
#include "acda/model/pan_tilt.hpp"

namespace acda::app {

/// A field of a typed choice (acda/choice.hpp), any enum: a TOML string, one of the enum's names.
class ChoiceField {
 public:
  template <Choice Enum>
  explicit ChoiceField(Enum* field)
      : text_([field] { return std::string(choice_text(*field)); }),
        set_([field](const std::string& key, const std::string& name) {
          *field = parse_choice<Enum>(key, name);
        }),
        names_(choice_names<Enum>()) {}
  std::string text() const { return text_(); }
  /// Sets the field to the form `name`; throws InvalidArgument(key, name, the names) for another name.
  void set(const std::string& key, const std::string& name) const { set_(key, name); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::function<std::string()> text_;
  std::function<void(const std::string&, const std::string&)> set_;
  std::vector<std::string> names_;
};

/// The field a config key refers to, inside a Config.
///   double*                    a TOML float or integer
///   int*                       a TOML integer
///   model::UavState*           [x_m, y_m, heading_rad]
///   std::vector<TimeWindow>*   [[begin_s, end_s], ...]
///   std::vector<Pointing>*     [[azimuth_rad, elevation_rad], ...]
///   std::string*               a TOML string (the name of a registered component: a solver, a backend)
///   ChoiceField                a TOML string, one of a typed choice's names (a form, a policy)
///   DistributionPointer*       a TOML string, a uq::parse_distribution spec ("beta:2,5,10,15"); "": none
///   ManeuverProcessPointer*    a TOML string, the name of a registered maneuver process ("smooth-turn")
using DistributionPointer = std::shared_ptr<const uq::Distribution>;
using ManeuverProcessPointer = std::shared_ptr<const model::ManeuverProcess>;
using ConfigField = std::variant<double*, int*, model::UavState*, std::vector<model::TimeWindow>*,
                                 std::vector<model::Pointing>*, std::string*, ChoiceField,
                                 DistributionPointer*, ManeuverProcessPointer*>;

/// Reads `node` into `field`. Throws acda::InvalidArgument(key, the node as TOML text, the expected kind)
/// when the node has the wrong type or shape; ranges are checked later, by the structs' validate().
void read_config_value(const toml::node& node, const std::string& key, ConfigField field);

/// Inserts the field's value into `table` under the bare key `leaf`.
void write_config_value(toml::table& table, const std::string& leaf, ConfigField field);

/// A node in TOML syntax, numbers in their shortest exact form: 0.1, 45.0, "fast", [1, 2.5], [[10.0, 20.0]].
/// For printing the configuration and for messages.
std::string toml_text(const toml::node& node);

}  // namespace acda::app
