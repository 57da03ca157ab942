// Subcommand registry. Each cmd_<name>.cpp registers itself with LGT_REGISTER_COMMAND;
// main.cpp knows none of them by name. A subcommand's callback returns the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace lgt::cli {

// Set by the callback of the subcommand that ran.
int& exit_code();

struct CommandSpec {
  int order;  // position in --help
  std::function<void(CLI::App&)> add;
};
std::vector<CommandSpec>& registry();

struct Registrar {
  Registrar(int order, std::function<void(CLI::App&)> add) {
    registry().push_back({order, std::move(add)});
  }
};

// A finite number in [lo, hi] ((lo, hi] with `lo_open`); rejects NaN and inf and says the
// range readably (CLI11's own ranges print DBL_MAX with all its 309 digits and pass NaN).
inline CLI::Validator finite_in(double lo, double hi, bool lo_open = false) {
  const auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v);
    return std::string(buf);
  };
  const std::string range = (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + "]";
  return CLI::Validator(
      [=](std::string& in) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(in.c_str(), &end);
        if (in.empty() || end != in.c_str() + in.size()) return "'" + in + "' is not a number";
        if (!std::isfinite(v)) {
          return "'" + in + "' is not a finite number (allowed: " + range + ")";
        }
        if (v < lo || v > hi || (lo_open && v == lo)) return in + " is outside " + range;
        return {};
      },
      "in " + range);
}
// NaN and inf pass every CLI11 numeric check: main() adds this to every floating-point
// option, so no option can take one unless it says so.
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& in) -> std::string {
        const double v = std::strtod(in.c_str(), nullptr);
        if (!std::isfinite(v)) return "'" + in + "' is not a finite number";
        return {};
      },
      "");
}

}  // namespace lgt::cli

#define LGT_CONCAT_INNER(a, b) a##b
#define LGT_CONCAT(a, b) LGT_CONCAT_INNER(a, b)
#define LGT_REGISTER_COMMAND(order, fn) \
  static const ::lgt::cli::Registrar LGT_CONCAT(lgt_registrar_, __LINE__)(order, fn)
