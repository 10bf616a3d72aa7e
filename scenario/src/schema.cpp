// A non-reading ParamVisitor that records each key with its range and value (schema.h).
#include "skinsim/scenario/schema.h"

#include "skinsim/scenario/keys.h"

namespace skinsim::scenario {
namespace {

class SchemaCollector final : public ParamVisitor {
 public:
  SchemaCollector(std::vector<SchemaKey>& out, std::vector<std::string>& sections)
      : out_(out), sections_(sections) {}
  bool reading() const override { return false; }
  void number(std::string_view key, double& value, const Range& range, std::string_view unit,
              std::string_view) override {
    add(key, "number", unit, range, {}).number = value;
  }
  void integer(std::string_view key, std::int64_t& value, const Range& range,
               std::string_view) override {
    add(key, "integer", "", range, {}).number = static_cast<double>(value);
  }
  void boolean(std::string_view key, bool& value, std::string_view) override {
    add(key, "boolean", "", {}, {}).number = value ? 1 : 0;
  }
  void text(std::string_view key, std::string& value, const std::vector<std::string>& choices,
            std::string_view) override {
    add(key, "text", "", {}, choices).text = value;
  }
  void duration(std::string_view key, SimTime& value, const Range& range,
                std::string_view) override {
    add(key, "duration", "s", range, {}).number = value.seconds();
  }
  void numbers(std::string_view key, std::vector<double>&, const Range& each,
               std::optional<std::size_t>, std::string_view unit, std::string_view) override {
    add(key, "numbers", unit, each, {});
  }
  void texts(std::string_view key, std::vector<std::string>&,
             const std::vector<std::string>& choices, std::string_view) override {
    add(key, "texts", "", {}, choices);
  }
  void error(std::string_view, const std::string&) override {}
  void documentation_only() override { documentation_only_ = true; }
  using ParamVisitor::integer;

 protected:
  bool enter_section(std::string_view key) override {
    path_.push_back(join(key));
    sections_.push_back(path_.back());
    return true;
  }
  void leave_section() override { path_.pop_back(); }
  std::optional<std::size_t> enter_list(std::string_view key, std::size_t current) override {
    path_.push_back(join(key));
    sections_.push_back(path_.back());
    return current;
  }
  void enter_element(std::size_t index) override {
    path_.push_back(path_.back() + "[" + std::to_string(index) + "]");
    sections_.push_back(path_.back());
  }
  void leave_element() override { path_.pop_back(); }
  void leave_list() override { path_.pop_back(); }

 private:
  std::string join(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_.back() + "." + std::string(key);
  }
  SchemaKey& add(std::string_view key, const char* type, std::string_view unit, const Range& r,
                 const std::vector<std::string>& choices) {
    out_.push_back(
        SchemaKey{join(key), type, std::string(unit), r, choices, 0.0, "", documentation_only_});
    documentation_only_ = false;
    return out_.back();
  }
  std::vector<SchemaKey>& out_;
  std::vector<std::string>& sections_;
  std::vector<std::string> path_;
  bool documentation_only_ = false;  // for the next key
};

}  // namespace

namespace {
// Both tables of `s`.
void collect(const Scenario& s, std::vector<SchemaKey>& keys, std::vector<std::string>& sections) {
  Scenario copy = s;  // visit() takes a mutable reference; never write to `s`
  SchemaCollector c(keys, sections);
  visit(c, copy);
}
}  // namespace

std::vector<SchemaKey> schema_keys(const Scenario& s) {
  std::vector<SchemaKey> keys;
  std::vector<std::string> sections;
  collect(s, keys, sections);
  return keys;
}

std::vector<std::string> schema_sections(const Scenario& s) {
  std::vector<SchemaKey> keys;
  std::vector<std::string> sections;
  collect(s, keys, sections);
  return sections;
}

}  // namespace skinsim::scenario
