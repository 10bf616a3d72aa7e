// Seeded random faults (fault_generator.h).
#include "fault_generator.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "skinsim/core/rng.h"

namespace skinsim::sweep::detail {

using scenario::FaultKind;

namespace {
// Log-uniform in [lo, hi] (lo > 0): every decade as likely.
double log_uniform(Rng& rng, double lo, double hi) {
  return std::exp(rng.uniform(std::log(lo), std::log(hi)));
}
int below(Rng& rng, int n) { return static_cast<int>(rng.below(static_cast<std::uint64_t>(n))); }
// Three significant digits (readable case names).
double sig3(double x) {
  if (x == 0) return 0;
  const double scale = std::pow(10.0, 2 - std::floor(std::log10(std::abs(x))));
  return std::round(x * scale) / scale;
}
// A time rounded to the microsecond (readable names, exact in the case's YAML).
SimTime us(double seconds) { return SimTime::ns(std::llround(seconds * 1e6) * 1000); }
}  // namespace

std::vector<scenario::FaultParams> random_faults(const RandomFaultsSpec& spec,
                                                 const FaultTargets& targets) {
  Rng rng(spec.seed, "sweep.random_faults");
  constexpr int kKinds = static_cast<int>(scenario::kFaultKindNames.size());
  std::vector<scenario::FaultParams> out;
  std::array<int, kKinds> order{};
  for (std::size_t i = 0; i < spec.count; ++i) {
    // Each block of as many faults as kinds has every kind once, in a seeded order.
    if (i % kKinds == 0) {
      for (int k = 0; k < kKinds; ++k) order[static_cast<std::size_t>(k)] = k;
      for (int k = kKinds - 1; k > 0; --k)
        std::swap(order[static_cast<std::size_t>(k)],
                  order[static_cast<std::size_t>(below(rng, k + 1))]);
    }
    scenario::FaultParams f;
    f.kind = scenario::kFaultKindNames[static_cast<std::size_t>(order[i % kKinds])].second;
    // Every draw is made for every kind, so one kind's keys do not shift the others' draws.
    f.module = below(rng, targets.modules);
    f.pair = below(rng, targets.pairs_per_module);
    const int adc_bit = below(rng, targets.adc_bits), select_bit = below(rng, 8);
    f.bit = scenario::fault_targets_select_bit(f.kind) ? select_bit : adc_bit;
    f.value = below(rng, 2);
    f.factor = std::max(1e-3, std::min(0.999, sig3(rng.uniform())));
    f.delay = us(log_uniform(rng, 1e-4, 5e-2));
    f.ambient_a = sig3(log_uniform(rng, 1e-6, 1e-3));
    f.ripple_a = rng.uniform() < 0.5 ? 0.0 : sig3(log_uniform(rng, 1e-8, 1e-4));
    f.computer = below(rng, 2) ? scenario::FaultComputer::kPuma : scenario::FaultComputer::kPlanner;
    const double sign = below(rng, 2) ? 1.0 : -1.0;
    f.drift_ppm = sign * std::round(log_uniform(rng, 10, 1e5));
    f.offset_hz = -sign * std::round(log_uniform(rng, 10, 5000));
    const bool whole_run = rng.uniform() < 0.25;
    const SimTime from = us(rng.uniform(0.0, spec.from_max.seconds()));
    const SimTime length = us(log_uniform(rng, 0.01, std::max(0.011, spec.length_max.seconds())));
    if (!whole_run) {
      f.from = from;
      f.until = from + length;
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace skinsim::sweep::detail
