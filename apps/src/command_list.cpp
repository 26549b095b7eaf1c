// `acda list`: every registered component, one line each, by kind (the library's own, the solver back-ends
// of this build, and those left out of it, marked).
#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "acda/control/optimizer_registry.hpp"
#include "acda/learning/fitter_registry.hpp"
#include "acda/model/maneuver_process.hpp"
#include "acda/sim/estimation_study.hpp"
#include "acda/sim/network_predictor.hpp"
#include "acda/studies/table2.hpp"
#include "acda/uq/backend_registry.hpp"
#include "commands.hpp"

namespace acda::app {

namespace {

template <class Registry>
void print_registry(std::ostream& out, const Registry& registry, const std::string& used_by) {
  const auto entries = registry.entries();
  std::size_t width = 0;
  for (const auto& entry : entries)
    width = std::max(width, entry.name.size());
  const std::string& kind = registry.kind();
  out << kind << (kind.ends_with('s') ? "es (" : "s (") << used_by << "):\n";
  for (const auto& entry : entries) {
    out << "  " << entry.name << std::string(width - entry.name.size() + 2, ' ') << entry.description;
    if (!entry.available())
      out << " [not available in this build: " << entry.unavailable_reason << "]";
    out << "\n";
  }
}

/// A kind `acda list` shows: the name a user types, and how it prints.
struct ListedKind {
  std::string name;
  std::function<void(std::ostream&)> print;
};

const std::vector<ListedKind>& listed_kinds() {
  static const std::vector<ListedKind> kinds = {
      {"backends",
       [](std::ostream& out) {
         print_registry(out, uq::backend_registry(), "control.backend; acda uq compare");
       }},
      {"fitters",
       [](std::ostream& out) {
         print_registry(out, learning::fitter_registry(), "control.fitter; acda compare-solvers");
       }},
      {"optimizers",
       [](std::ostream& out) {
         print_registry(out, control::optimizer_registry(), "control.optimizer; acda compare-solvers");
       }},
      {"estimators",
       [](std::ostream& out) {
         print_registry(out, sim::remote_estimator_registry(), "Table I: acda estimate");
       }},
      {"controllers",
       [](std::ostream& out) {
         print_registry(out, studies::controller_registry(), "Table II: acda control");
       }},
      {"processes",
       [](std::ostream& out) {
         print_registry(out, model::maneuver_process_registry(), "uavN.mobility.process");
       }},
      {"network-predictors",
       [](std::ostream& out) {
         print_registry(out, sim::network_predictor_registry(), "acda network --predictors");
       }},
  };
  return kinds;
}

}  // namespace

void add_list_command(CLI::App& app) {
  auto kind = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "list",
      "List every registered component by kind (uncertainty backends, environment fitters, policy "
      "optimizers, remote estimators, antenna controllers, maneuver processes, network predictors), one line "
      "each: the names a "
      "config file or a "
      "study can use");
  std::vector<std::string> names;
  for (const ListedKind& listed : listed_kinds())
    names.push_back(listed.name);
  command->add_option("kind", *kind, "Only this kind")->check(CLI::IsMember(names));
  command->callback([kind] {
    bool first = true;
    for (const ListedKind& listed : listed_kinds()) {
      if (!kind->empty() && *kind != listed.name)
        continue;
      std::cout << (first ? "" : "\n");
      listed.print(std::cout);
      first = false;
    }
  });
}

}  // namespace acda::app
