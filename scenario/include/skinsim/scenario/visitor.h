// The one description of a parameter set. Each library's parameter struct has a
// `visit(ParamVisitor&, Params&)` function (in scenario/src/keys_*.cpp) that names every
// key once; the same function then loads YAML (checking types and ranges, reporting
// FILE:LINE:COL errors), prints the effective configuration, and applies --set overrides.
//
//   void visit(ParamVisitor& v, ArmParams& p) {
//     v.number("l1_m", p.l1_m, Range::positive(), "m", "shoulder to elbow");
//     v.section("limits", [&] { v.number("theta1_min_deg", p.theta1_min_deg, {}, "deg", ""); });
//     v.list("obstacles", p.obstacles, [&](Obstacle& o) { visit(v, o); });
//     if (v.reading() && p.l2_m < p.l1_m) v.error("l2_m", "must be at least l1_m");
//   }
//
// Keys are field names (units in the name). A key absent from the file keeps its default,
// except keys marked with require() inside a list element that the file creates.
// error() takes a key of the current section or a dotted relative path into it
// ("receiver.pulse_width_s", "tasks[0].period"); the diagnostic points at that key.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "skinsim/core/names.h"
#include "skinsim/core/sim_time.h"

namespace skinsim::scenario {

// Allowed interval of a number; open or closed at each end, either end may be absent.
struct Range {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range non_negative() { return {0.0, std::nullopt, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range at_least(double lo) { return {lo, std::nullopt, false, false}; }
  static Range unit_interval() { return {0.0, 1.0, false, false}; }
};

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;

  // True while loading (values flow YAML -> struct); false while printing.
  virtual bool reading() const = 0;

  virtual void number(std::string_view key, double& value, const Range& range,
                      std::string_view unit, std::string_view doc) = 0;
  virtual void integer(std::string_view key, std::int64_t& value, const Range& range,
                       std::string_view doc) = 0;
  // Convenience for int fields; goes through integer() above.
  void integer(std::string_view key, int& value, const Range& range, std::string_view doc) {
    std::int64_t wide = value;
    integer(key, wide, range, doc);
    if (wide < INT32_MIN || wide > INT32_MAX) {
      value_error(key, "expected an integer that fits in 32 bits, got " + std::to_string(wide));
      return;
    }
    value = static_cast<int>(wide);
  }
  void integer(std::string_view key, std::uint64_t& value, const Range& range,
               std::string_view doc) {
    std::int64_t wide = static_cast<std::int64_t>(value);
    integer(key, wide, range, doc);
    if (wide < 0) {
      value_error(key, "expected a non-negative integer, got " + std::to_string(wide));
      return;
    }
    value = static_cast<std::uint64_t>(wide);
  }
  virtual void boolean(std::string_view key, bool& value, std::string_view doc) = 0;
  // A string; when `choices` is non-empty the value must be one of them.
  virtual void text(std::string_view key, std::string& value,
                    const std::vector<std::string>& choices, std::string_view doc) = 0;
  // A time: "36 ms", "1.6ms", "5 us", "250 ns", "0.02 s", or a bare number in seconds,
  // converted exactly (decimal) to integer nanoseconds.
  virtual void duration(std::string_view key, SimTime& value, const Range& range_s,
                        std::string_view doc) = 0;
  // A flow list of numbers; `size` when the length is fixed.
  virtual void numbers(std::string_view key, std::vector<double>& values, const Range& each,
                       std::optional<std::size_t> size, std::string_view unit,
                       std::string_view doc) = 0;
  // A flow list of strings; when `choices` is non-empty each must be one of them.
  virtual void texts(std::string_view key, std::vector<std::string>& values,
                     const std::vector<std::string>& choices, std::string_view doc) = 0;
  // A choice stored as an enum: `names` maps each spelling to its value (the table in the
  // parameter header, so the text is parsed here, once, at load). Goes through text().
  template <class E, std::size_t N>
  void choice(std::string_view key, E& value, const NameTable<E, N>& names, std::string_view doc) {
    std::string current(name_of(names, value));
    text(key, current, spellings(names), doc);
    if (const auto e = value_of(names, current)) value = *e;
  }
  // An optional choice: absent (nullopt) unless the file spells one of `names`.
  template <class E, std::size_t N>
  void choice(std::string_view key, std::optional<E>& value, const NameTable<E, N>& names,
              std::string_view doc) {
    std::string current = value ? std::string(name_of(names, *value)) : std::string();
    text(key, current, spellings(names), doc);
    if (const auto e = value_of(names, current)) value = *e;
  }
  // A flow list of choices stored as enums, each read through `names` as choice() does.
  // Goes through texts(); a bad element keeps the whole list as it was.
  template <class E, std::size_t N>
  void choices(std::string_view key, std::vector<E>& values, const NameTable<E, N>& names,
               std::string_view doc) {
    std::vector<std::string> current;
    for (const E e : values) current.emplace_back(name_of(names, e));
    texts(key, current, spellings(names), doc);
    std::vector<E> out;
    for (const std::string& s : current)
      if (const auto e = value_of(names, s)) out.push_back(*e);
    if (out.size() == current.size()) values = std::move(out);
  }
  // A non-empty flow list of values as YAML text, each a scalar or a flat list (what
  // `--set key=VALUE` takes): a study's swept values. Other visitors see a list of strings.
  virtual void yaml_values(std::string_view key, std::vector<std::string>& values,
                           std::string_view doc) {
    texts(key, values, {}, doc);
  }
  // While reading: whether the current map spells out `key` (for keys whose presence
  // chooses what the others mean). Does not count as reading the key.
  virtual bool given(std::string_view key) const {
    (void)key;
    return false;
  }
  // Marks `key` of the current map as required: a list element read from the file must
  // spell it out (no default applies). Call it next to the key's own visit call.
  virtual void require(std::string_view key) { (void)key; }
  // Marks the key visited next as documentation only: no run and no command's result reads
  // it beyond labelling outputs (a name, a description). show-config says so in its
  // comment, and the key-effect test (tests/apps/key_effects_long_test.cpp) expects no
  // effect from it. Every other key must change a run or a command's output, or be refused.
  virtual void documentation_only() {}

