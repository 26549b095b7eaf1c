#pragma once
// What a component written in Python (a controller, a backend) needs on the C++ side: its object held so
// that it is released under the interpreter's lock (a study may destroy it on a worker thread), and the
// registry factory that makes one.
#include <string>
#include <utility>

#include <pybind11/pybind11.h>

#include "acda/error.hpp"

namespace acda::python {

/// Runs `study` without the interpreter's lock (its threads call Python components, each taking it).
template <class Study>
auto unlocked(const Study& study) {
  pybind11::gil_scoped_release release;
  return study();
}

/// A Python object owned by C++, released under the interpreter's lock.
class HeldObject {
 public:
  explicit HeldObject(pybind11::object object) : object_(std::move(object)) {}
  ~HeldObject() {
    pybind11::gil_scoped_acquire gil;
    object_ = pybind11::object();
  }
  HeldObject(const HeldObject&) = delete;
  HeldObject& operator=(const HeldObject&) = delete;
  /// Call with the interpreter's lock held.
  const pybind11::object& get() const { return object_; }

 private:
  pybind11::object object_;
};

/// A callable that calls `factory(arguments...)` under the interpreter's lock and returns its object,
/// refusing (acda::InvalidArgument naming `kind` and `name`) one without the method `required`. The Python
/// factory is kept for the life of the process and never released: a registry is destroyed at exit, after the
/// interpreter, when no reference may be dropped any more.
inline auto python_factory(std::string kind, std::string name, const pybind11::function& factory,
                           std::string required) {
  return [kind = std::move(kind), name = std::move(name), factory = new pybind11::function(factory),
          required = std::move(required)](const auto&... arguments) {
    pybind11::gil_scoped_acquire gil;
    pybind11::object made = (*factory)(arguments...);
    if (!pybind11::hasattr(made, required.c_str()))
      throw InvalidArgument(kind + " " + name, pybind11::str(pybind11::repr(made)).cast<std::string>(),
                            "its factory must return an object with " + required + "()");
    return made;
  };
}

}  // namespace acda::python
