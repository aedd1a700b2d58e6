#pragma once
// The one exception type of visnav::store. Its message names the database file, says what is
// wrong and what the user can do about it; SQLite's own message is appended where there is one.

#include <stdexcept>
#include <string>

namespace visnav::store {

class StoreError : public std::runtime_error {
 public:
  explicit StoreError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace visnav::store
