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

// What `lgt` exits with (every command; `lgt --help` lists them).
enum class ExitCode : int {
  kOk = 0,
  kInternal = 1,    // an lgt::Error or any other exception: a bug
  kBadInput = 2,    // an lgt::InputError, a bad option, a path the file system refuses
  kRegression = 3,  // lgt compare: NEW is worse than BASE
};
inline constexpr int to_int(ExitCode c) { return static_cast<int>(c); }
// A run, suite or training stopped by a signal exits 128 + its number (130 SIGINT, 143
// SIGTERM), as a shell reports it.
inline constexpr int interrupted_exit_code(int signal) { return 128 + signal; }
// "SIGINT", "SIGTERM", else "signal N" (N up to 99).
const char* signal_name(int signal);

}  // namespace lgt
