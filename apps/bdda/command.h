// Self-registering subcommands of the `bdda` CLI.
//
// Each cmd_*.cpp defines one static `bdda::cli::Command` whose `setup` adds a CLI11 subcommand
// and sets its callback. main.cpp only walks the registry, so a part adds its commands without
// editing any shared file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace bdda::cli {

struct Command {
  using Setup = std::function<void(CLI::App& app)>;
  Command(std::string name, Setup setup);
};

struct Registered {
  std::string name;
  Command::Setup setup;
};

std::vector<Registered>& registry();

// The process exit code a command wants (0 unless it sets it, e.g. 1 for a failed check).
int& exit_code();

}  // namespace bdda::cli
