// SPDX-License-Identifier: BSD-3-Clause
// The `mrs` tool: one subcommand per job (docs/cli.md). Exit codes: 0 yes/success, 1 no, 2 usage or input error, 3
// undecided. Bad input (mrs::InputError) is caught here, once, and printed as one line.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <system_error>

#include "mrs/core/folder_output.hpp"
#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/version.hpp"
#include "options.hpp"
#include "registry.hpp"
#if defined(MRS_CLI_FRONT)
#include "front.hpp"
#endif

namespace {

// Every message is one line of bounded length: control characters (a module id with a newline) are escaped and a
// runaway quote is cut.
std::string one_line(std::string_view text) {
  constexpr std::size_t kLongest = 1000;
  std::string out;
  for (const char c : text) {
    if (out.size() >= kLongest) {
      out += "...";
      break;
    }
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += ' ';
    else if (static_cast<unsigned char>(c) < 0x20)
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    else
      out += c;
  }
  return out;
}

// --help and --version print and exit 0; if their output was lost (a full disk, a closed pipe) that is an error.
int exit_after_printing(const CLI::App& app, const CLI::Error& e) {
  const int code = app.exit(e);
  try {
    mrs::flush_standard_output();
  } catch (const mrs::InputError& lost) {
    std::cerr << "mrs: " << one_line(lost.what()) << '\n';
    return static_cast<int>(mrs::ExitCode::input_error);
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
#if defined(MRS_CLI_FRONT)
  // The front executable runs embed, generate and show itself and hands everything else to mrs-full (front.hpp).
  mrs::cli::forward_unless_local(argc, argv);
#endif
  mrs::capture_standard_output_errors();
  // Past a file size limit (ulimit -f) a write raises SIGXFSZ, whose default action kills the process and leaves
  // an atomic write's temporary file behind (exit 153). Ignored, the write fails with EFBIG instead, which every writer
  // reports as one line (exit 2) after removing its temporary file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "mrs: self-reconfigurable modular robots — embedding, planning, clustering and decision "
      "(methods of Majed 2022, checked)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("mrs ") + mrs::kVersion);

  auto& registered = mrs::cli::commands();
  std::sort(registered.begin(), registered.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::map<std::string, mrs::cli::Handler> handlers;
  for (const auto& command : registered) handlers[command.name] = command.setup(app);

  // A missing or unknown subcommand is named plainly, not with CLI11's "A subcommand is required".
  std::string known;
  for (const auto& command : registered) known += (known.empty() ? "" : ", ") + command.name;
  if (argc < 2) {
    std::cerr << "mrs: expected a subcommand (" << known << "); `mrs --help` lists them\n";
    return static_cast<int>(mrs::ExitCode::input_error);
  }
  if (const std::string first = argv[1]; !first.empty() && first[0] != '-' && !handlers.contains(first)) {
    std::cerr << "mrs: unknown subcommand '" << mrs::cli::shown(first) << "'; expected one of " << known << '\n';
    return static_cast<int>(mrs::ExitCode::input_error);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return exit_after_printing(app, e);
  } catch (const CLI::CallForAllHelp& e) {
    return exit_after_printing(app, e);
  } catch (const CLI::CallForVersion& e) {
    return exit_after_printing(app, e);
  } catch (const CLI::ParseError& e) {
    // One line, prefixed like every other message of the tool; CLI11's own text may span lines.
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n' || c == '\r') c = ' ';
    while (!message.empty() && message.back() == ' ') message.pop_back();
    std::cerr << "mrs: " << one_line(message) << '\n';
    return static_cast<int>(mrs::ExitCode::input_error);
  }

  try {
    for (auto* sub : app.get_subcommands()) {
      const int code = handlers.at(sub->get_name())();
      // Output lost on a full disk or a closed pipe is an error, not a success.
      mrs::flush_standard_output();
      return code;
    }
  } catch (const mrs::InputError& e) {
    std::cerr << "mrs: " << one_line(mrs::as_published(e.what())) << '\n';
    return static_cast<int>(mrs::ExitCode::input_error);
  } catch (const std::bad_alloc&) {
    const std::string input = mrs::last_input_name();
    std::cerr << "mrs: " << (input.empty() ? std::string("the parameters") : one_line(input))
              << ": out of memory (the input or the parameters ask for more memory than this machine has)\n";
    return static_cast<int>(mrs::ExitCode::input_error);
  } catch (const std::system_error& e) {
    // fmt::print throws std::system_error when standard output is lost (a full disk, a closed pipe): the user's
    // redirection, not a bug.
    if (std::ferror(stdout) != 0) {
      std::cerr << "mrs: <stdout>: cannot write the output: " << one_line(e.code().message()) << '\n';
      return static_cast<int>(mrs::ExitCode::input_error);
    }
    std::cerr << "mrs: internal failure: " << one_line(e.what()) << '\n';
    return 4;
  } catch (const std::exception& e) {
    // Not bad input: a failed self-check (e.g. a demo mission whose certificate did not verify). Exit code 4 keeps it
    // apart from the answers 0 / 1 / 3 and from input errors.
    std::cerr << "mrs: internal failure: " << one_line(e.what()) << '\n';
    return 4;
  }
  return 0;
}
