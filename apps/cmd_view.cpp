// `skinsim view RUN_DIR [-o FILE]`: (re)writes the run viewer (docs/viewer.md) of a folder
// written by `skinsim run`, from its scenario.yaml and traces: RUN_DIR/viewer.html, or FILE.
// Without -o the folder must carry the marker of `skinsim run` (nothing is written into a
// folder skinsim did not make). Exit 0 written, 2 bad input (no such run folder, a trace
// missing or unreadable, FILE not a new or regular file).
#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "skinsim/core/error.h"
#include "skinsim/report/viewer_page.h"
#include "skinsim/scenario/load.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::apps {
namespace {
namespace fs = std::filesystem;

struct ViewOptions {
  std::string run_dir;
  std::string out_file;
};

int run_view(const ViewOptions& o) {
  std::error_code ec;
  const fs::path dir(o.run_dir);
  if (!fs::is_directory(dir, ec))
    throw InputError("run folder " + o.run_dir + " does not exist or is not a folder");
  fs::path file = o.out_file;
  if (file.empty()) {
    if (traces::output_marker_command(dir) != "run")
      throw InputError("folder " + o.run_dir +
                       " was not written by `skinsim run` (no marker): nothing written; give "
                       "-o FILE to write the viewer elsewhere");
    file = dir / "viewer.html";
  }
  traces::check_output_file(file);
  const fs::path yaml = dir / "scenario.yaml";
  if (!fs::is_regular_file(yaml, ec))
    throw InputError("run folder " + o.run_dir + " holds no scenario.yaml (not a skinsim run?)");
  const scenario::Scenario s = scenario::load_scenario_or_throw(yaml, {});
  report::write_viewer(s, dir, file);
  std::cout << "viewer: " << file.string() << "\n";
  return kOk;
}

void setup_view(CLI::App& sub, CommandContext& ctx) {
  auto o = std::make_shared<ViewOptions>();
  sub.add_option("RUN_DIR", o->run_dir, "Folder written by skinsim run")->required();
  sub.add_option("-o,--out", o->out_file, "Write the page here (default RUN_DIR/viewer.html)");
  sub.callback([&ctx, o] { ctx.exit_code = run_view(*o); });
}

const bool registered = register_command(
    {"view", "Write the interactive run viewer (viewer.html) of a run folder", &setup_view});

}  // namespace
}  // namespace skinsim::apps
