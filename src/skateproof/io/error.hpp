#pragma once
/// The one error type for bad input, shared by every loader.
#include <stdexcept>

namespace skateproof {

/// Bad input: what() is one line `FILE: KEY: problem`; the CLI prints it and exits 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace skateproof
