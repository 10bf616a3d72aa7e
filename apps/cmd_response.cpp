// `skinsim response SCENARIO [--albedo R] [--target-size-m S] [--module M] -o DIR`: the
// paper's Fig. 5. A square target on the beam axis of one bench pair, swept from 0.25 to
// 8 in; for each distance the pulse photocurrent, the settled analog out of the module's
// receiver at the scenario's fidelity, and the ADC code. Writes DIR/response.csv
// (distance_m, distance_in, photocurrent_A, vout_V, code_count), DIR/calibration.json (the optical
// calibration and the measured detection distance) and DIR/response.png (gnuplot), in one
// rename when all of it is made; DIR follows the output folder rule of
// traces/output_dir.h (--force: also replace a folder made by another skinsim command).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cache_option.h"
#include "command.h"
#include "number_checks.h"
#include "scenario_options.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/json_io.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::apps {
namespace {

namespace hw = hardware_models;
namespace tr = traces;

struct ResponseOptions {
  ScenarioOptions scenario;
  double albedo = -1.0;         // < 0: the calibration albedo
  double target_size_m = -1.0;  // < 0: the calibration size
  int module = 0;
  std::string out_dir;
  bool no_plot = false;
  bool force = false;
  bool no_cache = false;  // --no-cache
};

// Largest distance (m) at which the photocurrent still reaches `threshold_a`, linearly
// interpolated between table rows; 0 if never.
double detection_distance_m(const std::vector<hw::ResponseRow>& rows, double threshold_a) {
  double best = 0.0;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const auto &a = rows[i], &b = rows[i + 1];
    if (a.photocurrent_a >= threshold_a && b.photocurrent_a < threshold_a) {
      const double f = (a.photocurrent_a - threshold_a) / (a.photocurrent_a - b.photocurrent_a);
      best = a.distance_m + f * (b.distance_m - a.distance_m);
    }
  }
  if (!rows.empty() && rows.back().photocurrent_a >= threshold_a) best = rows.back().distance_m;
  return best;
}

