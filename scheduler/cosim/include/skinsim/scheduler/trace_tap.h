// The values of a run's compact traces as they are written (CosimOptions::trace_tap), for a
// consumer that would otherwise read adc_samples.csv.gz and digital.vcd.gz back after the
// run (report::TracedSeries: the viewer and the plots). Called on the simulation thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace skinsim::scheduler {

class TraceTap {
 public:
  virtual ~TraceTap() = default;
  // One row of adc_samples.csv, the columns a tap takes (sampled_V as the double written).
  virtual void adc_sample(std::int64_t time_ns, int module, int pair, std::int64_t code,
                          double sampled_v, bool sensing) = 0;
  // Each $var of digital.vcd in the header's order, before any value: its dotted name below
  // the top scope ("senscon.mux_addr"), width, whether it is real.
  virtual void vcd_variable(const std::string& name, int width, bool real) = 0;
  // A value digital.vcd writes for a non-real variable (its position in the header) at
  // time_ns, in the file's order; the $dumpvars values at 0 come first.
  virtual void vcd_value(std::size_t variable, std::int64_t time_ns, std::uint64_t value) = 0;
};

}  // namespace skinsim::scheduler
