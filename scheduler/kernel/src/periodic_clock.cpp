// Integer periodic activations with rational drift (see periodic_clock.h).
#include "skinsim/scheduler/periodic_clock.h"

#include <cmath>
#include <limits>
#include <string>

#include "skinsim/core/error.h"

namespace skinsim::scheduler {
namespace {

__extension__ typedef __int128 i128;  // GCC/Clang builtin; __extension__ keeps -Wpedantic quiet
constexpr std::int64_t kBillion = 1'000'000'000;

// round(k * period * scale / 10^9), ties toward +infinity, for k >= 0.
i128 scaled_offset(std::int64_t k, std::int64_t period_ns, std::int64_t scale) {
  const i128 a = static_cast<i128>(k) * period_ns * scale;
  return (2 * a + kBillion) / (2 * static_cast<i128>(kBillion));
}

}  // namespace

PeriodicClock::PeriodicClock(SimTime offset, SimTime period, std::int64_t drift_ppb)
    : offset_(offset), period_(period), drift_ppb_(drift_ppb) {
  if (period.count_ns() <= 0)
    throw InputError("periodic clock: period must be > 0 ns, got " +
                     std::to_string(period.count_ns()));
  if (drift_ppb <= -kBillion || drift_ppb >= kBillion)
    throw InputError("periodic clock: drift must be within (-1e9, 1e9) ppb, got " +
                     std::to_string(drift_ppb));
}

PeriodicClock PeriodicClock::from_drift_ppm(SimTime offset, SimTime period, double drift_ppm) {
  if (!std::isfinite(drift_ppm) || std::abs(drift_ppm) >= 1e6)
    throw InputError("periodic clock: drift must be within (-1e6, 1e6) ppm, got " +
                     std::to_string(drift_ppm));
  return PeriodicClock(offset, period, std::llround(drift_ppm * 1000.0));
}

SimTime PeriodicClock::activation(std::int64_t k) const {
  if (k < 0) throw InputError("periodic clock: negative activation index " + std::to_string(k));
  const i128 t = offset_.count_ns() + scaled_offset(k, period_.count_ns(), kBillion - drift_ppb_);
  if (t > std::numeric_limits<std::int64_t>::max())
    throw InputError("periodic clock: activation " + std::to_string(k) +
                     " lies beyond the end of simulated time");
  return SimTime::ns(static_cast<std::int64_t>(t));
}

// Solves offset + round(k*P*s/10^9) >= t for the smallest k: with d = t - offset > 0 the
// condition is 2kPs + 10^9 >= 2*10^9*d, i.e. k >= (2*10^9*d - 10^9) / (2Ps).
std::int64_t PeriodicClock::first_index_at_or_after(SimTime t) const {
  const i128 d = static_cast<i128>(t.count_ns()) - offset_.count_ns();
  if (d <= 0) return 0;
  const std::int64_t scale = kBillion - drift_ppb_;
  const i128 num = 2 * static_cast<i128>(kBillion) * d - kBillion;
  const i128 den = 2 * static_cast<i128>(period_.count_ns()) * scale;
  i128 k = (num + den - 1) / den;
  if (k > std::numeric_limits<std::int64_t>::max())
    throw InputError("periodic clock: no activation at or after t within simulated time");
  // The division is exact; these guards only protect against a mistake in the algebra.
  auto r = [&](i128 kk) {
    return scaled_offset(static_cast<std::int64_t>(kk), period_.count_ns(), scale);
  };
  while (k > 0 && r(k - 1) >= d) --k;
  while (r(k) < d) ++k;
  return static_cast<std::int64_t>(k);
}

}  // namespace skinsim::scheduler
