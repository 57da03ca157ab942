// The one exception family of lgt. Messages name the offending file, id and line.
#pragma once

#include <stdexcept>
#include <string>

namespace lgt {

// A broken contract inside lgt (a bug): the CLI exits 1.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input from the user (a file, an option, an id): the CLI exits 2.
class InputError : public Error {
 public:
  using Error::Error;
};

}  // namespace lgt