  // A nested map. Absent in the file means: keep the defaults of its fields.
  template <class Body>
  void section(std::string_view key, Body&& body) {
    if (enter_section(key)) {
      body();
      leave_section();
    }
  }

  // A list of records. Reading replaces the list (each element starts default-constructed);
  // absent in the file means: keep the default list.
  template <class T, class Element>
  void list(std::string_view key, std::vector<T>& items, Element&& element) {
    const std::optional<std::size_t> n = enter_list(key, items.size());
    if (!n) return;
    if (reading() && !patching_list()) items.assign(*n, T{});
    for (std::size_t i = 0; i < items.size(); ++i) {
      enter_element(i);
      element(items[i]);
      leave_element();
    }
    leave_list();
  }

  // While reading: whether the list element being visited is an existing one patched by a
  // --set of `key[i].field` (or rechecked after the sets): keys it does not give keep their
  // values, so a key whose value chooses what the others mean (a fault's kind) is the
  // element's current one.
  bool patching_element() const { return patching_list(); }

  // A key given where it may not be (a fault's key that its kind does not read): reported
  // at its value like a type error, where it is given (the file or the --set), not as a
  // cross-field check, which the final pass after the --set overrides re-derives from the
  // values alone and so would lose.
  void refuse(std::string_view key, const std::string& message) { value_error(key, message); }

  // A cross-field check failed: report it at `key` of the current section.
  virtual void error(std::string_view key, const std::string& message) = 0;

 protected:
  // The allowed spellings of a choice, in the table's order (what messages list).
  template <class E, std::size_t N>
  static std::vector<std::string> spellings(const NameTable<E, N>& names) {
    std::vector<std::string> out;
    for (const auto& entry : names) out.emplace_back(entry.first);
    return out;
  }
  virtual bool enter_section(std::string_view key) = 0;
  virtual void leave_section() = 0;
  // Returns the element count to visit, or nullopt to skip the list.
  virtual std::optional<std::size_t> enter_list(std::string_view key, std::size_t current) = 0;
  virtual void enter_element(std::size_t index) = 0;
  virtual void leave_element() = 0;
  virtual void leave_list() = 0;
  // True when the list just entered is patched element by element (a --set of
  // `key[i].field`): the existing elements are kept instead of replaced.
  virtual bool patching_list() const { return false; }
  // A value that could not be stored (reported like a type error, at the key's value).
  virtual void value_error(std::string_view key, const std::string& message) {
    error(key, message);
  }
};

}  // namespace skinsim::scenario
