// Study kind "selftest": a cheap, documented analytic function of the case, so the runner
// (enumeration, threads, MPI, resume, outputs) can be tested without simulating. With x_k
// the numeric value of the k-th set (a number as written, a duration in seconds, true/false
// as 1/0, anything else 0):
//   sum = Σ x_k,  product = Π x_k,  wave = Σ sin((k+1)·x_k),
//   noise = Rng(case seed, "selftest").uniform() (a function of study seed and index only),
//   sign = "positive" | "zero" | "negative" (of sum).
#include <charconv>
#include <cmath>

#include "evaluators.h"
#include "skinsim/core/rng.h"
#include "skinsim/scenario/duration.h"

namespace skinsim::sweep {
namespace {

// The numeric value of one set's text, by the rule above.
double value_of(const std::string& text) {
  if (text == "true" || text == "True" || text == "TRUE") return 1.0;
  double x = 0;
  std::string_view v = text;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (!v.empty() && r.ec == std::errc() && r.ptr == v.data() + v.size()) return x;
  if (const auto t = scenario::parse_duration(text)) return t->seconds();
  return 0.0;
}

}  // namespace

CaseMetrics evaluate_selftest_case(const CaseInput& input) {
  double sum = 0, product = 1, wave = 0;
  for (std::size_t k = 0; k < input.sets.size(); ++k) {
    const double x = value_of(input.sets[k].second);
    sum += x;
    product *= x;
    wave += std::sin(static_cast<double>(k + 1) * x);
  }
  Rng rng(input.seed, "selftest");
  CaseMetrics m;
  m.values = {{"sum", sum}, {"product", product}, {"wave", wave}, {"noise", rng.uniform()}};
  m.labels = {{"sign", sum > 0 ? "positive" : sum < 0 ? "negative" : "zero"}};
  return m;
}

}  // namespace skinsim::sweep
