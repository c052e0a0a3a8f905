// The `mrs` tool: one subcommand per job (SPEC §8). Exit codes: 0 yes/success, 1 no, 2 usage or input error,
// 3 undecided. Bad input (mrs::InputError) is caught here, once, and printed as one line.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <fmt/format.h>
#include <iostream>
#include <map>

#include "mrs/core/error.hpp"
#include "registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mrs: self-reconfigurable modular robots — embedding, planning, clustering and decision "
               "(methods of Majed 2022, checked)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mrs 0.1.0");

  auto& registered = mrs::cli::commands();
  std::sort(registered.begin(), registered.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::map<std::string, mrs::cli::Handler> handlers;
  for (const auto& command : registered) handlers[command.name] = command.setup(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(mrs::ExitCode::input_error);
  }

  try {
    for (auto* sub : app.get_subcommands()) return handlers.at(sub->get_name())();
  } catch (const mrs::InputError& e) {
    std::cerr << "mrs: " << e.what() << '\n';
    return static_cast<int>(mrs::ExitCode::input_error);
  } catch (const std::bad_alloc&) {
    std::cerr << "mrs: out of memory\n";
    return static_cast<int>(mrs::ExitCode::input_error);
  } catch (const std::exception& e) {
    // Not bad input: a failed self-check (e.g. a demo mission whose certificate did not verify). Exit code 4 keeps it
    // apart from the answers 0 / 1 / 3 and from input errors.
    std::cerr << "mrs: internal failure: " << e.what() << '\n';
    return 4;
  }
  return 0;
}
