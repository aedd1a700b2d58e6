#pragma once
// The error of core/viewgraph: a message naming the view, model field or input that is wrong.

#include <stdexcept>
#include <string>

namespace visnav::viewgraph {

class ViewGraphError : public std::runtime_error {
 public:
  explicit ViewGraphError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace visnav::viewgraph
