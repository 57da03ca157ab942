// Subcommand registry. Each cmd_<name>.cpp registers itself with LGT_REGISTER_COMMAND;
// main.cpp knows none of them by name. A subcommand's callback returns the exit code.
#pragma once

#include <CLI/CLI.hpp>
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

}  // namespace lgt::cli

#define LGT_CONCAT_INNER(a, b) a##b
#define LGT_CONCAT(a, b) LGT_CONCAT_INNER(a, b)
#define LGT_REGISTER_COMMAND(order, fn) \
  static const ::lgt::cli::Registrar LGT_CONCAT(lgt_registrar_, __LINE__)(order, fn)
