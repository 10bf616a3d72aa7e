// skinsim::Simulation (simulation.h): loading, the lazily built session, the outputs.
#include "skinsim/simulation/simulation.h"

#include <algorithm>
#include <utility>

#include "skinsim/controller/poll_schedule.h"
#include "skinsim/core/error.h"
#include "skinsim/report/obstacle_map.h"
#include "skinsim/report/run_plots.h"
#include "skinsim/report/traced_series.h"
#include "skinsim/report/viewer_data.h"
#include "skinsim/report/viewer_page.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/compiled_model.h"
#include "skinsim/scheduler/stall_watch.h"
#include "skinsim/simulation/calibration_check.h"
#include "skinsim/traces/event_trace.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/json_io.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim {

namespace {

using Clock = std::chrono::steady_clock;

// Adds the seconds from construction to destruction to `total` (also when it throws).
struct WallTimer {
  double& total;
  Clock::time_point t0 = Clock::now();
  ~WallTimer() { total += std::chrono::duration<double>(Clock::now() - t0).count(); }
};

scenario::Scenario load_or_throw(const scenario::LoadResult& r) {
  if (!r.ok()) throw InputError(scenario::format(r.diagnostics));
  return r.scenario;
}

}  // namespace

Simulation::Simulation(const std::filesystem::path& file, const std::vector<std::string>& sets,
                       SimulationOptions options)
    : options_(std::move(options)) {
  WallTimer timer{wall_s_};
  initial_ = scenario::load_scenario_or_throw(file, sets);
  prepare(file.string(), sets);
}

Simulation::Simulation(const scenario::Scenario& scenario, const std::vector<std::string>& sets,
                       SimulationOptions options)
    : options_(std::move(options)) {
  WallTimer timer{wall_s_};
  // Through the checker as text: a struct gets the checks (and messages) of a file.
  initial_ = load_or_throw(
      scenario::load_scenario_from_string(scenario::to_yaml(scenario), "<scenario>", sets));
  prepare("", sets);
}

Simulation::~Simulation() {
  if (watch_) watch_->detach();  // before the session (and its kernel) goes
}

void Simulation::prepare(const std::string& file, const std::vector<std::string>& sets) {
  // A receiver that cannot be calibrated is bad input at its key, as in validate.
  if (const auto d = simulation::check_calibration(file, sets, initial_))
    throw InputError(scenario::format(*d));
  if (options_.out) set_output(options_.out, options_.force, options_.plots, options_.viewer);
  const scheduler::CosimOptions& co = options_.cosim;
  if (co.stall_timeout_s > 0 && co.on_stall)
    watch_ = std::make_unique<scheduler::StallWatch>(co.stall_timeout_s, co.on_stall,
                                                     co.stall_grace_s, co.on_stall_stuck);
  // The guards before the compile, as run_cosimulation; the session checks them again.
  scheduler::refuse_beyond_limits(initial_, co, options_.out.has_value());
  model_ = scheduler::compile(initial_, initial_.sim.fidelity, co.hardware);
  // The plots' and the viewer's C-space map depends on the scenario alone: made on a thread
  // of its own while the run simulates (one thread: the other core runs the simulation).
  if (options_.out && (options_.plots || options_.viewer))
    obstacle_map_ = std::async(std::launch::async, [s = initial_] { report::obstacle_map(s, 1); });
}

void Simulation::set_output(const std::optional<std::filesystem::path>& out, bool force, bool plots,
                            bool viewer) {
  if (session_ || result_)
    throw InputError("the output folder is chosen before the run's first step");
  // The folder's rule is checked before anything changes: a refused folder keeps the old.
  std::unique_ptr<traces::OutputDir> dir;
  if (out) dir = std::make_unique<traces::OutputDir>(*out, traces::run_output_rule(force));
  plotters_.reset();  // before the folder they draw in
  out_ = std::move(dir);
  // gnuplot's start-up and font set-up while the run simulates (traces::GnuplotProcess).
  if (out_ && plots) plotters_ = std::make_unique<report::RunPlotters>(out_->staging());
  options_.out = out;
  options_.force = force;
  options_.plots = plots;
  options_.viewer = viewer;
  if (out_ && options_.staging_note) *options_.staging_note = out_->staging();
}

scheduler::CosimSession& Simulation::session() {
  if (!session_) {
    if (result_) throw InputError("the run is finished");
    // The viewer and the plots take the ADC samples and VCD values as they are written.
    if (out_ && (options_.plots || options_.viewer)) {
      traced_ = std::make_unique<report::TracedSeries>(initial_);
      options_.cosim.trace_tap = traced_.get();
    }
    session_ =
        std::make_unique<scheduler::CosimSession>(initial_, options_.cosim, out_.get(), model_);
    if (watch_) watch_->attach(session_->kernel());
  }
  return *session_;
}

