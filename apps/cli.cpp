// The command line (cli.h): dispatches to the subcommands registered by the cmd_*.cpp files.
#include "cli.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

#include "command.h"
#include "command_suggest.h"
#include "number_checks.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"

#ifndef SKINSIM_VERSION
#define SKINSIM_VERSION "unknown"
#endif

namespace skinsim::apps {
namespace {
std::vector<CommandSpec>& registry() {
  static std::vector<CommandSpec> commands;
  return commands;
}

const CliLimits*& current_limits() {
  static const CliLimits* limits = nullptr;
  return limits;
}
}  // namespace

const CliLimits& cli_limits() {
  static const CliLimits none;
  const CliLimits* limits = current_limits();
  return limits ? *limits : none;
}

bool register_command(CommandSpec spec) {
  registry().push_back(std::move(spec));
  return true;
}

std::vector<CommandSpec> registered_commands() {
  auto commands = registry();
  std::sort(commands.begin(), commands.end(),
            [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  return commands;
}

}  // namespace skinsim::apps

namespace {
// After SIGINT/SIGTERM whatever was thrown: one line, exit 128 + signal (130, 143).
int report_interrupt(const std::string& detail) {
  const skinsim::Interrupted e(skinsim::interrupt_signal(), detail);
  std::cerr << "skinsim: " << e.what() << "\n";
  return e.exit_code();
}
}  // namespace

namespace skinsim::apps {

int run_cli(int argc, const char* const* argv, const CliLimits& limits) {
  // Restores the previous limits on every way out.
  struct Scope {
    const CliLimits* saved = current_limits();
    ~Scope() { current_limits() = saved; }
  } scope;
  current_limits() = &limits;
  CLI::App app{"skinsim: co-simulation of the Cheung & Lumelsky sensor-skin arm"};
  app.require_subcommand(1);
  CommandContext ctx;
  for (const auto& spec : registered_commands())
    spec.setup(*app.add_subcommand(spec.name, spec.help), ctx);
  add_number_checks(app);
  app.set_version_flag("--version", std::string("skinsim ") + SKINSIM_VERSION,
                       "Print the version (summary.json's software_version) and exit");
  if (const auto unknown = unknown_subcommand(app, argc, argv)) {
    std::cerr << *unknown << "\n";
    return kBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kOk : kBadInput;
  } catch (const skinsim::Interrupted& e) {
    std::cerr << "skinsim: " << e.what() << "\n";
    return e.exit_code();
  } catch (const skinsim::InputError& e) {
    if (skinsim::interrupt_signal()) return report_interrupt("nothing written");
    // Diagnostics already read "FILE:LINE:COL: error: ..."; other messages get a prefix.
    const std::string what = e.what();
    const std::string first_line = what.substr(0, what.find('\n'));
    if (first_line.find(": error: ") == std::string::npos) std::cerr << "skinsim: error: ";
    std::cerr << what << "\n";
    return kBadInput;
  } catch (const skinsim::NumericalError& e) {
    if (skinsim::interrupt_signal()) return report_interrupt("nothing written");
    std::cerr << "skinsim: numerical failure: " << e.what() << "\n";
    return kInternal;
  } catch (const std::exception& e) {
    if (skinsim::interrupt_signal()) return report_interrupt("nothing written");
    std::cerr << "skinsim: internal error: " << e.what() << "\n";
    return kInternal;
  } catch (...) {
    std::cerr << "skinsim: internal error: an exception of unknown type\n";
    return kInternal;
  }
  // A signal after the last poll point: the outputs are complete, the exit says stopped.
  if (skinsim::interrupt_signal()) return report_interrupt("after the outputs were complete");
  return ctx.exit_code;
}

}  // namespace skinsim::apps
