// Operation expressions of the timing model (grammar in timing_model.h): a small
// recursive-descent parser that evaluates best and worst case together.
#include <cctype>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/scheduler/timing_model.h"

namespace skinsim::scheduler::timing {
namespace {

class Parser {
 public:
  Parser(const std::string& text, const hardware_models::CostModel& costs,
         const scenario::Scenario& sc, const std::string& key)
      : s_(text), costs_(costs), sc_(sc), key_(key) {}

  // The whole expression; the derivation lists every operation once with its count.
  CostTerm parse() {
    CostTerm t;
    t.text = s_;
    t.cost = expr();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
    t.derivation = s_ + " = [" + format_time(t.cost.best) + ", " + format_time(t.cost.worst) + "]";
    return t;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(key_ + ": in op expression '" + s_ + "' at column " + std::to_string(i_ + 1) +
                     ": " + what);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool accept(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) fail(std::string("expected '") + c + "'");
  }
  bool at_digit() {
    skip();
    return i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]));
  }
  std::int64_t integer() {
    skip();
    std::int64_t v = 0;
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) {
      v = v * 10 + (s_[i_] - '0');
      if (v > 1'000'000'000) fail("count too large");
      ++i_;
    }
    if (i_ == start) fail("expected a count");
    return v;
  }
  std::string name() {
    skip();
    const std::size_t start = i_;
    while (i_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '.'))
      ++i_;
    if (i_ == start) fail("expected an operation name, a count or '('");
    return s_.substr(start, i_ - start);
  }
  static OpCost times(const OpCost& c, std::int64_t k) { return {c.best * k, c.worst * k}; }

  OpCost expr() {
    OpCost total = term();
    while (accept('+')) total += term();
    return total;
  }
  OpCost term() {
    if (at_digit()) {
      const std::int64_t k = integer();
      expect('*');
      return times(atom(), k);
    }
    OpCost a = atom();
    if (accept('*')) a = times(a, integer());
    return a;
  }
  OpCost atom() {
    if (accept('(')) {
      const OpCost e = expr();
      expect(')');
      return e;
    }
    const std::string n = name();
    if (n == "max") {
      expect('(');
      OpCost m = expr();
      while (accept(',')) {
        const OpCost e = expr();
        m.best = std::max(m.best, e.best);
        m.worst = std::max(m.worst, e.worst);
      }
      expect(')');
      return m;
    }
    return op(n);
  }
  OpCost op(const std::string& n) {
    if (n == "dwell") {
      const SimTime d = SimTime::from_seconds(sc_.controller.senscon.dwell_s);
      return {d, d};
    }
    if (n == "adc_conversion") {
      const SimTime c = SimTime::from_seconds(sc_.hardware.adc.conversion_s);
      return {c, c};
    }
    if (!costs_.has(n)) {
      std::string known = "dwell, adc_conversion";
      for (const auto& o : costs_.op_names()) known += ", " + o;
      fail("unknown operation '" + n + "' (known: " + known + ")");
    }
    return costs_.cost(n);
  }

  std::string s_;
  const hardware_models::CostModel& costs_;
  const scenario::Scenario& sc_;
  std::string key_;
  std::size_t i_ = 0;
};

}  // namespace

CostTerm evaluate_expression(const std::string& expr, const hardware_models::CostModel& costs,
                             const scenario::Scenario& sc, const std::string& key) {
  return Parser(expr, costs, sc, key).parse();
}

std::string format_time(SimTime t) {
  const std::int64_t ns = t.count_ns();
  char buf[64];
  if (std::llabs(ns) >= 10'000'000)
    std::snprintf(buf, sizeof buf, ns % 1000 ? "%.6f ms" : "%.3f ms",
                  static_cast<double>(ns) / 1e6);
  else if (ns % 1000 != 0)
    std::snprintf(buf, sizeof buf, "%.3f us", static_cast<double>(ns) / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%lld us", static_cast<long long>(ns / 1000));
  return buf;
}

}  // namespace skinsim::scheduler::timing