const scheduler::CosimSession& Simulation::session() const {
  return const_cast<Simulation*>(this)->session();
}

const scenario::Scenario& Simulation::scenario() const {
  return session_ ? session_->scenario() : initial_;
}

SimTime Simulation::now() const { return session_ ? session_->now() : SimTime::ns(0); }

bool Simulation::over() const { return result_ || (session_ && session_->over()); }

scheduler::RunStatus Simulation::advance_to(SimTime t) {
  WallTimer timer{wall_s_};
  if (result_) throw InputError("advance_to: the run is finished");
  return session().advance_to(t);
}

scheduler::StepResult Simulation::step(std::string_view kind, SimTime limit) {
  WallTimer timer{wall_s_};
  if (result_) throw InputError("step: the run is finished");
  return session().step(kind, limit);
}

scheduler::CosimProbe Simulation::probe() const { return session().probe(); }

namespace {

// The key of a "key.path=value" (everything before the first '=').
std::string key_of(const std::string& set) { return set.substr(0, set.find('=')); }

bool starts_with_key(const std::string& key, std::string_view prefix) {
  return key.rfind(prefix, 0) == 0 &&
         (key.size() == prefix.size() || key[prefix.size()] == '.' || key[prefix.size()] == '[');
}

// The YAML text of one part of a scenario (the rest at defaults), to compare parts.
template <class Part>
std::string part_text(Part scenario::Scenario::*part, const scenario::Scenario& s) {
  scenario::Scenario only;
  only.*part = s.*part;
  return scenario::to_yaml(only);
}

}  // namespace

void Simulation::set(const std::vector<std::string>& sets) {
  WallTimer timer{wall_s_};
  if (result_) throw InputError("set: the run is finished");
  scheduler::CosimSession& run = session();
  for (const std::string& s : sets) {
    const std::string key = key_of(s);
    if (starts_with_key(key, "world") || starts_with_key(key, "host.targets") ||
        starts_with_key(key, "faults") || starts_with_key(key, "expect"))
      continue;
    throw InputError(scenario::format(scenario::Diagnostic{
        "--set " + s, 0, 0, key,
        key + ": cannot change during a run (world, host.targets, faults and expect can)"}));
  }
  const scenario::Scenario& now_sc = run.scenario();
  scenario::LoadResult r =
      scenario::load_scenario_from_string(scenario::to_yaml(now_sc), "<scenario>", sets);
  // The start pose and the legs that are over are the past: their checks against a world
  // changed now do not apply (a world moved onto the arm is a contact the watchdog finds).
  const std::size_t over_legs = run.legs_over();
  std::erase_if(r.diagnostics, [&](const scenario::Diagnostic& d) {
    if (d.key_path.rfind("host.start_theta", 0) == 0) return true;
    for (std::size_t i = 0; i < over_legs; ++i)
      if (d.key_path.rfind("host.targets[" + std::to_string(i) + "]", 0) == 0) return true;
    return false;
  });
  const scenario::Scenario next = load_or_throw(r);
  // The faults: the run's own first, then new ones opening at or after now.
  const auto& old_faults = now_sc.faults;
  if (next.faults.size() < old_faults.size())
    throw InputError("faults: a run's faults cannot be removed (it has " +
                     std::to_string(old_faults.size()) + ")");
  for (std::size_t i = 0; i < old_faults.size(); ++i) {
    scenario::Scenario a, b;
    a.faults = {old_faults[i]};
    b.faults = {next.faults[i]};
    if (scenario::to_yaml(a) != scenario::to_yaml(b))
      throw InputError("faults[" + std::to_string(i) + "]: a fault of the run cannot change");
  }
  for (std::size_t i = old_faults.size(); i < next.faults.size(); ++i)
    if (next.faults[i].from < run.now())
      throw InputError("faults[" + std::to_string(i) +
                       "].from: a fault added during the run opens at or after now (t=" +
                       std::to_string(run.now().seconds()) + " s)");
  // Targets first: the one change that the run's state may still refuse.
  run.set_targets(next.host.targets);
  if (part_text(&scenario::Scenario::world, now_sc) != part_text(&scenario::Scenario::world, next))
    run.set_world(next.world);
  for (std::size_t i = old_faults.size(); i < next.faults.size(); ++i)
    run.add_fault(next.faults[i]);
  run.set_expect(next.expect);
  edits_.push_back({run.now(), sets});
}

std::filesystem::path Simulation::staging() const {
  return out_ ? out_->staging() : std::filesystem::path();
}

