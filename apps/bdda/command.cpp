#include "command.h"

#include <utility>

namespace bdda::cli {

std::vector<Registered>& registry() {
  static std::vector<Registered> commands;
  return commands;
}

int& exit_code() {
  static int code = 0;
  return code;
}

Command::Command(std::string name, Setup setup) {
  registry().push_back({std::move(name), std::move(setup)});
}

}  // namespace bdda::cli
