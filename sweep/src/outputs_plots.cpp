// The study's plots with gnuplot in batch (see outputs.h). A line plot shows a metric
// against a parameter, one line per value of a series parameter; a map shows a metric over
// two parameters. Where other parameters vary too, each point is the mean over them.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "outputs.h"
#include "skinsim/core/error.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/number_format.h"

namespace skinsim::sweep::detail {
namespace {

namespace tr = skinsim::traces;

// One colour-blind-safe palette for every study plot: viridis, dark to light.
constexpr const char* kViridis[] = {"#440154", "#3b528b", "#21918c", "#5ec962", "#fde725"};
constexpr const char* kViridisPalette =
    "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 "
    "'#fde725')\n";

// A label from a key: its last segment, the unit suffix (shown in brackets) and '_' gone:
// "hardware.receiver.amp_gain" -> "amp gain", "min_clearance_m" with unit m -> "min clearance".
std::string readable(const std::string& key, const std::string& unit) {
  const std::size_t dot = key.rfind('.');
  std::string n = dot == std::string::npos ? key : key.substr(dot + 1);
  auto lower = [](std::string t) {
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  const std::string tail = "_" + lower(unit);
  if (!unit.empty() && n.size() > tail.size() && lower(n).ends_with(tail))
    n.resize(n.size() - tail.size());
  for (char& c : n)
    if (c == '_') c = ' ';
  return n;
}

const Parameter& parameter(const Study& s, const std::string& key, std::size_t& index) {
  for (index = 0; index < s.parameters.size(); ++index)
    if (s.parameters[index].key == key) return s.parameters[index];
  throw InputError("plot names parameter '" + key + "' that the study does not sweep");
}

// Where a parameter's values go on an axis: numeric values as such, otherwise (and for
// the grid of a map) the position in the value list with the value as tick label.
struct Axis {
  bool categorical = false;
  std::vector<std::string> values;  // categorical: the values in study order
  std::string label;

  double position(const Parameter& p, const std::string& v) const {
    if (categorical) {
      for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] == v) return static_cast<double>(i);
      return NAN;
    }
    double x = NAN;
    numeric_value(p, v, x);
    return x;
  }
  std::string tics(const char* axis) const {
    if (!categorical) return "";
    std::string out = std::string("set ") + axis + "tics (";
    for (std::size_t i = 0; i < values.size(); ++i)
      out += (i ? ", " : "") + tr::gnuplot_quote(values[i]) + " " + std::to_string(i);
    return out + ")\n";
  }
};

Axis axis_of(const Parameter& p, bool force_categorical) {
  Axis a;
  a.label = readable(p.key, p.unit) + (p.unit.empty() ? "" : " [" + p.unit + "]");
  bool numeric = p.mode == Parameter::Mode::kRandom || !p.values.empty();
  double x = 0;
  for (const auto& v : p.values) numeric = numeric && numeric_value(p, v, x);
  a.categorical = p.mode != Parameter::Mode::kRandom && (force_categorical || !numeric);
  if (a.categorical) a.values = p.values;
  return a;
}

// The metric `name` of a record, or NaN.
double metric(const CaseRecord& r, const std::string& name, bool& seen) {
  for (const auto& [k, v] : r.metrics.values)
    if (k == name) return seen = true, v;
  return NAN;
}

// True if a parameter other than `shown` takes more than one value (points are means then).
bool others_vary(const Study& s, const std::vector<std::string>& shown) {
  for (const Parameter& p : s.parameters) {
    if (std::find(shown.begin(), shown.end(), p.key) != shown.end()) continue;
    if (p.mode == Parameter::Mode::kRandom || p.values.size() > 1) return true;
  }
  return false;
}

std::string metric_label(const std::string& name) {
  const std::string u = unit_of_metric(name);
  return readable(name, u) + (u.empty() ? "" : " [" + u + "]");
}

// The script body drawn once per terminal.
std::string both_formats(const std::string& stem, const std::string& setup,
                         const std::string& plot) {
  return setup + tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 600, stem + ".png") + plot +
         "unset output\n" + tr::gnuplot_terminal(tr::PlotFormat::kSvg, 900, 600, stem + ".svg") +
         plot + "unset output\n";
}

