#pragma once
// A registry of one kind of component (uncertainty backends, environment fitters, policy optimisers, remote
// estimators, antenna controllers): names mapped to factories. The library fills each
// registry with its own components when it is first used; the optional solver back-ends add theirs
// (acda/solvers/register.hpp), or, when left out of the build, entries that answer "not available in this
// build"; a user's code adds its own with add(), after which every study and command can name them.
//
// Thread-safe: registrations and look-ups may come from any thread. A factory is copied out under the lock
// and called outside it.
#include <algorithm>
#include <functional>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <vector>

#include "acda/choice.hpp"
#include "acda/error.hpp"

namespace acda {

/// A registry of one kind of component: names mapped to factories (`Factory`: a std::function that makes
/// one). Thread-safe; the factory is copied out under the lock and called outside it.
template <class Factory>
class Registry {
 public:
  /// One registered name.
  struct Entry {
    std::string name;                ///< as studies, configs and commands name it
    std::string description;         ///< one line: what it is, what its size parameter means
    Factory factory;                 ///< empty when not available
    std::string unavailable_reason;  ///< non-empty: known to this build, but not built into it
    /// Built into this build (unavailable_reason is empty).
    bool available() const { return unavailable_reason.empty(); }
  };

  /// `kind`: what the registry holds, as a user reads it ("uncertainty backend"); `fill`, when given, adds
  /// the library's own components.
  explicit Registry(std::string kind, const std::function<void(Registry&)>& fill = {})
      : kind_(std::move(kind)) {
    if (fill)
      fill(*this);
  }
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// What the registry holds, as a user reads it ("uncertainty backend").
  const std::string& kind() const { return kind_; }

  /// Registers `name`. Throws InvalidArgument when the name is empty or already registered (available or
  /// not), or the factory is empty.
  void add(std::string name, std::string description, Factory factory) {
    if (!factory)
      throw InvalidArgument(kind_ + " " + name, "an empty factory", "must be a callable");
    insert({std::move(name), std::move(description), std::move(factory), {}});
  }

  /// Registers a name this build knows of but does not have (an optional back-end left out), so that asking
  /// for it says why. `reason` is not empty ("Ceres was not found when acda was built").
  void add_unavailable(std::string name, std::string description, std::string reason) {
    if (reason.empty())
      throw InvalidArgument(kind_ + " " + name, "an empty reason", "must say why it is not available");
    insert({std::move(name), std::move(description), Factory{}, std::move(reason)});
  }

  /// The factory of `name`. Throws InvalidArgument(field, "\"name\"", ...): "must be one of <the available
  /// names>" for a name not registered, "is not available in this build: <reason>" for one left out.
  Factory factory(const std::string& field, const std::string& name) const {
    std::shared_lock lock(mutex_);
    for (const Entry& entry : entries_) {
      if (entry.name != name)
        continue;
      if (!entry.available())
        throw InvalidArgument(field, "\"" + name + "\"",
                              "is not available in this build (" + entry.unavailable_reason + ")");
      return entry.factory;
    }
    throw InvalidArgument(field, "\"" + name + "\"", "must be one of " + joined_names(available_names()));
  }

  /// Registered and available.
  bool contains(const std::string& name) const {
    std::shared_lock lock(mutex_);
    return std::any_of(entries_.begin(), entries_.end(),
                       [&](const Entry& entry) { return entry.name == name && entry.available(); });
  }

  /// The available names, in the order they were registered.
  std::vector<std::string> names() const {
    std::shared_lock lock(mutex_);
    return available_names();
  }

  /// Every entry, the unavailable ones too, in the order they were registered.
  std::vector<Entry> entries() const {
    std::shared_lock lock(mutex_);
    return entries_;
  }

 private:
  void insert(Entry entry) {
    if (entry.name.empty())
      throw InvalidArgument(kind_, "\"\"", "a name must not be empty");
    std::unique_lock lock(mutex_);
    for (const Entry& existing : entries_)
      if (existing.name == entry.name)
        throw InvalidArgument(kind_ + " " + entry.name, "a second registration",
                              "a name is registered once (it is already: " + existing.description + ")");
    entries_.push_back(std::move(entry));
  }

  std::vector<std::string> available_names() const {  // the caller holds the lock
    std::vector<std::string> names;
    for (const Entry& entry : entries_)
      if (entry.available())
        names.push_back(entry.name);
    return names;
  }

  std::string kind_;
  mutable std::shared_mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace acda
