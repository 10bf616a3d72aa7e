// gnuplot in batch through posix_spawnp, with stderr captured to a file in the plot folder.
#include "skinsim/traces/gnuplot.h"

#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/spawn.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

bool gnuplot_available() {
  const fs::path err =
      fs::temp_directory_path() / unique_temp_sibling("skinsim-gnuplot-probe").filename();
  const SpawnResult r = spawn_and_wait({"gnuplot", "--version"}, err);
  return r.spawn_error.empty() && r.exit_status == 0;
}

std::string run_gnuplot(const fs::path& dir, const std::string& script_name,
                        const std::string& script) {
  const fs::path script_path = dir / script_name;
  write_file_atomic(script_path, script);
  const fs::path abs_dir = fs::absolute(dir);
  const fs::path err = abs_dir / (script_name + ".stderr");
  // `cd` runs before the script, so the script's relative paths refer to `dir`.
  const SpawnResult r = spawn_and_wait(
      {"gnuplot", "-e", "cd " + gnuplot_quote(abs_dir.string()), (abs_dir / script_name).string()},
      err);
  if (!r.spawn_error.empty()) {
    throw GnuplotError("cannot run gnuplot for " + script_path.string() + ": " + r.spawn_error, "");
  }
  if (r.exit_status != 0) {
    std::string msg = "gnuplot failed on " + script_path.string();
    msg += r.exit_status < 0 ? " (killed)" : " (exit " + std::to_string(r.exit_status) + ")";
    if (!r.stderr_text.empty()) msg += ":\n" + r.stderr_text;
    throw GnuplotError(msg, r.stderr_text);
  }
  return r.stderr_text;
}

std::string gnuplot_terminal(PlotFormat format, int width_px, int height_px,
                             std::string_view output_file) {
  std::string s = "set terminal ";
  s += format == PlotFormat::kPng ? "pngcairo" : "svg";
  s += " size " + std::to_string(width_px) + "," + std::to_string(height_px);
  s += format == PlotFormat::kPng ? " enhanced font 'sans,10'\n"
                                  : " enhanced font 'sans,10' background '#ffffff'\n";
  s += "set output " + gnuplot_quote(output_file) + "\n";
  return s;
}

std::string gnuplot_quote(std::string_view text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\'') s += '\'';
    s += c;
  }
  s += '\'';
  return s;
}

namespace {
// Appends "# a b c\n" then the rows, numbers separated by one space.
void append_rows(std::string& out, const std::vector<std::string>& columns,
                 const std::vector<std::vector<double>>& rows) {
  out += '#';
  for (const auto& c : columns) out += ' ' + c;
  out += '\n';
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ' ';
      append_double(out, row[i]);
    }
    out += '\n';
  }
}
}  // namespace

std::string gnuplot_datablock(std::string_view name, const std::vector<std::string>& columns,
                              const std::vector<std::vector<double>>& rows) {
  std::string s = "$";
  s += name;
  s += " << EOD\n";
  append_rows(s, columns, rows);
  s += "EOD\n";
  return s;
}

void write_gnuplot_data(const fs::path& file, const std::vector<std::string>& columns,
                        const std::vector<std::vector<double>>& rows) {
  std::string s;
  append_rows(s, columns, rows);
  write_file_atomic(file, s);
}

}  // namespace skinsim::traces
