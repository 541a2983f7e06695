// bdda: buffered-DDA co-simulation and verification framework, command-line front end.
#include <algorithm>
#include <exception>
#include <iostream>

#include "command.h"

int main(int argc, char** argv) {
  CLI::App app{"bdda: buffered-DDA golden model, SHARC board and FPGA co-verification"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "bdda 0.1.0");
  auto& commands = bdda::cli::registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& command : commands) command.setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "bdda: error: " << e.what() << "\n";
    return 1;
  }
  return bdda::cli::exit_code();
}