// Runs the sweep and writes the outputs.
int run_response(const ResponseOptions& o) {
  const scenario::Scenario s = load_from_options(o.scenario);
  const hw::HardwareParams& hwp = s.hardware;
  const hw::Fidelity fid = s.sim.fidelity;
  const double albedo = o.albedo >= 0 ? o.albedo : hwp.optics.calibration_albedo;
  const double size =
      o.target_size_m > 0 ? o.target_size_m : units::in_to_m(hwp.optics.calibration_size_in);
  if (albedo > 1.0) throw InputError("--albedo must be in [0, 1]");
  tr::OutputDir out(o.out_dir, tr::response_output_rule(o.force));
  if (o.module < 0 || o.module >= static_cast<int>(hwp.modules.size()))
    throw InputError("no module " + std::to_string(o.module) + " in hardware.modules");
  const hw::ModuleParams& module = hwp.modules[static_cast<std::size_t>(o.module)];
  // One ray bundle and one receiver model for the calibration and the sweep.
  const hw::Optics optics(hwp.optics, hwp.layout, s.sim.seed);
  const hw::OpticsCalibration cal = hw::calibrate_optical_scale(hwp, module, optics);
  const hw::ReceiverModel receiver = hw::compile_receiver(cal.receiver, module, fid);
  std::vector<hw::BenchTarget> targets;
  for (double d : hw::range_table_distances_m()) targets.push_back({d, size, albedo, 0.0, false});
  const auto rows = hw::response_curve(hwp, cal, receiver, targets, optics);

  std::string csv = "# skinsim response v1\n# types: real,real,real,real,int\n";
  csv += "distance_m,distance_in,photocurrent_A,vout_V,code_count\n";
  for (const auto& r : rows) {
    csv += tr::format_double(r.distance_m) + "," + tr::format_double(units::m_to_in(r.distance_m)) +
           "," + tr::format_double(r.photocurrent_a) + "," + tr::format_double(r.vout_v) + "," +
           tr::format_int(r.code) + "\n";
  }
  out.write("response.csv", csv);

  nlohmann::json j;
  j["scenario"] = s.name;
  j["fidelity"] = hw::fidelity_name(fid);
  j["module"] = o.module;
  j["target"] = {{"albedo", albedo}, {"size_m", size}};
  j["calibration"] = {{"responsivity_a_m2", cal.responsivity_a},
                      {"responsivity_calibrated", cal.responsivity_calibrated},
                      {"lock_threshold_a", cal.lock_threshold_a},
                      {"calibration_coupling_per_m2", cal.calibration_coupling_per_m2},
                      {"nominal_coupling_per_m2", cal.nominal_coupling_per_m2},
                      {"nominal_photocurrent_a", cal.nominal_photocurrent_a},
                      {"out_gain", cal.out_gain},
                      {"gain_calibrated", cal.gain_calibrated}};
  const double det = detection_distance_m(rows, cal.lock_threshold_a);
  j["detection_distance_m"] = det;
  j["detection_distance_in"] = units::m_to_in(det);
  const std::string calibration = tr::json_text(j);
  out.write("calibration.json", calibration);

  if (!o.no_plot) {
    std::vector<std::vector<double>> data;
    for (const auto& r : rows)
      data.push_back({units::m_to_in(r.distance_m), r.vout_v, static_cast<double>(r.code)});
    std::string gp = tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 600, "response.png");
    gp += tr::gnuplot_datablock("resp", {"distance_in", "vout_V", "code_count"}, data);
    // Distances in inches, as the paper's Fig. 5, and the target's size in inches too.
    gp += "set title " +
          tr::gnuplot_quote("Sensor response (Fig. 5): " + tr::format_double(units::m_to_in(size)) +
                            " in square target, albedo " + tr::format_double(albedo)) +
          " noenhanced\n";
    gp += "set xlabel 'distance (in)'\nset ylabel 'analog out (V)'\nset y2label 'ADC code'\n";
    gp += "set yrange [0:5.2]\nset y2range [0:266]\nset ytics nomirror\nset y2tics\nset grid\n";
    gp += "set key outside below horizontal\n";  // below the axes: never over the curve
    gp +=
        "plot $resp using 1:2 with lines lw 2 lc rgb '#3b528b' title 'analog out (settled)', "
        "$resp using 1:3 axes x1y2 with steps lc rgb '#21918c' title 'ADC code'\n";
    tr::run_gnuplot(out.staging(), "response.gp", gp);
  }
  throw_if_interrupted();
  out.commit();
  std::cout << calibration;
  return kOk;
}

// Registers the options and the callback of `skinsim response`.
void setup_response(CLI::App& sub, CommandContext& ctx) {
  auto opts = std::make_shared<ResponseOptions>();
  add_scenario_options(sub, opts->scenario);
  sub.add_option("--albedo", opts->albedo, "Target albedo (default: the calibration albedo)")
      ->check(CLI::Range(0.0, 1.0));
  sub.add_option("--target-size-m", opts->target_size_m,
                 "Side of the square target, m (default: the calibration size)")
      ->check(positive_number());
  sub.add_option("--module", opts->module, "Module whose receiver is used")
      ->check(CLI::Range(0, 7));
  sub.add_option("-o,--output", opts->out_dir, "Output folder")->required();
  sub.add_flag("--no-plot", opts->no_plot, "Skip the gnuplot figure");
  sub.add_flag("--force", opts->force,
               "Also replace an output folder made by another skinsim command");
  add_no_cache_option(sub, opts->no_cache);
  sub.callback([&ctx, opts] {
    const NoCacheScope cache(!opts->no_cache);
    ctx.exit_code = run_response(*opts);
  });
}

const bool registered =
    register_command({"response", "Analog out and ADC code against target distance (paper Fig. 5)",
                      &setup_response});

}  // namespace
}  // namespace skinsim::apps
