// gnuplot in batch: write a generated script into the output folder, run `gnuplot` on it
// with that folder as working directory, and turn a failure into an error that carries
// gnuplot's own message. Plots use the pngcairo and svg terminals.
//
//   namespace tr = skinsim::traces;
//   tr::write_gnuplot_data(dir / "path.dat", {"theta1_deg", "theta2_deg"}, rows);
//   std::string gp = tr::gnuplot_terminal(tr::PlotFormat::kPng, 800, 600, "cspace.png");
//   gp += "plot 'path.dat' using 1:2 with lines title 'path'\n";
//   tr::run_gnuplot(dir, "cspace.gp", gp);   // throws tr::GnuplotError on failure
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/core/error.h"

namespace skinsim::traces {

// gnuplot failed (not installed, bad script, cannot write the image). what() holds the
// script path and gnuplot's stderr; stderr_text() only the latter.
class GnuplotError : public skinsim::InputError {
 public:
  GnuplotError(const std::string& message, std::string stderr_text)
      : skinsim::InputError(message), stderr_text_(std::move(stderr_text)) {}
  const std::string& stderr_text() const { return stderr_text_; }

 private:
  std::string stderr_text_;
};

enum class PlotFormat { kPng, kSvg };

// True if a `gnuplot` executable is found on PATH and runs (`gnuplot --version`).
bool gnuplot_available();

// Writes `script` to dir/script_name and runs `gnuplot script_name` with `dir` as its
// working directory (relative paths in the script refer to files in `dir`). Returns
// gnuplot's stderr (warnings) on success; throws GnuplotError on a non-zero exit.
std::string run_gnuplot(const std::filesystem::path& dir, const std::string& script_name,
                        const std::string& script);

// A gnuplot started before its script exists, so that its start-up and the cairo
// terminal's font set-up (a warm-up plot to /dev/null) overlap the work that makes the
// script: `gnuplot -e "cd DIR; WARM-UP; reset" DIR/NAME`, DIR/NAME a fifo until run() writes
// the script through it and puts the script file in its place. The same files, messages
// and errors as run_gnuplot(dir, name, script); when the process cannot be used (gnuplot
// missing, or gone before run), run() is run_gnuplot.
class GnuplotProcess {
 public:
  GnuplotProcess(const std::filesystem::path& dir, std::string script_name);
  GnuplotProcess(const GnuplotProcess&) = delete;
  GnuplotProcess& operator=(const GnuplotProcess&) = delete;
  // Never run: the process reads an empty script and is waited for; the fifo is removed.
  ~GnuplotProcess();
  // Writes `script` to DIR/NAME and has gnuplot draw it, as run_gnuplot; once.
  std::string run(const std::string& script);
  const std::string& script_name() const { return name_; }

 private:
  // Opens the fifo for writing once gnuplot reads it; -1 when gnuplot ended first.
  int open_fifo();
  void end();  // the fifo gone, the process waited for (no effect after run())

  std::filesystem::path dir_, abs_dir_;  // as given (for messages), absolute (for gnuplot)
  std::string name_;
  int pid_ = -1;  // -1: not started, or already waited for
  bool fifo_made_ = false;
};

// "set terminal pngcairo size W,H ...\nset output 'file'\n" (or svg) for a script.
std::string gnuplot_terminal(PlotFormat format, int width_px, int height_px,
                             std::string_view output_file);

// A gnuplot single-quoted string literal for `text` ('' doubles a quote).
std::string gnuplot_quote(std::string_view text);

// An inline data block `$name << EOD ... EOD` with a `# col1 col2` comment line; numbers
// in shortest round-trip form. Use as `plot $name using 1:2`.
std::string gnuplot_datablock(std::string_view name, const std::vector<std::string>& columns,
                              const std::vector<std::vector<double>>& rows);

// Writes whitespace-separated columns (first line `# col1 col2 ...`) to `file`; an empty row
// writes a blank line (gnuplot's break between line segments). Atomic (temp + rename).
void write_gnuplot_data(const std::filesystem::path& file, const std::vector<std::string>& columns,
                        const std::vector<std::vector<double>>& rows);

}  // namespace skinsim::traces
