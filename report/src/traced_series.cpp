// The viewer's series from the run's own records (traced_series.h).
#include "skinsim/report/traced_series.h"

#include <cmath>

#include "skinsim/hardware_models/skin_layout.h"

namespace skinsim::report {

TracedSeries::TracedSeries(const scenario::Scenario& s)
    : pairs_per_module_(
          hardware_models::SkinLayout(s.hardware.layout, s.arm.geometry).pairs_per_module()),
      // The series of pack_samples (viewer_data.cpp), in its order.
      t_("adc.t", true, 1e-9),
      pair_("adc.pair", true),
      code_("adc.code", true),
      v_("adc.v", true, 1e-6),
      sensing_("adc.sensing", false) {}

void TracedSeries::check_budget() {
  if ((++records_ & 4095u) != 0 || given_up_) return;
  std::size_t held = 0;
  for (const IntSeries* s : {&t_, &pair_, &code_, &v_, &sensing_}) held += s->held_bytes();
  for (const auto& d : digital_)
    if (d) held += d->first.held_bytes() + d->second.held_bytes();
  if (held <= kBudgetBytes) return;
  given_up_ = true;  // the readers take the files: exact by construction
  adc_exact_ = vcd_exact_ = false;
  for (IntSeries* s : {&t_, &pair_, &code_, &v_, &sensing_}) *s = IntSeries("", false);
  for (auto& d : digital_) d.reset();
}

void TracedSeries::adc_sample(std::int64_t time_ns, int module, int pair, std::int64_t code,
                              double sampled_v, bool sensing) {
  check_budget();
  if (given_up_) return;
  // The file's text of a non-finite value does not read back: the reader reports it.
  if (!std::isfinite(sampled_v)) adc_exact_ = false;
  if (pair < 0 || pair >= pairs_per_module_) pairs_in_range_ = false;
  t_.push(time_ns);
  pair_.push(static_cast<std::int64_t>(module) * pairs_per_module_ + pair);
  code_.push(code);
  // What the reader makes of the shortest round-trip text: the same double.
  v_.push(std::isfinite(sampled_v) ? std::llround(sampled_v * 1e6) : 0);
  sensing_.push(sensing ? 1 : 0);
}

void TracedSeries::vcd_variable(const std::string& name, int width, bool real) {
  // As for_each_vcd_change and pack_digital take the header: reals are not drawn, only
  // the bus lines get series (planner and servo have their lanes from signals.csv).
  if (real) {
    digital_.emplace_back();
    return;
  }
  if (width > 62) vcd_exact_ = false;  // the reader refuses it
  if (!name.starts_with("senscon.") && !name.starts_with("modules.")) {
    digital_.emplace_back();
    return;
  }
  const std::string id = "dig" + std::to_string(lines_.size());
  digital_.emplace_back(std::in_place, IntSeries(id + ".t", true, 1e-9),
                        IntSeries(id + ".v", true));
  lines_.push_back({{"name", name}, {"width", width}, {"id", id}});
}

void TracedSeries::vcd_value(std::size_t variable, std::int64_t time_ns, std::uint64_t value) {
  check_budget();
  if (given_up_ || variable >= digital_.size() || !digital_[variable]) return;
  digital_[variable]->first.push(time_ns);
  digital_[variable]->second.push(static_cast<std::int64_t>(value));
}

void TracedSeries::add_samples(SeriesPack& pack) const {
  for (const IntSeries* s : {&t_, &pair_, &code_, &v_, &sensing_}) pack.add(*s);
}

nlohmann::json TracedSeries::take_digital(SeriesPack& pack) {
  digital_taken_ = true;
  for (auto& s : digital_) {
    if (!s) continue;
    pack.add(std::move(s->first));
    pack.add(std::move(s->second));
    s.reset();
  }
  return lines_;
}

void TracedSeries::for_each_sample(
    const std::function<void(std::int64_t, int, int, int)>& f) const {
  IntSeries::Reader t(t_), index(pair_), sensing(sensing_);
  const std::int64_t n = pairs_per_module_;
  std::int64_t time = 0, i = 0, on = 0;
  while (t.next(time) && index.next(i) && sensing.next(on)) {
    // module * n + pair with 0 <= pair < n (lit_pairs_exact): floor division recovers both.
    std::int64_t module = i / n;
    if (i % n < 0) --module;
    f(time, static_cast<int>(module), static_cast<int>(i - module * n), static_cast<int>(on));
  }
}

}  // namespace skinsim::report
