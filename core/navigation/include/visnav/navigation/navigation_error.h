#pragma once
// Typed exceptions of core/navigation. Messages name the node / edge / map and what is wrong.

#include <stdexcept>

namespace visnav::navigation {

class NavigationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace visnav::navigation
