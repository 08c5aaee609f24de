#pragma once
// Error types the CLI maps to exit codes: InputError (bad campaign, field file or arguments) -> 2,
// anything else -> 1.
#include <stdexcept>
#include <string>

namespace eglider {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace eglider
