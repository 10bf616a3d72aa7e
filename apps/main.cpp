// The `skinsim` command: dispatches to the subcommands registered by the cmd_*.cpp files.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

#include "command.h"
#include "skinsim/core/error.h"

namespace skinsim::apps {
namespace {
std::vector<CommandSpec>& registry() {
  static std::vector<CommandSpec> commands;
  return commands;
}
}  // namespace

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

int main(int argc, char** argv) {
  using namespace skinsim::apps;
  CLI::App app{"skinsim: co-simulation of the Cheung & Lumelsky sensor-skin arm"};
  app.require_subcommand(1);
  CommandContext ctx;
  for (const auto& spec : registered_commands())
    spec.setup(*app.add_subcommand(spec.name, spec.help), ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kOk : kBadInput;
  } catch (const skinsim::InputError& e) {
    // Diagnostics already read "FILE:LINE:COL: error: ..."; other messages get a prefix.
    const std::string what = e.what();
    const std::string first_line = what.substr(0, what.find('\n'));
    if (first_line.find(": error: ") == std::string::npos) std::cerr << "skinsim: error: ";
    std::cerr << what << "\n";
    return kBadInput;
  } catch (const skinsim::NumericalError& e) {
    std::cerr << "skinsim: numerical failure: " << e.what() << "\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "skinsim: internal error: " << e.what() << "\n";
    return kInternal;
  }
  return ctx.exit_code;
}
