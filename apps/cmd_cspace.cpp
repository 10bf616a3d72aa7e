// `skinsim cspace SCENARIO -o DIR [--step-deg S] [--threads N] [--joint-range] [--no-plot]`:
// the true configuration space of the scenario's arm and obstacles (issue 3), computed on
// both cores. Writes DIR/cspace.csv (theta1_deg,theta2_deg,clearance_m,in_limits; rows by
// theta2 then theta1; clearance <= 0 means collision, in_limits 0 marks cells outside the
// joint limits) and DIR/cspace.png + DIR/cspace.svg in the style of the paper's Fig. 16
// (theta1 horizontal, theta2 vertical, degrees; obstacles black, joint-limit regions
// hatched), with cspace_plot.dat and cspace.gp (the plot's data and script). DIR follows
// the output folder rule of traces/output_dir.h (--force: also replace a folder made by
// another skinsim command); everything is produced in a staging folder published in one
// rename when all of it succeeded, so DIR never holds a partial set.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "scenario_options.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/models/cspace.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::apps {
namespace {

namespace fs = std::filesystem;
namespace tr = skinsim::traces;

struct CspaceOptions {
  ScenarioOptions scenario;
  std::string out_dir;
  double step_deg = 1.0;
  int threads = 2;
  bool joint_range = false;
  bool no_plot = false;
  bool force = false;
};

// An angle on the grid as text without accumulated binary noise (nanodegree rounding).
std::string angle_text(double deg) { return tr::format_double(std::round(deg * 1e9) / 1e9); }

// The CSV table of the map.
std::string cspace_csv(const models::CspaceMap& map) {
  std::string out = "theta1_deg,theta2_deg,clearance_m,in_limits\n";
  out.reserve(out.size() + map.clearance_m.size() * 40);
  for (int i2 = 0; i2 < map.n2; ++i2) {
    for (int i1 = 0; i1 < map.n1; ++i1) {
      out += angle_text(map.theta1_deg(i1));
      out += ',';
      out += angle_text(map.theta2_deg(i2));
      out += ',';
      tr::append_double(out, map.clearance_at(i1, i2));
      out += map.limits_ok(i1, i2) ? ",1\n" : ",0\n";
    }
  }
  return out;
}

// gnuplot image data: x y class, one scan line per theta2 (blank line between).
// Classes: 0 free, 1 obstacle, 2 free outside the limits, 3 obstacle outside the limits.
std::string plot_data(const models::CspaceMap& map) {
  std::string out;
  for (int i2 = 0; i2 < map.n2; ++i2) {
    for (int i1 = 0; i1 < map.n1; ++i1) {
      const int cls = (map.collides(i1, i2) ? 1 : 0) + (map.limits_ok(i1, i2) ? 0 : 2);
      out += angle_text(map.theta1_deg(i1)) + ' ' + angle_text(map.theta2_deg(i2)) + ' ' +
             std::to_string(cls) + '\n';
    }
    out += '\n';
  }
  return out;
}

// The plot commands shared by the PNG and the SVG.
std::string plot_body(const models::CspaceMap& map, const models::ArmGeometryParams& arm,
                      const std::string& title) {
  const double h = 0.5 * map.grid.step_deg;
  const double x0 = map.theta1_deg(0) - h, x1 = map.theta1_deg(map.n1 - 1) + h;
  const double y0 = map.theta2_deg(0) - h, y1 = map.theta2_deg(map.n2 - 1) + h;
  auto num = [](double v) { return tr::format_double(v); };
  std::string s;
  s += "set title " + tr::gnuplot_quote(title) + "\n";
  s += "set xlabel 'Theta 1 (deg)'\nset ylabel 'Theta 2 (deg)'\n";
  s += "set xrange [" + num(x0) + ":" + num(x1) + "]\nset yrange [" + num(y0) + ":" + num(y1) +
       "]\n";
  s += "set size ratio -1\nset xtics 30 out nomirror\nset ytics 30 out nomirror\nset grid front lc "
       "rgb '#bbbbbb'\n";
  // Piecewise constant: each class fills its unit bin of the colour range.
  s += "set palette defined (-0.5 'white', 0.5 'white', 0.5 'black', 1.5 'black', "
       "1.5 '#e4e4e4', 2.5 '#e4e4e4', 2.5 '#606060', 3.5 '#606060')\n";
  s += "set cbrange [-0.5:3.5]\nunset colorbox\n";
  s += "set key outside below horizontal\n";
  // Hatch the four bands outside the joint-limit rectangle, then outline the rectangle.
  const double l1 = arm.theta1_min_deg, l2 = arm.theta1_max_deg;
  const double m1 = arm.theta2_min_deg, m2 = arm.theta2_max_deg;
  const std::string hatch = " fc rgb '#404040' fs transparent pattern 4 noborder front\n";
  int id = 1;
  auto rect = [&](double ax, double ay, double bx, double by, const std::string& style) {
    s += "set object " + std::to_string(id++) + " rect from " + num(ax) + "," + num(ay) + " to " +
         num(bx) + "," + num(by) + style;
  };
  if (l1 > x0) rect(x0, y0, l1, y1, hatch);
  if (l2 < x1) rect(l2, y0, x1, y1, hatch);
  if (m1 > y0) rect(std::max(l1, x0), y0, std::min(l2, x1), m1, hatch);
  if (m2 < y1) rect(std::max(l1, x0), m2, std::min(l2, x1), y1, hatch);
  rect(l1, m1, l2, m2, " fs empty border lc rgb '#1f4fbf' lw 1.5 dt 2 front\n");
  s += "plot 'cspace_plot.dat' using 1:2:3 with image notitle, \\\n";
  s += "  keyentry with boxes fs solid 1.0 fc rgb 'black' title 'C-space obstacle (clearance <= "
       "0)', \\\n";
  s += "  keyentry with boxes fs transparent pattern 4 fc rgb '#404040' title 'outside joint "
       "limits', \\\n";
  s += "  keyentry with lines dt 2 lw 1.5 lc rgb '#1f4fbf' title 'joint limits'\n";
  return s;
}

// Computes the map and writes all outputs; returns the exit code.
int run_cspace(const CspaceOptions& opts) {
  const scenario::Scenario s = load_from_options(opts.scenario);
  // Below 0.1 deg the map (3600^2 cells and more, a CSV of 500 MB) outgrows memory and time.
  if (!(opts.step_deg >= 0.1 && opts.step_deg <= 90.0))
    throw InputError("--step-deg must be in [0.1, 90] deg, got " +
                     tr::format_double(opts.step_deg));
  if (opts.threads < 1) throw InputError("--threads must be >= 1");
  tr::OutputDir out(opts.out_dir, tr::cspace_output_rule(opts.force));
  const models::World world(s.world, s.arm.geometry);
  const models::CspaceGrid grid = opts.joint_range
                                      ? models::joint_range_grid(s.arm.geometry, opts.step_deg)
                                      : models::CspaceGrid{-180, 180, -180, 180, opts.step_deg};
  const models::CspaceMap map = models::compute_cspace(world, grid, opts.threads);
  throw_if_interrupted();

  out.write("cspace.csv", cspace_csv(map));
  std::vector<std::string> produced = {"cspace.csv"};
  if (!opts.no_plot) {
    out.write("cspace_plot.dat", plot_data(map));
    const std::string title =
        "Configuration space: " + s.name + " (" + tr::format_double(opts.step_deg) + " deg grid)";
    const std::string body = plot_body(map, s.arm.geometry, title);
    std::string script = tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 900, "cspace.png") + body;
    script += tr::gnuplot_terminal(tr::PlotFormat::kSvg, 900, 900, "cspace.svg") + "replot\n";
    try {
      tr::run_gnuplot(out.staging(), "cspace.gp", script);
    } catch (const tr::GnuplotError& e) {
      throw_if_interrupted();
      std::cerr << "skinsim cspace: plotting failed, nothing written to " << opts.out_dir << ": "
                << e.what() << "\n";
      return kInternal;
    }
    for (const char* f : {"cspace.png", "cspace.svg"}) {
      if (!fs::exists(out.staging() / f)) {
        std::cerr << "skinsim cspace: gnuplot did not produce " << f << ", nothing written\n";
        return kInternal;
      }
      produced.push_back(f);
    }
  }
  throw_if_interrupted();
  out.commit();
  std::size_t in_limits = 0, colliding = 0;
  for (std::size_t k = 0; k < map.clearance_m.size(); ++k) {
    if (!map.in_limits[k]) continue;
    ++in_limits;
    colliding += map.clearance_m[k] <= 0.0 ? 1 : 0;
  }
  std::cout << "cspace: " << map.n1 << " x " << map.n2 << " cells, step " << opts.step_deg
            << " deg; inside the joint limits " << colliding << " of " << in_limits
            << " cells collide; wrote";
  for (const auto& f : produced) std::cout << " " << (fs::path(opts.out_dir) / f).string();
  std::cout << "\n";
  return kOk;
}

// Registers the options and the callback of `skinsim cspace`.
void setup_cspace(CLI::App& sub, CommandContext& ctx) {
  auto opts = std::make_shared<CspaceOptions>();
  add_scenario_options(sub, opts->scenario);
  sub.add_option("-o,--out", opts->out_dir, "Output folder")->required();
  sub.add_option("--step-deg", opts->step_deg, "Grid step in both joint angles, deg (0.1..90)");
  sub.add_option("--threads", opts->threads, "Worker threads (result is identical for any)")
      ->check(CLI::Range(1, 64));
  sub.add_flag("--joint-range", opts->joint_range,
               "Grid over the joint limits only (default: -180..180 deg in both joints)");
  sub.add_flag("--no-plot", opts->no_plot, "Write only cspace.csv (no gnuplot)");
  sub.add_flag("--force", opts->force,
               "Also replace an output folder made by another skinsim command");
  sub.callback([&ctx, opts] { ctx.exit_code = run_cspace(*opts); });
}

const bool registered = register_command(
    {"cspace", "True configuration space (clearance map) of the scenario, CSV and Fig. 16 plot",
     &setup_cspace});

}  // namespace
}  // namespace skinsim::apps
