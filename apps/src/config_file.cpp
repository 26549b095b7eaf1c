#include "config_file.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include "acda/error.hpp"
#include "config_error.hpp"

namespace acda::app {
namespace {

InvalidArgument unknown_key(const std::string& key, const toml::node& node) {
  std::string allowed = "unknown key";
  const std::vector<std::string> similar = similar_config_keys(key);
  for (std::size_t i = 0; i < similar.size(); ++i)
    allowed += (i == 0 ? "; did you mean " : " or ") + similar[i];
  return InvalidArgument(key, toml_text(node),
                         allowed + (similar.empty() ? "" : "?") + " (`acda config` lists every key)");
}

InvalidArgument unknown_table(const std::string& table) {
  std::string allowed = "unknown table";
  const std::vector<std::string> similar = similar_config_tables(table);
  for (std::size_t i = 0; i < similar.size(); ++i)
    allowed += (i == 0 ? "; did you mean [" : " or [") + similar[i] + "]";
  return InvalidArgument(
      table, "a table",
      allowed + (similar.empty() ? "" : "?") + " (`acda config` lists every table and key)");
}

// Reads every key of `table` (whose own dotted name is `prefix`) into `config`.
void read_table(const toml::table& table, const std::string& prefix, Config& config) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix + std::string(name.str());
    if (const ConfigKey* known = find_config_key(key)) {
      read_config_value(node, key, known->field(config));
    } else if (is_config_table(key)) {
      const toml::table* keys = node.as_table();
      if (keys == nullptr)
        throw InvalidArgument(key, toml_text(node), "must be a table of the keys " + key + ".*");
      read_table(*keys, key + ".", config);
    } else if (node.is_table()) {
      throw unknown_table(key);
    } else {
      throw unknown_key(key, node);
    }
  }
}

// The line where `key` stands in the document, if it is there. A field inside a value
// ("uav1.gps.denied_windows[0].begin_s") stands where that element of the array does.
std::optional<int> line_of(const toml::table& document, const std::string& key) {
  const toml::node* node = toml::at_path(document, key).node();
  if (node == nullptr && key.find(']') != std::string::npos)
    node = toml::at_path(document, key.substr(0, key.rfind(']') + 1)).node();
  if (node == nullptr || node->source().begin.line == 0)
    return std::nullopt;
  return static_cast<int>(node->source().begin.line);
}

std::string line_text(std::string_view text, int line) {
  std::istringstream lines{std::string(text)};
  std::string current;
  int lines_read = 0;
  while (lines_read < line && std::getline(lines, current))
    ++lines_read;
  return current;
}

// The table at the dotted name `table_name` inside `root`, created if missing; `root` itself for "".
toml::table& table_at(toml::table& root, const std::string& table_name) {
  toml::table* table = &root;
  std::istringstream parts(table_name);
  for (std::string part; std::getline(parts, part, '.');)
    table = table->emplace<toml::table>(part).first->second.as_table();
  return *table;
}

}  // namespace

Config parse_config(std::string_view text, const std::string& source_name) {
  toml::table document;
  try {
    document = toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    const int line = static_cast<int>(error.source().begin.line);
    throw ConfigFileError::syntax(source_name, line, line_text(text, line), std::string(error.description()));
  }
  Config config;
  try {
    // The preset first: the file's other [control] keys are read over it, wherever they stand.
    if (const toml::node* preset = toml::at_path(document, "control.preset").node())
      read_config_value(*preset, "control.preset", ChoiceField(&config.control.preset));
    config.control = studies::control_preset(config.control.preset);
    read_table(document, "", config);
    config.scenario.validate();
    config.estimation.validate("estimation.");
    config.control.validate(config.scenario);
    config.network.validate("network.");
  } catch (const InvalidArgument& error) {
    throw ConfigFileError(source_name, line_of(document, error.field()), error);
  }
  return config;
}

void require_regular_file(const std::string& option, const std::string& path) {
  // Checked before opening: opening a FIFO for reading blocks until something writes to it.
  if (!std::filesystem::is_regular_file(path))
    throw InvalidArgument(option, path, "must name a readable TOML file (a regular file)");
}

Config load_config_file(const std::string& path) {
  require_regular_file("--config", path);
  std::ifstream file(path, std::ios::binary);
  if (!file)
    throw InvalidArgument("--config", path, "must name a readable TOML file");
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  return parse_config(text, path);
}

Config load_config_or_defaults(const std::string& path) {
  if (!path.empty())
    return load_config_file(path);
  return parse_config("", "the embedded defaults");  // validated as a file is: a back-end left out is named
}

CLI::Option* add_config_option(CLI::App& command, std::string& path) {
  return command
      .add_option("--config", path,
                  "TOML config file; its keys override the embedded defaults (`acda config` prints "
                  "them all). Without it: the defaults, the paper's study")
      ->type_name("FILE");
}

toml::table config_table(const Config& config) {
  Config fields = config;  // ConfigKey::field hands out pointers into a mutable Config
  toml::table root;
  for (const ConfigKey& key : config_keys())
    write_config_value(table_at(root, key.table()), key.leaf(), key.field(fields));
  return root;
}

std::string format_config(const Config& config) {
  const toml::table values = config_table(config);
  std::ostringstream out;
  out << "# acda configuration: every key, with its value. Keys left out of a config file keep their\n"
         "# defaults, the paper's study (Section V; papers/liu2020/README.md says which values the paper\n"
         "# leaves out). Units are in the names: _s, _m, _rad, _mps (m/s), _radps (rad/s), _per_m (1/m),\n"
         "# _per_s (1/s), _hz, _db, _dbm, _dbi.\n\n";
  std::string table;
  for (const ConfigKey& key : config_keys()) {
    if (key.table() != table) {
      table = key.table();
      out << "\n[" << table << "]\n";
    }
    out << "# " << key.doc << "\n"
        << key.leaf() << " = " << toml_text(*toml::at_path(values, key.name).node()) << "\n";
  }
  return out.str();
}

}  // namespace acda::app
