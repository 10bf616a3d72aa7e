// `skinsim receiver [SCENARIO] -o DIR`: one module's receiver on a bench, driven by a
// constant base pulse photocurrent and ambient light, optionally with a periodic foreign
// pulse train (another module's LED); writes DIR/receiver.csv (time_s, vout_V, v1_V, v2_V,
// vco_Hz, digital), DIR/receiver.params.json (every effective parameter) and
// DIR/receiver.cir, the ngspice deck of the same bench (the train as a PULSE source).
// --compare-spice runs ngspice on the deck and prints max |dV| of analog out; exit 1
// beyond --spice-tolerance-mv. DIR follows the output folder rule of `run` (complete or
// nothing, --force).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cache_option.h"
#include "cli.h"
#include "command.h"
#include "number_checks.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_bench.h"
#include "skinsim/hardware_models/receiver_fields.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/hardware_models/spice_deck.h"
#include "skinsim/scenario/load.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/gtkwave.h"
#include "skinsim/traces/json_io.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/traces/spawn.h"

namespace skinsim::apps {
namespace {

struct ReceiverOptions {
  std::string scenario;                // positional, optional: absent = the reference parameters
  std::string old_scenario, old_deck;  // the options of the old form, refused with a hint
  std::vector<std::string> sets;
  int module = 0;
  double pulse_a = 0.0, ambient_a = 0.0, ripple_a = 0.0;
  double duration_s = 0.0, sample_period_s = 0.0;
  double foreign_a = 0.0, foreign_hz = 0.0, foreign_delay_s = 0.0;
  double foreign_width_s = -1.0;  // < 0: the module's own pulse width
  std::string fidelity = "circuit";
  std::string output;  // the folder
  bool force = false;
  bool compare_spice = false;
  double spice_tolerance_mv = 10.0;  // the ngspice check's allowance (docs/receiver.md)
  bool no_cache = false;             // --no-cache
};

// The first rows are the start-up, where the two integrators differ most: left out, as
// in the SpiceReference test (docs/receiver.md).
constexpr double kCompareFromS = 50e-6;

// The deck's wrdata target as an absolute path: ngspice resolves it against its own
// working folder, so a relative one would land beside the deck only when started there.
std::string spice_output_path(const std::filesystem::path& dir) {
  const std::string out =
      (std::filesystem::absolute(dir) / "receiver.out").lexically_normal().string();
  if (out.find_first_of(" \t\n\"") != std::string::npos)
    throw InputError("receiver: -o " + dir.string() +
                     ": ngspice's wrdata cannot write to a path with white space or quotes");
  return out;
}

// Runs ngspice in batch on `deck` (its log into `log`); the wrdata rows (time, vout).
std::vector<std::pair<double, double>> run_ngspice(const std::filesystem::path& deck,
                                                   const std::filesystem::path& wrdata,
                                                   const std::filesystem::path& log) {
  if (traces::find_on_path("ngspice").empty())
    throw InputError(
        "receiver: --compare-spice needs ngspice on PATH (tools/setup.sh installs it)");
  const traces::SpawnResult r = traces::spawn_and_wait({"ngspice", "-b", deck.string()}, log);
  if (!r.spawn_error.empty() || r.exit_status != 0)
    throw NumericalError("ngspice", 0.0,
                         "ngspice -b " + deck.string() + " failed" +
                             (r.spawn_error.empty() ? "" : ": " + r.spawn_error) + "\n" +
                             r.stderr_text);
  std::vector<std::pair<double, double>> rows;
  std::istringstream in(traces::read_file(wrdata));
  double t = 0, v = 0, v1 = 0, v2 = 0;
  while (in >> t >> v >> v1 >> v2)
    if (rows.empty() || t > rows.back().first) rows.emplace_back(t, v);
  if (rows.size() < 2) throw NumericalError("ngspice", 0.0, "no waveform in " + wrdata.string());
  return rows;
}

// ngspice's analog out at t, linearly interpolated (clamped to its ends).
double wave_at(const std::vector<std::pair<double, double>>& w, double t) {
  const auto it = std::lower_bound(w.begin(), w.end(), std::make_pair(t, -HUGE_VAL));
  if (it == w.begin()) return w.front().second;
  if (it == w.end()) return w.back().second;
  const auto& [t1, v1] = *it;
  const auto& [t0, v0] = *(it - 1);
  return v0 + (t - t0) / (t1 - t0) * (v1 - v0);
}

int run_receiver(const ReceiverOptions& o) {
  if (!o.old_scenario.empty())
    throw InputError(
        "receiver: --scenario is gone: give the scenario first, as every command "
        "does (skinsim receiver " +
        o.old_scenario + " -o DIR ...)");
  if (!o.old_deck.empty())
    throw InputError(
        "receiver: --spice-deck is gone: the deck is always written, as "
        "DIR/receiver.cir (-o DIR)");
  if (std::filesystem::path(o.output).extension() == ".csv")
    throw InputError("receiver: -o " + o.output +
                     " looks like the old form's CSV file: -o takes a folder now, "
                     "and the CSV is DIR/receiver.csv");
  hardware_models::HardwareParams hw;
  if (!o.scenario.empty()) {
    std::vector<std::string> sets = o.sets;
    const auto& forced = cli_limits().scenario_sets;
    sets.insert(sets.end(), forced.begin(), forced.end());
    hw = scenario::load_scenario_or_throw(o.scenario, sets).hardware;
  } else if (!o.sets.empty()) {
    throw InputError("receiver: --set needs a scenario (skinsim receiver SCENARIO --set ...)");
  }
  traces::OutputDir out(o.output, traces::receiver_output_rule(o.force));
  const std::string spice_out = spice_output_path(o.output);
  hardware_models::ReceiverBenchOptions bo;
  bo.module = o.module;
  bo.pulse_a = o.pulse_a;
  bo.ambient_a = o.ambient_a;
  bo.ripple_a = o.ripple_a;
  bo.duration_s = o.duration_s;
  bo.sample_period_s = o.sample_period_s;
  bo.foreign_a = o.foreign_a;
  bo.foreign_hz = o.foreign_hz;
  bo.foreign_delay_s = o.foreign_delay_s;
  bo.foreign_width_s = o.foreign_width_s;
  bo.fidelity = hardware_models::parse_fidelity(o.fidelity);
  std::string csv = "# skinsim receiver bench v1\n# types: real,real,real,real,real,int\n";
  csv += "time_s,vout_V,v1_V,v2_V,vco_Hz,digital\n";
  std::vector<std::pair<double, double>> vout;  // (t, analog out) for --compare-spice
  const hardware_models::ReceiverBench bench =
      hardware_models::run_receiver_bench(hw, bo, [&](const hardware_models::ReceiverBenchRow& r) {
        csv += traces::format_double(r.t_s) + "," + traces::format_double(r.vout_v) + "," +
               traces::format_double(r.v1_v) + "," + traces::format_double(r.v2_v) + "," +
               traces::format_double(r.vco_hz) + "," + (r.digital ? "1" : "0") + "\n";
        vout.emplace_back(r.t_s, r.vout_v);
      });
  const hardware_models::ReceiverCalibration& cal = bench.calibration;
  const hardware_models::ReceiverParams& params = cal.params;
  const auto& module = hw.modules[static_cast<std::size_t>(o.module)];
  const hardware_models::ForeignTrain& train = bench.train;
  const hardware_models::ReceiverInput& in = bench.input;
  throw_if_interrupted();

  nlohmann::ordered_json j;
  j["fidelity"] = hardware_models::fidelity_name(bo.fidelity);
  j["module"] = o.module;
  j["module_f0_hz"] = module.f0_hz;
  j["module_phase0_cycles"] = module.phase0;
  nlohmann::ordered_json r;
  hardware_models::for_each_receiver_field(params,
                                           [&](const char* name, double v) { r[name] = v; });
  j["receiver"] = r;
  j["input"] = {{"pulse_photocurrent_a", o.pulse_a},
                {"ambient_a", o.ambient_a},
                {"ambient_ripple_a", o.ripple_a},
                {"ambient_ripple_hz", in.ambient_ripple_hz}};
  if (train.amplitude_a > 0.0)
    j["input"]["foreign_train"] = {{"amplitude_a", train.amplitude_a},
                                   {"frequency_hz", train.frequency_hz},
                                   {"delay_s", train.delay_s},
                                   {"width_s", train.width_s},
                                   {"pulses", bench.foreign_pulses}};
  j["bench"] = {{"duration_s", o.duration_s}, {"sample_period_s", o.sample_period_s}};
  j["derived"] = {{"digital_threshold_v1_rise_v", hardware_models::digital_threshold_v(params)},
                  {"lock_threshold_photocurrent_a", cal.lock_threshold_a},
                  {"nominal_photocurrent_a", cal.nominal_photocurrent_a},
                  {"settled_analog_out_v", bench.settled_analog_out_v}};

  hardware_models::SpiceBench spice;
  spice.input = in;
  spice.input.foreign.clear();  // the same light, written as a PULSE source
  spice.foreign_train = train;
  spice.duration_s = o.duration_s;
  spice.output_file = spice_out;  // where the folder will be, for a later ngspice run
  out.write("receiver.cir", hardware_models::spice_deck(params, module, spice));
  int code = kOk;
  if (o.compare_spice) {
    // The same deck, writing into the staging folder (so receiver.out is published with it).
    spice.output_file = out.path("receiver.out").string();
    const std::filesystem::path run_deck = out.path("receiver.run.cir");
    traces::write_file_atomic(run_deck, hardware_models::spice_deck(params, module, spice));
    const auto wave = run_ngspice(run_deck, spice.output_file, out.path("ngspice.log"));
    std::filesystem::remove(run_deck);
    double worst_v = 0.0, worst_t = 0.0;
    std::size_t compared = 0;
    for (const auto& [t, v] : vout) {
      if (t < kCompareFromS) continue;
      ++compared;
      const double d = std::abs(v - wave_at(wave, t));
      if (d > worst_v) worst_v = d, worst_t = t;
    }
    const bool ok = worst_v * 1e3 <= o.spice_tolerance_mv;
    j["compare_spice"] = {{"max_abs_dv_mV", worst_v * 1e3},
                          {"at_time_s", worst_t},
                          {"rows_compared", compared},
                          {"from_time_s", kCompareFromS},
                          {"tolerance_mV", o.spice_tolerance_mv},
                          {"within_tolerance", ok}};
    char line[200];
    std::snprintf(line, sizeof line,
                  "receiver vs ngspice: max |dV| of analog out %.3f mV at t=%.6g s over %zu rows "
                  "from %g s (tolerance %g mV): %s\n",
                  worst_v * 1e3, worst_t, compared, kCompareFromS, o.spice_tolerance_mv,
                  ok ? "within" : "BEYOND");
    std::cout << line;
    if (!ok) code = kFailed;
  }
  // Everything is computed: now write, so a failure above leaves no output behind.
  out.write("receiver.csv", csv);
  out.write("receiver.params.json", traces::json_text(j));
  throw_if_interrupted();
  out.commit();
  return code;
}

// Declares the options of `skinsim receiver`.
void setup_receiver(CLI::App& sub, CommandContext& ctx) {
  auto o = std::make_shared<ReceiverOptions>();
  sub.add_option("file", o->scenario, "Scenario YAML (default: the reference parameters)");
  sub.add_option("--set", o->sets, "key.path=value override (with a scenario)");
  sub.add_option("--scenario", o->old_scenario, "(old form, refused)")->group("");
  sub.add_option("--module", o->module, "Module 0-4 (sets f0)");
  sub.add_option("--pulse-photocurrent-a", o->pulse_a, "Photocurrent while the LED is on")
      ->required();
  sub.add_option("--ambient-a", o->ambient_a, "Ambient DC photocurrent")->required();
  sub.add_option("--ambient-ripple-a", o->ripple_a, "Ambient ripple amplitude");
  sub.add_option("--duration-s", o->duration_s, "Simulated time")->required();
  sub.add_option("--sample-period-s", o->sample_period_s, "CSV row spacing")->required();
  sub.add_option("--fidelity", o->fidelity, "circuit or envelope")
      ->check(CLI::IsMember({"circuit", "envelope"}));
  sub.add_option("-o,--output", o->output,
                 "Output folder: receiver.csv, receiver.params.json, receiver.cir")
      ->required();
  sub.add_flag("--force", o->force,
               "Also replace an output folder made by another skinsim command");
  sub.add_option("--spice-deck", o->old_deck, "(old form, refused)")->group("");
  sub.add_flag("--compare-spice", o->compare_spice,
               "Run ngspice on the deck; print max |dV| of analog out, exit 1 beyond tolerance");
  sub.add_option("--spice-tolerance-mv", o->spice_tolerance_mv,
                 "Allowed max |dV| for --compare-spice, mV (default 10)")
      ->check(positive_number());
  auto* fa = sub.add_option("--foreign-photocurrent-a", o->foreign_a,
                            "Foreign light: photocurrent of another module's LED pulses");
  auto* fh = sub.add_option("--foreign-hz", o->foreign_hz, "Foreign pulse rate (Hz)");
  sub.add_option("--foreign-delay-s", o->foreign_delay_s, "Start of the first foreign pulse")
      ->needs(fa);
  sub.add_option("--foreign-width-s", o->foreign_width_s,
                 "Foreign pulse width (default: receiver.pulse_width_s)")
      ->needs(fa);
  fa->needs(fh);
  fh->needs(fa);
  add_no_cache_option(sub, o->no_cache);
  sub.callback([&ctx, o] {
    const NoCacheScope cache(!o->no_cache);
    ctx.exit_code = run_receiver(*o);
  });
}

const bool registered = register_command(
    {"receiver", "One module's receiver on a bench: waveforms as CSV, optional ngspice deck",
     &setup_receiver});

}  // namespace
}  // namespace skinsim::apps
