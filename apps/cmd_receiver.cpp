// `skinsim receiver`: one module's receiver on a bench, driven by a constant base pulse
// photocurrent and ambient light, optionally with a periodic foreign pulse train (another
// module's LED); writes FILE.csv (time_s,vout_v,v1_v,v2_v,vco_hz,digital), FILE.params.json
// (every effective parameter) and optionally an ngspice deck of the same bench (the train
// as a PULSE source). Outputs are written completely (temporary file, then rename) or not
// at all, and only to new paths or regular files (checked before the bench runs).
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cache_option.h"
#include "command.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_bench.h"
#include "skinsim/hardware_models/receiver_fields.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/hardware_models/spice_deck.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/json_io.h"
#if __has_include("skinsim/scenario/load.h")
#include "skinsim/scenario/load.h"
#define SKINSIM_RECEIVER_HAS_SCENARIO 1
#endif

namespace skinsim::apps {
namespace {

struct ReceiverOptions {
  std::string scenario;
  std::vector<std::string> sets;
  int module = 0;
  double pulse_a = 0.0, ambient_a = 0.0, ripple_a = 0.0;
  double duration_s = 0.0, sample_period_s = 0.0;
  double foreign_a = 0.0, foreign_hz = 0.0, foreign_delay_s = 0.0;
  double foreign_width_s = -1.0;  // < 0: the module's own pulse width
  std::string fidelity = "circuit";
  std::string output;
  std::string spice_deck;
  bool no_cache = false;  // --no-cache
};

// The sibling file FILE.params.json of FILE.csv.
std::string params_path(const std::string& csv) {
  std::filesystem::path p(csv);
  if (p.extension() == ".csv") p.replace_extension("");
  return p.string() + ".params.json";
}

// Runs the bench and writes every output.
// The deck's wrdata target, DECK.out, as an absolute path: ngspice resolves it against its
// own working folder, so a relative one would land beside the deck only when started there.
std::string spice_output_path(const std::string& deck) {
  const std::string out =
      std::filesystem::absolute(deck).replace_extension(".out").lexically_normal().string();
  if (out.find_first_of(" \t\n\"") != std::string::npos)
    throw InputError("receiver: --spice-deck " + deck +
                     ": ngspice's wrdata cannot write to a path with white space or quotes");
  return out;
}

int run_receiver(const ReceiverOptions& o) {
  hardware_models::HardwareParams hw;
  if (!o.scenario.empty()) {
#ifdef SKINSIM_RECEIVER_HAS_SCENARIO
    hw = scenario::load_scenario_or_throw(o.scenario, o.sets).hardware;
#else
    throw InputError("receiver: this build has no scenario loader; omit --scenario");
#endif
  } else if (!o.sets.empty()) {
    throw InputError("receiver: --set needs --scenario");
  }
  for (const std::string& f : {o.output, params_path(o.output), o.spice_deck})
    if (!f.empty()) traces::check_output_file(f);
  if (!o.spice_deck.empty() && (std::filesystem::weakly_canonical(o.spice_deck) ==
                                    std::filesystem::weakly_canonical(o.output) ||
                                std::filesystem::weakly_canonical(o.spice_deck) ==
                                    std::filesystem::weakly_canonical(params_path(o.output))))
    throw InputError("receiver: --spice-deck " + o.spice_deck +
                     " is one of the other outputs (-o and its .params.json): one would "
                     "overwrite the other");
  const std::string spice_out = o.spice_deck.empty() ? "" : spice_output_path(o.spice_deck);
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
  std::ostringstream csv;
  csv.precision(10);
  csv << "time_s,vout_v,v1_v,v2_v,vco_hz,digital\n";
  const hardware_models::ReceiverBench bench =
      hardware_models::run_receiver_bench(hw, bo, [&](const hardware_models::ReceiverBenchRow& r) {
        csv << r.t_s << "," << r.vout_v << "," << r.v1_v << "," << r.v2_v << "," << r.vco_hz << ","
            << (r.digital ? 1 : 0) << "\n";
      });
  const hardware_models::ReceiverCalibration& cal = bench.calibration;
  const hardware_models::ReceiverParams& params = cal.params;
  const auto& module = hw.modules[static_cast<std::size_t>(o.module)];
  const hardware_models::ForeignTrain& train = bench.train;
  const hardware_models::ReceiverInput& in = bench.input;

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

  std::string deck;
  if (!o.spice_deck.empty()) {
    hardware_models::SpiceBench spice;
    spice.input = in;
    spice.input.foreign.clear();  // the same light, written as a PULSE source
    spice.foreign_train = train;
    spice.duration_s = o.duration_s;
    spice.output_file = spice_out;
    deck = hardware_models::spice_deck(params, module, spice);
  }
  // Everything is computed: now write, so a failure above leaves no output behind.
  const std::string params_text = traces::json_text(j);
  throw_if_interrupted();
  traces::write_file_atomic(o.output, csv.str());
  traces::write_file_atomic(params_path(o.output), params_text);
  if (!deck.empty()) traces::write_file_atomic(o.spice_deck, deck);
  return kOk;
}

// Declares the options of `skinsim receiver`.
void setup_receiver(CLI::App& sub, CommandContext& ctx) {
  auto o = std::make_shared<ReceiverOptions>();
  sub.add_option("--scenario", o->scenario, "Scenario YAML (default: reference parameters)");
  sub.add_option("--set", o->sets, "key.path=value override (with --scenario)");
  sub.add_option("--module", o->module, "Module 0-4 (sets f0)");
  sub.add_option("--pulse-photocurrent-a", o->pulse_a, "Photocurrent while the LED is on")
      ->required();
  sub.add_option("--ambient-a", o->ambient_a, "Ambient DC photocurrent")->required();
  sub.add_option("--ambient-ripple-a", o->ripple_a, "Ambient ripple amplitude");
  sub.add_option("--duration-s", o->duration_s, "Simulated time")->required();
  sub.add_option("--sample-period-s", o->sample_period_s, "CSV row spacing")->required();
  sub.add_option("--fidelity", o->fidelity, "circuit or envelope")
      ->check(CLI::IsMember({"circuit", "envelope"}));
  sub.add_option("-o,--output", o->output, "Output CSV")->required();
  sub.add_option("--spice-deck", o->spice_deck, "Also write the bench as an ngspice deck");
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
