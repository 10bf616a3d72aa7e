// Shared by the ngspice reference tests: runs a written deck through `ngspice -b` and
// reads its wrdata output (time, analog out, v1, v2) as a waveform.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "skinsim/hardware_models/spice_deck.h"

namespace spice_test {

// One column of ngspice's output against time, linearly interpolated.
struct Wave {
  std::vector<double> t, v;
  // The value at tq (clamped to the ends).
  double at(double tq) const {
    auto it = std::lower_bound(t.begin(), t.end(), tq);
    if (it == t.begin()) return v.front();
    if (it == t.end()) return v.back();
    const std::size_t i = static_cast<std::size_t>(it - t.begin());
    const double f = (tq - t[i - 1]) / (t[i] - t[i - 1]);
    return v[i - 1] + f * (v[i] - v[i - 1]);
  }
};

// Analog out from a wrdata file (wr_singlescale: one time column, then vout, v1, v2).
inline Wave read_wrdata(const std::string& path) {
  Wave w;
  std::ifstream in(path);
  double t, v, v1, v2;
  while (in >> t >> v >> v1 >> v2) {
    if (!w.t.empty() && t <= w.t.back()) continue;
    w.t.push_back(t);
    w.v.push_back(v);
  }
  return w;
}

inline bool ngspice_on_path() { return std::system("command -v ngspice > /dev/null 2>&1") == 0; }

// A fresh scratch folder for one test case (the process id keeps concurrent runs apart).
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("skinsim_spice_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes the bench's deck into dir, runs ngspice on it; returns ngspice's exit status
// (0 on success) and fills `wave` with analog out. bench.output_file is set here.
inline int run_ngspice(const skinsim::hardware_models::ReceiverParams& params,
                       const skinsim::hardware_models::ModuleParams& module,
                       skinsim::hardware_models::SpiceBench bench, const std::filesystem::path& dir,
                       Wave& wave) {
  bench.output_file = (dir / "out.txt").string();
  {
    std::ofstream deck(dir / "bench.cir");
    deck << skinsim::hardware_models::spice_deck(params, module, bench);
  }
  std::filesystem::remove(bench.output_file);
  const std::string cmd = "ngspice -b " + (dir / "bench.cir").string() + " > " +
                          (dir / "ngspice.log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc == 0) wave = read_wrdata(bench.output_file);
  return rc;
}

}  // namespace spice_test