std::string line_plot(const Study& s, const Plot& p, const std::vector<CaseRecord>& records,
                      const std::string& stem, bool& seen) {
  std::size_t xi = 0, si = 0;
  const Parameter& xp = parameter(s, p.x, xi);
  const Parameter* sp = p.series.empty() ? nullptr : &parameter(s, p.series, si);
  const Axis ax = axis_of(xp, false);
  // (series value, x position) -> (sum, count); series in study order of first appearance.
  std::vector<std::string> series;
  std::map<std::string, std::map<double, std::pair<double, std::size_t>>> acc;
  for (const auto& r : records) {
    const std::string sv = sp ? r.c.sets[si].second : "";
    const double x = ax.position(xp, r.c.sets[xi].second);
    const double y = metric(r, p.y, seen);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    if (!acc.count(sv)) series.push_back(sv);
    auto& cell = acc[sv][x];
    cell.first += y;
    ++cell.second;
  }
  if (sp && sp->mode != Parameter::Mode::kRandom) {  // keep the study's value order
    std::vector<std::string> ordered;
    for (const auto& v : sp->values)
      if (acc.count(v)) ordered.push_back(v);
    series = ordered;
  }
  std::string setup;
  std::string plot = "plot ";
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::vector<std::vector<double>> rows;
    for (const auto& [x, cell] : acc[series[k]])
      rows.push_back({x, cell.first / static_cast<double>(cell.second)});
    const std::string block = "$s" + std::to_string(k);
    setup += tr::gnuplot_datablock(block.substr(1), {"x", "y"}, rows);
    std::size_t sk = 0;
    const std::string title =
        sp ? readable(p.series, parameter(s, p.series, sk).unit) + " = " + series[k]
           : metric_label(p.y);
    // Open markers of their own shape and colour, so a series under another still shows;
    // lines join the points of a value grid only, never a random sample's scattered points.
    const std::string colour = kViridis[k * 4 / std::max<std::size_t>(1, series.size()) % 5];
    const bool join = xp.mode != Parameter::Mode::kRandom;
    plot += (k ? ", " : "") + block + " using 1:2 with " + (join ? "linespoints" : "points") +
            " pt " + std::to_string(4 + 2 * (k % 6)) + " ps 1.4 lw 1.5" +
            (join ? " dt " + std::to_string(1 + k % 5) : "") + " lc rgb '" + colour + "' title " +
            tr::gnuplot_quote(title);
  }
  if (series.empty()) plot = "set label 'no finite values' at graph 0.4, 0.5\nplot NaN notitle";
  plot += "\n";
  const bool averaged = others_vary(s, {p.x, p.series});
  setup += "set title " +
           tr::gnuplot_quote(s.name + ": " + metric_label(p.y) +
                             (averaged ? " (mean over the other parameters)" : "")) +
           " noenhanced\nset xlabel " + tr::gnuplot_quote(ax.label) + " noenhanced\nset ylabel " +
           tr::gnuplot_quote(metric_label(p.y)) +
           " noenhanced\nset key outside below horizontal noenhanced\nset grid\n" + ax.tics("x");
  return both_formats(stem, setup, plot);
}