const SimulationResult& Simulation::run() {
  if (result_) return *result_;
  {
    WallTimer timer{wall_s_};
    scheduler::CosimSession& s = session();
    const auto& progress = options_.cosim.progress;
    // In the batch's 1 s chunks (the chunks change nothing but how often progress is told).
    while (!s.over()) {
      s.advance_to(SimTime::s(s.now().count_ns() / 1'000'000'000 + 1));
      if (progress) progress(s.now(), max_time());
    }
  }
  return finish(true);
}

const SimulationResult& Simulation::finish(bool run_to_end) {
  if (result_) return *result_;
  SimulationResult r;
  {
    WallTimer timer{wall_s_};
    r.run = session().finish(run_to_end);
    if (watch_) watch_->detach();
  }
  std::future<void> plots;  // drawn while the summary and the viewer are written
  // The viewer's data but its summary, packed on a thread of its own while the traces are
  // hashed (not in wall_time_s: it overlaps the summary and the plots).
  // A long run whose series went over the tap's budget reads its files for the viewer, after
  // the hash (as without a tap), so the two do not hold their buffers at once.
  std::future<nlohmann::json> viewer;
  const bool overlap = !traced_ || !traced_->over_budget();
  if (out_ && !r.failed() && options_.viewer)
    viewer = std::async(overlap ? std::launch::async : std::launch::deferred, [this] {
      return report::viewer_series(initial_, out_->staging(), traced_.get());
    });
  if (!r.failed()) {
    WallTimer timer{wall_s_};
    write_outputs(r, plots);
  }
  r.wall_time_s = wall_s_;
  if (!r.failed()) r.summary["wall_time_s"] = wall_s_;
  if (out_ && !r.failed()) {
    out_->write("summary.json", traces::json_text(r.summary));
    if (viewer.valid()) {
      nlohmann::json d = viewer.get();
      report::add_viewer_summary(d, out_->staging() / "summary.json");
      report::write_viewer_page(std::move(d), out_->path("viewer.html"));
    }
    if (plots.valid()) plots.get();  // a plot's error is the run's
    out_->commit();
    r.out = out_->final_dir();
  } else if (out_) {
    plotters_.reset();
    out_->discard();  // a failed run writes nothing
  }
  result_ = std::move(r);
  return *result_;
}

void Simulation::write_outputs(SimulationResult& r, std::future<void>& plots) {
  const scenario::Scenario& now_sc = session_->scenario();
  if (out_) {
    out_->write("scenario.yaml", scenario::to_yaml(initial_));
  }
  r.expectation = report::check_expectations(now_sc, r.run);
  r.summary = report::run_summary(initial_, r.run, r.expectation, options_.cosim.shuffle_seed);
  if (out_ && options_.plots) {
    // The verdict in the plots: the run's result and the cause of the leg that ended it.
    report::RunVerdict v{r.summary.value("result", std::string()), ""};
    const nlohmann::json legs = r.summary.value("legs", nlohmann::json::array());
    for (std::size_t i = 0; i < legs.size(); ++i)
      if (legs[i].value("result", std::string()) != "reached")
        v.cause = "leg " + std::to_string(i) + " " + legs[i].value("result", std::string()) + ": " +
                  legs[i].value("reason", std::string());
    // Plots are not traces: the hash below and the viewer do not wait for them.
    plots = std::async(std::launch::async, [this, &now_sc, dir = out_->staging(), v] {
      report::write_run_plots(now_sc, dir, v, traced_.get(), plotters_.get());
    });
  }
  if (out_) r.summary["trace_sha256"] = traces::trace_sha256(out_->staging());
  if (!edits_.empty()) {
    nlohmann::json edits = nlohmann::json::array();
    for (const SimulationEdit& e : edits_)
      edits.push_back({{"t_s", e.time.seconds()}, {"set", e.sets}});
    r.summary["edits"] = edits;
  }
}

scheduler::timing::MonitorResult Simulation::timing_monitors() const {
  if (!result_ || result_->out.empty())
    throw InputError(
        "timing monitors: they read a finished run's outputs (finish a run with an "
        "output folder first)");
  const auto events = traces::find_trace(result_->out, "trace.events");  // or .gz
  if (!events)
    throw InputError("timing monitors: the run wrote no trace.events (sim.event_trace is off)");
  const scenario::Scenario& s = scenario();
  int groups = 0;
  for (const auto& e : controller::make_poll_schedule(s.controller.senscon))
    groups += e.address_change ? 1 : 0;
  const scheduler::timing::MonitorConfig mc{std::max(1, groups),
                                            s.hardware.layout.pairs_per_module};
  return scheduler::timing::monitor_trace(
      traces::read_event_trace(*events),
      scheduler::timing::read_adc_samples(result_->out / "adc_samples.csv"), mc);
}

}  // namespace skinsim
