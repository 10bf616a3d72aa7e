// Subcommands of the `skinsim` executable. Each command lives in its own cmd_*.cpp and
// registers itself at static-initialisation time:
//
//   static void setup_arm(CLI::App& sub, skinsim::apps::CommandContext& ctx) {
//     auto* opts = ...; sub.add_option(...);
//     sub.callback([&ctx, opts] { ctx.exit_code = run_arm(*opts); });
//   }
//   static const bool registered = skinsim::apps::register_command(
//       {"arm", "Kinematics and dynamics of the arm at one pose, as JSON", &setup_arm});
//
// Exit codes: 0 success, 1 the result did not meet expectations (or differs),
// 2 bad input (scenario, options), 3 numerical or internal failure. Callbacks may throw
// skinsim::InputError (exit 2) or skinsim::NumericalError (exit 3); main() reports them.
// SIGINT/SIGTERM: the long loops throw skinsim::Interrupted (core/interrupt.h), staging
// folders are removed on the way out, exit 130/143. Every numeric option is checked by
// number_checks.h (finite reals, decimal integers in range). Output folders follow
// traces/output_dir.h (OutputRule), single output files traces::check_output_file.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace skinsim::apps {

enum ExitCode : int { kOk = 0, kFailed = 1, kBadInput = 2, kInternal = 3 };

struct CommandContext {
  int exit_code = kOk;
};

struct CommandSpec {
  std::string name;
  std::string help;
  void (*setup)(CLI::App& sub, CommandContext& ctx);
};

// Adds a command to the registry; returns true so it can initialise a static.
bool register_command(CommandSpec spec);
// All registered commands, sorted by name (registration order is not specified).
std::vector<CommandSpec> registered_commands();

}  // namespace skinsim::apps