std::string map_plot(const Study& s, const Plot& p, const std::vector<CaseRecord>& records,
                     const std::string& stem, bool& seen) {
  std::size_t xi = 0, yi = 0;
  const Parameter& xp = parameter(s, p.x, xi);
  const Parameter& yp = parameter(s, p.y, yi);
  const bool grid = xp.mode != Parameter::Mode::kRandom && yp.mode != Parameter::Mode::kRandom;
  const Axis ax = axis_of(xp, grid), ay = axis_of(yp, grid);
  std::map<std::pair<double, double>, std::pair<double, std::size_t>> acc;
  for (const auto& r : records) {
    const double x = ax.position(xp, r.c.sets[xi].second);
    const double y = ay.position(yp, r.c.sets[yi].second);
    const double z = metric(r, p.z, seen);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
    auto& cell = acc[{x, y}];
    cell.first += z;
    ++cell.second;
  }
  std::vector<std::vector<double>> rows;
  for (const auto& [xy, cell] : acc)
    rows.push_back({xy.first, xy.second, cell.first / static_cast<double>(cell.second)});
  const bool averaged = others_vary(s, {p.x, p.y});
  std::string setup = tr::gnuplot_datablock("map", {"x", "y", "z"}, rows);
  setup += "set title " +
           tr::gnuplot_quote(s.name + ": " + metric_label(p.z) +
                             (averaged ? " (mean over the other parameters)" : "")) +
           " noenhanced\nset xlabel " + tr::gnuplot_quote(ax.label) + " noenhanced\nset ylabel " +
           tr::gnuplot_quote(ay.label) + " noenhanced\nset cblabel " +
           tr::gnuplot_quote(metric_label(p.z)) + " noenhanced\n" + kViridisPalette + ax.tics("x") +
           ay.tics("y");
  // The colour range is the values' own; all equal: no colour bar (the cells say the value).
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : rows) lo = std::min(lo, r[2]), hi = std::max(hi, r[2]);
  if (!rows.empty() && hi > lo)
    setup += "set cbrange [" + tr::format_double(lo) + ":" + tr::format_double(hi) + "]\n";
  else if (!rows.empty())
    setup += "set cbrange [" + tr::format_double(lo - 1) + ":" + tr::format_double(lo + 1) +
             "]\nunset colorbox\nset label " +
             tr::gnuplot_quote("every cell: " + tr::format_double(lo)) +
             " at graph 0.02, graph 1.03 noenhanced\n";
  const std::string mid = tr::format_double(hi > lo ? (lo + hi) / 2 : lo + 1);
  if (grid)
    setup += "set xrange [-0.5:" + std::to_string(ax.values.size()) +
             "-0.5]\nset yrange [-0.5:" + std::to_string(ay.values.size()) + "-0.5]\n";
  const std::string plot =
      rows.empty() ? "set label 'no finite values' at graph 0.4, 0.5\nplot NaN notitle\n"
      : grid       ? "plot $map using 1:2:3 with image notitle, \\\n"
                     "  $map using 1:2:(sprintf('%.3g', $3)):($3 > " +
                   mid + " ? 0x000000 : 0xffffff) with labels tc rgb variable font ',9' notitle\n"
             : "plot $map using 1:2:3 with points pt 5 ps 1.5 palette notitle\n";
  return both_formats(stem, setup, plot);
}

}  // namespace

std::vector<std::string> write_plots(const Study& study, const std::vector<CaseRecord>& records,
                                     const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < study.plots.size(); ++i) {
    const Plot& p = study.plots[i];
    const std::string metric_name = p.type == "line" ? p.y : p.z;
    const std::string stem = "plot" + std::to_string(i) + "_" + p.type + "_" + metric_name;
    bool seen = false;
    const std::string script = p.type == "line" ? line_plot(study, p, records, stem, seen)
                                                : map_plot(study, p, records, stem, seen);
    if (!seen && !records.empty())
      throw InputError("plots[" + std::to_string(i) + "]: no case reported a metric '" +
                       metric_name + "'");
    tr::run_gnuplot(dir, stem + ".gp", script);
    files.push_back("plots/" + stem + ".png");
    files.push_back("plots/" + stem + ".svg");
  }
  return files;
}

}  // namespace skinsim::sweep::detail
