// skinsim::Simulation: one co-simulation run as a library object (issue 18). Built from a
// scenario file or struct with `--set key.path=value` overrides, it can be run to its end
// in one call, or advanced to any time or to the next event of a kind, probed between
// steps (what a probe on the bench would see: cosim_session.h), changed between steps
// (world, targets, faults, expectations, as `--set`s), and finished with the outputs of
// `skinsim run`: the traces, scenario.yaml, summary.json, the plots and viewer.html
// (docs/python.md, docs/viewer.md).
//
// `skinsim run` is a loop over one of these; a stepped run and a batch run give the same
// traces byte for byte (tests/simulation/simulation_test.cpp). Errors: bad input throws
// skinsim::InputError with the command line's text (FILE:LINE:COL: error: ...); a failure
// during the run ends it (result().run.status.reason == kError), nothing written.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinsim/report/run_summary.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/cosim_session.h"
#include "skinsim/scheduler/timing_monitors.h"

namespace skinsim::traces {
class OutputDir;
}
namespace skinsim::scheduler {
class StallWatch;
}

namespace skinsim {
namespace report {
class RunPlotters;
class TracedSeries;
}  // namespace report

struct SimulationOptions {
  // The output folder (none: no traces, no plots, no files; an empty path is refused as by
  // `skinsim run -o ""`); the folder rule of `skinsim run` (docs/cli.md), `force` as its
  // --force.
  std::optional<std::filesystem::path> out;
  bool force = false;
  bool plots = true;   // draw cspace_path.png/.svg and workspace.png at finish()
  bool viewer = true;  // write viewer.html at finish() (docs/viewer.md)
  // Shuffle seed, held reference, guards, stall watch (the run is watched from the
  // constructor to finish()), progress (called by run() only): as for run_cosimulation.
  scheduler::CosimOptions cosim;
  // Filled with the staging folder as soon as it exists (the stall watch's clean-up).
  std::shared_ptr<std::filesystem::path> staging_note;
};

// What finish() leaves.
struct SimulationResult {
  scheduler::CosimResult run;
  report::Expectation expectation;
  nlohmann::json summary;     // summary.json's content (written when there is a folder)
  std::filesystem::path out;  // the committed folder, empty without one
  double wall_time_s = 0;     // spent in this object's calls (compile, steps, outputs)
  bool failed() const { return run.status.reason == scheduler::RunStatus::kError; }
};

// One change made between steps: at `time`, these `--set`s.
struct SimulationEdit {
  SimTime time;
  std::vector<std::string> sets;
};

class Simulation {
 public:
  // Loads `file` with `sets` applied (the receiver calibration checked as `run` does).
  Simulation(const std::filesystem::path& file, const std::vector<std::string>& sets = {},
             SimulationOptions options = {});
  // From a scenario struct: checked by the scenario checker like a file (its diagnostics
  // name the file "<scenario>"), with `sets` applied.
  explicit Simulation(const scenario::Scenario& scenario, const std::vector<std::string>& sets = {},
                      SimulationOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Where the outputs go (none: nowhere), before the run's first step (InputError after);
  // `plots` and `viewer` as in SimulationOptions.
  void set_output(const std::optional<std::filesystem::path>& out, bool force = false,
                  bool plots = true, bool viewer = true);

  // The scenario as loaded, and as it is now (with the changes made between steps).
  const scenario::Scenario& initial_scenario() const { return initial_; }
  const scenario::Scenario& scenario() const;
  SimTime now() const;
  SimTime max_time() const { return initial_.sim.max_time; }
  bool over() const;
  bool finished() const { return result_.has_value(); }

  // Runs every event due at or before t (at most sim.max_time).
  scheduler::RunStatus advance_to(SimTime t);
  // Runs events until one of `kind` has run (scheduler::cosim_event_kinds(); empty: any).
  scheduler::StepResult step(std::string_view kind = {}, SimTime limit = SimTime::max());
  scheduler::CosimProbe probe() const;
  // Changes keys between steps, each "key.path=value" as a --set: world.*, host.targets,
  // faults (appended, opening at or after now) and expect.*. Checked by the scenario
  // checker on the scenario as it is now (the same messages as the command line); other
  // keys are refused. All or nothing.
  void set(const std::vector<std::string>& sets);
  const std::vector<SimulationEdit>& edits() const { return edits_; }

  // Ends the run (run_to_end: to its end first, else now) and writes the outputs:
  // scenario.yaml (the initial scenario), summary.json (with "edits" when there were any),
  // the plots, viewer.html (of the initial scenario, as `skinsim view` reads it back from
  // scenario.yaml), then commits the folder. Once (later calls return the same result).
  const SimulationResult& finish(bool run_to_end = true);
  // The whole run: finish(true), reporting progress through options.cosim.progress.
  const SimulationResult& run();
  const std::optional<SimulationResult>& result() const { return result_; }
  // The staging folder of the outputs before finish() (empty without a folder).
  std::filesystem::path staging() const;
  // The timing monitors (docs/timing.md) over the finished run's trace.events and
  // adc_samples.csv; InputError before finish(), without a folder or an event trace.
  scheduler::timing::MonitorResult timing_monitors() const;

 private:
  void prepare(const std::string& file, const std::vector<std::string>& sets);
  scheduler::CosimSession& session();
  const scheduler::CosimSession& session() const;
  // Starts the plots on their own thread into `plots` (joined before the commit).
  void write_outputs(SimulationResult& r, std::future<void>& plots);

  scenario::Scenario initial_;
  SimulationOptions options_;
  std::unique_ptr<scheduler::StallWatch> watch_;
  std::shared_ptr<const scheduler::CompiledModel> model_;
  std::unique_ptr<traces::OutputDir> out_;
  // The plots' gnuplot processes, started with the output folder (ended before it goes).
  std::unique_ptr<report::RunPlotters> plotters_;
  // The viewer's and the plots' series, packed as the traces are written (outlives the
  // session, which feeds it).
  std::unique_ptr<report::TracedSeries> traced_;
  mutable std::unique_ptr<scheduler::CosimSession> session_;
  std::vector<SimulationEdit> edits_;
  std::optional<SimulationResult> result_;
  double wall_s_ = 0;
  std::future<void>
      obstacle_map_;  // the plots' C-space map, computed ahead (report/obstacle_map.h)
};

}  // namespace skinsim
