// The gallery of a kind "worlds" study (see outputs.h): each failed case's path over the
// true C-space map of its world, regenerated from (worlds seed, index) and the case's
// scenario, drawn with gnuplot from the path kept in the case record.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "outputs.h"
#include "skinsim/core/error.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/worlds/generate.h"
#include "worlds_case.h"

namespace skinsim::sweep::detail {
namespace {

namespace fs = std::filesystem;
namespace tr = skinsim::traces;
using Rows = std::vector<std::vector<double>>;

// gnuplot image rows of the map: 0 free beyond the following distance, 1 closer than
// it, 2 collision (clearance <= 0).
Rows map_rows(const worlds::GeneratedWorld& w) {
  Rows rows;
  const models::CspaceMap& m = w.map;
  for (int i2 = 0; i2 < m.n2; ++i2)
    for (int i1 = 0; i1 < m.n1; ++i1) {
      const double c = m.clearance_at(i1, i2);
      rows.push_back({m.theta1_deg(i1), m.theta2_deg(i2),
                      c <= 0                       ? 2.0
                      : c < w.following_distance_m ? 1.0
                                                   : 0.0});
    }
  return rows;
}

// Points (x, y) from two series; one NaN row when there are none (gnuplot needs a row).
Rows points(const std::vector<double>& x, const std::vector<double>& y) {
  Rows rows;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) rows.push_back({x[i], y[i]});
  if (rows.empty()) rows.push_back({NAN, NAN});
  return rows;
}

// Draws one failed case into dir/stem.png (its data files and script removed after).
void draw(const Study& s, const CaseRecord& r, const fs::path& dir, const std::string& stem) {
  const scenario::LoadResult loaded = scenario::load_scenario_from_string(
      s.base_scenario_text, s.base_scenario.string(), set_strings(r.c.sets));
  if (!loaded.ok()) throw InputError(scenario::format(loaded.diagnostics));
  worlds::WorldGenParams p = s.worlds->params;
  p.threads = 1;
  const worlds::GeneratedWorld w =
      worlds::generate_world(p, loaded.scenario, s.worlds->seed, r.c.world.value_or(0));
  const CaseMetrics& m = r.metrics;
  const auto& mode = series_of(m, kPathMode);
  const auto& t1 = series_of(m, kPathTheta1);
  const auto& t2 = series_of(m, kPathTheta2);
  std::vector<double> f1, f2;
  for (std::size_t i = 0; i < std::min({mode.size(), t1.size(), t2.size()}); ++i)
    if (mode[i] == 1) f1.push_back(t1[i]), f2.push_back(t2[i]);
  const std::vector<std::pair<std::string, Rows>> data = {
      {"map", map_rows(w)},
      {"path", points(t1, t2)},
      {"follow", points(f1, f2)},
      {"hits", points(series_of(m, kHitTheta1), series_of(m, kHitTheta2))},
      {"leaves", points(series_of(m, kLeaveTheta1), series_of(m, kLeaveTheta2))},
      {"start", Rows{{w.start_theta1_deg, w.start_theta2_deg}}},
      {"target", Rows{{w.target_theta1_deg, w.target_theta2_deg}}}};
  std::vector<fs::path> temporary;
  for (const auto& [name, rows] : data) {
    temporary.push_back(dir / (stem + "." + name + ".dat"));
    tr::write_gnuplot_data(temporary.back(), {"theta1_deg", "theta2_deg", "value"}, rows);
  }
  auto file = [&](const char* name) { return tr::gnuplot_quote(stem + "." + name + ".dat"); };
  const auto& g = loaded.scenario.arm.geometry;
  auto num = [](double v) { return tr::format_double(v); };
  std::string gp = tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 1000, stem + ".png");
  gp += "set title " +
        tr::gnuplot_quote(w.id + ": expected " + label_of(m, "expected") + ", got " +
                          label_of(m, "got") + " (" + label_of(m, "outcome") + ", case " +
                          std::to_string(r.c.index) + ")") +
        "\n";
  gp += "set xlabel 'Theta 1 (deg)'\nset ylabel 'Theta 2 (deg)'\nset size ratio -1\n";
  gp += "set xrange [" + num(g.theta1_min_deg) + ":" + num(g.theta1_max_deg) + "]\n";
  gp += "set yrange [" + num(g.theta2_min_deg) + ":" + num(g.theta2_max_deg) + "]\n";
  gp += "set palette defined (0 'white', 1 '#d0d0d0', 2 '#505050')\nset cbrange [0:2]\n";
  gp += "unset colorbox\nset key outside below horizontal\nset grid front lc rgb '#cccccc'\n";
  gp += "plot " + file("map") + " using 1:2:3 with image notitle, \\\n";
  gp += "  keyentry with boxes fs solid 1.0 fc rgb '#505050' title 'C-space obstacle', \\\n";
  gp +=
      "  keyentry with boxes fs solid 1.0 fc rgb '#d0d0d0' title 'closer than following "
      "distance', \\\n";
  gp += "  " + file("path") + " using 1:2 with lines lw 1.2 lc rgb '#1f4fbf' title 'path', \\\n";
  gp += "  " + file("follow") +
        " using 1:2 with points pt 7 ps 0.3 lc rgb '#d62728' title 'following', \\\n";
  gp +=
      "  " + file("hits") + " using 1:2 with points pt 9 ps 1.6 lc rgb '#ff7f0e' title 'hit', \\\n";
  gp += "  " + file("leaves") +
        " using 1:2 with points pt 5 ps 1.3 lc rgb '#2ca02c' title 'leave', \\\n";
  gp += "  " + file("start") +
        " using 1:2 with points pt 6 ps 2.2 lw 2 lc rgb 'black' title 'S', \\\n";
  gp +=
      "  " + file("target") + " using 1:2 with points pt 3 ps 2.2 lw 2 lc rgb 'black' title 'T'\n";
  tr::run_gnuplot(dir, stem + ".gp", gp);
  temporary.push_back(dir / (stem + ".gp"));
  std::error_code ec;
  for (const fs::path& f : temporary) fs::remove(f, ec);
  if (!fs::exists(dir / (stem + ".png")))
    throw InputError("gnuplot did not produce " + (dir / (stem + ".png")).string());
}

}  // namespace

std::vector<std::string> write_gallery(const Study& s, const std::vector<CaseRecord>& records,
                                       const fs::path& dir, unsigned jobs, bool quiet) {
  std::vector<const CaseRecord*> failed;
  std::vector<std::string> stems;
  const bool one_case_per_world = records.size() == s.worlds->params.count;
  for (const CaseRecord& r : records) {
    if (label_of(r.metrics, "outcome") == "correct") continue;
    failed.push_back(&r);
    std::string stem = label_of(r.metrics, "world_id");
    if (stem.empty()) stem = worlds::world_id(r.c.world.value_or(0));
    if (!one_case_per_world) stem += "-case" + std::to_string(r.c.index);
    stems.push_back(stem);
  }
  if (failed.empty()) return {};
  fs::create_directories(dir);
  if (!quiet) std::fprintf(stderr, "skinsim study: drawing %zu failed world(s)\n", failed.size());
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads = std::min<std::size_t>(failed.size(), jobs ? jobs : hw);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr first_error;
  auto worker = [&] {
    for (std::size_t k; (k = next++) < failed.size();) {
      try {
        draw(s, *failed[k], dir, stems[k]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!first_error) first_error = std::current_exception();
        next = failed.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t + 1 < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
  std::vector<std::string> out;
  for (const std::string& stem : stems) out.push_back("gallery/" + stem + ".png");
  return out;
}

}  // namespace skinsim::sweep::detail
