#pragma once
// Errors the user can fix (bad file, bad config, bad arguments). The CLI turns them into one line
// and exit code 2; anything else that escapes is an internal error (exit 1).
#include <stdexcept>
#include <string>

namespace advol {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// "path: message", the one shape of every input error.
inline InputError file_error(const std::string& path, const std::string& message) {
  return InputError(path + ": " + message);
}

}  // namespace advol
