// Error types shared by the engine and the front end. InputError: a bad scene or sweep file or
// command line (exit status 2). RunError: a run that failed, e.g. stopped by the stability guard
// (exit status 1).
#pragma once

#include <stdexcept>
#include <string>

namespace gs {

/// Bad input: the message names the file, line, key and what was expected.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// A run that could not be completed (numerical instability, lost grain, settling failure).
class RunError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace gs
