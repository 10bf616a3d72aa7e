// A non-reading ParamVisitor that records each key path with its type and unit.
#include "scenario_keys.h"

#include "skinsim/scenario/keys.h"
#include "skinsim/scenario/visitor.h"

namespace skinsim::sweep::detail {
namespace {

using scenario::Range;

class KeyCollector final : public scenario::ParamVisitor {
 public:
  explicit KeyCollector(ScenarioKeys& out) : out_(out) {}
  bool reading() const override { return false; }
  void number(std::string_view key, double&, const Range&, std::string_view unit,
              std::string_view) override {
    add(key, "number", unit);
  }
  void integer(std::string_view key, std::int64_t&, const Range&, std::string_view) override {
    add(key, "integer", "");
  }
  void boolean(std::string_view key, bool&, std::string_view) override { add(key, "boolean", ""); }
  void text(std::string_view key, std::string&, const std::vector<std::string>&,
            std::string_view) override {
    add(key, "text", "");
  }
  void duration(std::string_view key, SimTime&, const Range&, std::string_view) override {
    add(key, "duration", "s");
  }
  void numbers(std::string_view key, std::vector<double>&, const Range&, std::optional<std::size_t>,
               std::string_view unit, std::string_view) override {
    add(key, "numbers", unit);
  }
  void texts(std::string_view key, std::vector<std::string>&, const std::vector<std::string>&,
             std::string_view) override {
    add(key, "texts", "");
  }
  void error(std::string_view, const std::string&) override {}
  using ParamVisitor::integer;

 protected:
  bool enter_section(std::string_view key) override {
    path_.push_back(join(key));
    out_.containers.push_back(path_.back());
    return true;
  }
  void leave_section() override { path_.pop_back(); }
  std::optional<std::size_t> enter_list(std::string_view key, std::size_t current) override {
    path_.push_back(join(key));
    out_.containers.push_back(path_.back());
    return current;
  }
  void enter_element(std::size_t index) override {
    path_.push_back(path_.back() + "[" + std::to_string(index) + "]");
    out_.containers.push_back(path_.back());
  }
  void leave_element() override { path_.pop_back(); }
  void leave_list() override { path_.pop_back(); }

 private:
  // The full path of `key` in the current section.
  std::string join(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_.back() + "." + std::string(key);
  }
  void add(std::string_view key, const char* type, std::string_view unit) {
    out_.leaves[join(key)] = KeyInfo{type, std::string(unit)};
  }
  ScenarioKeys& out_;
  std::vector<std::string> path_;
};

}  // namespace

ScenarioKeys collect_scenario_keys(const scenario::Scenario& s) {
  ScenarioKeys keys;
  scenario::Scenario copy = s;  // visit() takes a mutable reference; never write to `s`
  KeyCollector c(keys);
  scenario::visit(c, copy);
  return keys;
}

}  // namespace skinsim::sweep::detail
