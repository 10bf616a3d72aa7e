// `skinsim worlds generate --seed N --count K -o DIR [--obstacles MIN..MAX] [--first I]
// [--step-deg S] [--attempts A] [--base SCENARIO] [--set key=value]... [--threads T] [-q]`:
// a set of random worlds labelled by their own oracle (docs/worlds.md). Writes
// DIR/world-0000.yaml ... (scenario files) and DIR/worlds.csv, staged in a sibling folder
// and published in one rename when every world is made: DIR has all of them or none.
// DIR follows the output folder rule of traces/output_dir.h: it must not exist, be empty,
// or hold an earlier set of worlds, which is replaced (--force: also a folder made by
// another skinsim command).
// Impossible requests (no obstacles, MIN > MAX, MAX above the cap, count 0, no valid world
// within the attempt budget) exit 2 and write nothing.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <tuple>

#include "command.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/scenario/load.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/worlds/generate.h"
#include "skinsim/worlds/world_file.h"

namespace skinsim::apps {
namespace {

namespace fs = std::filesystem;

struct GenerateOptions {
  std::uint64_t seed = 0;
  std::size_t count = 0, first = 0;
  std::string obstacles = "1..4", out_dir, base;
  std::vector<std::string> sets;
  double step_deg = 1.0;
  int attempts = worlds::kDefaultAttempts, threads = 2;
  bool quiet = false;
  bool force = false;
};

// Makes every world, then publishes the folder; returns the exit code.
int run_generate(const GenerateOptions& o) {
  worlds::WorldGenParams p;
  p.count = o.count;
  p.first = o.first;
  std::tie(p.min_obstacles, p.max_obstacles) = worlds::parse_obstacle_range(o.obstacles);
  p.grid_step_deg = o.step_deg;
  p.attempts = o.attempts;
  p.threads = o.threads;
  worlds::check_params(p);
  const scenario::LoadResult loaded =
      o.base.empty() ? scenario::load_defaults(o.sets) : scenario::load_scenario(o.base, o.sets);
  if (!loaded.ok()) throw InputError(scenario::format(loaded.diagnostics));
  const scenario::Scenario& base = loaded.scenario;
  const fs::path dir(o.out_dir);
  traces::OutputDir out(dir, traces::worlds_output_rule(o.force));
  std::string csv = worlds::worlds_csv_header();
  std::size_t reached = 0;
  for (std::size_t k = 0; k < p.count; ++k) {
    const std::size_t index = p.first + k;
    throw_if_interrupted();
    const worlds::GeneratedWorld w = worlds::generate_world(p, base, o.seed, index);
    const std::string file = w.id + ".yaml";
    out.write(file, worlds::world_scenario_yaml(w));
    csv += worlds::worlds_csv_row(w, file);
    reached += w.label == worlds::Label::kReached;
    if (!o.quiet)
      std::fprintf(stderr, "skinsim worlds: %zu/%zu %s %s (%d obstacles, attempt %d)\n", k + 1,
                   p.count, w.id.c_str(), worlds::label_name(w.label),
                   static_cast<int>(w.world.obstacles.size()), w.attempts);
  }
  out.write("worlds.csv", csv);
  out.commit();
  std::cout << "worlds: " << p.count << " worlds (seed " << o.seed << ", first " << p.first
            << "): " << reached << " reached, " << p.count - reached << " unreachable; wrote "
            << dir.string() << "\n";
  return kOk;
}

// Registers `skinsim worlds generate` and its options.
void setup_worlds(CLI::App& sub, CommandContext& ctx) {
  sub.require_subcommand(1);
  auto o = std::make_shared<GenerateOptions>();
  auto* gen = sub.add_subcommand("generate", "Generate labelled random worlds (scenario files)");
  gen->add_option("--seed", o->seed, "Seed of the set (world i depends on seed and i only)")
      ->required();
  gen->add_option("--count", o->count, "Number of worlds (>= 1)")->required();
  gen->add_option("-o,--out", o->out_dir, "Output folder")->required();
  gen->add_option("--obstacles", o->obstacles,
                  "Obstacles per world, MIN..MAX (1..8; default 1..4)");
  gen->add_option("--first", o->first, "Index of the first world (default 0)");
  gen->add_option("--step-deg", o->step_deg, "Oracle grid step, deg (0.1..2; default 1)");
  gen->add_option("--attempts", o->attempts, "Obstacle sets tried per world (default 200)");
  gen->add_option("--base", o->base,
                  "Scenario whose arm, following distance and limits the worlds are made for "
                  "(default: the reference values)");
  gen->add_option("--set", o->sets, "Override one key of the base: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  gen->add_option("--threads", o->threads, "Threads of the C-space maps (worlds do not change)")
      ->check(CLI::Range(1, 64));
  gen->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  gen->add_flag("--force", o->force,
                "Also replace an output folder made by another skinsim command");
  gen->callback([&ctx, o] { ctx.exit_code = run_generate(*o); });
}

const bool registered = register_command(
    {"worlds", "Random worlds labelled by their own C-space oracle (generate)", &setup_worlds});

}  // namespace
}  // namespace skinsim::apps
