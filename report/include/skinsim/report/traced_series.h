// The viewer's ADC and digital series and the plots' lit pairs, packed from a run's own
// records as it simulates (a scheduler::TraceTap: CosimOptions::trace_tap) instead of
// reading adc_samples.csv.gz and digital.vcd.gz back after the run: the same series,
// byte for byte, as viewer_data() and run_plot_scripts() get from the files. `skinsim run`
// uses it; `skinsim view` reads the files.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinsim/report/viewer_pack.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/trace_tap.h"

namespace skinsim::report {

class TracedSeries : public scheduler::TraceTap {
 public:
  explicit TracedSeries(const scenario::Scenario& s);

  void adc_sample(std::int64_t time_ns, int module, int pair, std::int64_t code, double sampled_v,
                  bool sensing) override;
  void vcd_variable(const std::string& name, int width, bool real) override;
  void vcd_value(std::size_t variable, std::int64_t time_ns, std::uint64_t value) override;

  // False when the files would not read back as these series (a non-finite sampled_V, a
  // VCD variable wider than the viewer reads): the readers then take the files, and report
  // the same error as without a tap.
  bool adc_exact() const { return adc_exact_; }
  bool vcd_exact() const { return vcd_exact_ && !digital_taken_; }
  // Adds the ADC series (pack_samples of viewer_data.cpp) to `pack`, copies.
  void add_samples(SeriesPack& pack) const;
  // Moves the digital series (pack_digital) into `pack`, each freed once deflated (a 600 s
  // run holds 7 million changes), and returns their "digital" lines; once (vcd_exact()
  // is false after).
  nlohmann::json take_digital(SeriesPack& pack);
  // Every ADC sample's (time_ns, module, pair, sensing) in order, decoded from the series;
  // only when lit_pairs_exact() (every pair within 0..pairs_per_module - 1).
  void for_each_sample(const std::function<void(std::int64_t, int, int, int)>& f) const;
  bool lit_pairs_exact() const { return adc_exact_ && pairs_in_range_; }

  // What the series may hold (packed bytes) before the tap lets go of them and the readers
  // take the files, so a long run's memory stays that of the streamed traces (a 600 s run
  // would hold about 60 MB): the rectangle's 30 s hold 3 MB.
  static constexpr std::size_t kBudgetBytes = 24u << 20;
  bool over_budget() const { return given_up_; }

 private:
  void check_budget();
  bool given_up_ = false;
  std::size_t records_ = 0;
  int pairs_per_module_;
  IntSeries t_, pair_, code_, v_, sensing_;
  bool adc_exact_ = true, pairs_in_range_ = true, vcd_exact_ = true, digital_taken_ = false;
  nlohmann::json lines_ = nlohmann::json::array();
  // By header position: the bus lines' (time, value) series; none for the others.
  std::vector<std::optional<std::pair<IntSeries, IntSeries>>> digital_;
};

}  // namespace skinsim::report
