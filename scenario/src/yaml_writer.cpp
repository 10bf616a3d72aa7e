// The printing visitor: the effective configuration as YAML, every key with its unit and
// doc as a trailing comment. Its output loads back to an equal Scenario.
#include <cstdio>
#include <string>
#include <vector>

#include "skinsim/scenario/duration.h"
#include "skinsim/scenario/keys.h"
#include "skinsim/scenario/load.h"
#include "text_util.h"

namespace skinsim::scenario {
namespace {

// `s` as a YAML double-quoted scalar.
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

class YamlWriter final : public ParamVisitor {
 public:
  YamlWriter() { frames_.push_back({}); }
  // The document (after visiting the root).
  std::string text() const {
    std::string out;
    for (const std::string& l : frames_.front().lines) out += l + "\n";
    return out;
  }

  bool reading() const override { return false; }
  void number(std::string_view key, double& value, const Range&, std::string_view unit,
              std::string_view doc) override {
    line(key, detail::format_number(value), unit, doc);
  }
  void integer(std::string_view key, std::int64_t& value, const Range&,
               std::string_view doc) override {
    line(key, std::to_string(value), "", doc);
  }
  using ParamVisitor::integer;
  void boolean(std::string_view key, bool& value, std::string_view doc) override {
    line(key, value ? "true" : "false", "", doc);
  }
  void text(std::string_view key, std::string& value, const std::vector<std::string>& choices,
            std::string_view doc) override {
    line(key, quote(value), "", with_choices(doc, choices));
  }
  void duration(std::string_view key, SimTime& value, const Range&, std::string_view doc) override {
    line(key, format_duration(value), "", doc);
  }
  void numbers(std::string_view key, std::vector<double>& values, const Range&,
               std::optional<std::size_t>, std::string_view unit, std::string_view doc) override {
    std::string v = "[";
    for (std::size_t i = 0; i < values.size(); ++i)
      v += (i ? ", " : "") + detail::format_number(values[i]);
    line(key, v + "]", unit, doc);
  }
  void texts(std::string_view key, std::vector<std::string>& values,
             const std::vector<std::string>& choices, std::string_view doc) override {
    std::string v = "[";
    for (std::size_t i = 0; i < values.size(); ++i) v += (i ? ", " : "") + quote(values[i]);
    line(key, v + "]", "", with_choices(doc, choices));
  }
  void error(std::string_view, const std::string&) override {}

 protected:
  bool enter_section(std::string_view key) override {
    frames_.push_back({std::string(key), {}});
    return true;
  }
  void leave_section() override {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (f.lines.empty()) {
      add(f.key + ": {}");
      return;
    }
    add(f.key + ":");
    for (const std::string& l : f.lines) add("  " + l);
  }
  std::optional<std::size_t> enter_list(std::string_view key, std::size_t current) override {
    frames_.push_back({std::string(key), {}});
    return current;
  }
  void enter_element(std::size_t) override { frames_.push_back({}); }
  void leave_element() override {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (f.lines.empty()) {
      add("- {}");
      return;
    }
    for (std::size_t i = 0; i < f.lines.size(); ++i) add((i ? "  " : "- ") + f.lines[i]);
  }
  void leave_list() override {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (f.lines.empty()) {
      add(f.key + ": []");
      return;
    }
    add(f.key + ":");
    for (const std::string& l : f.lines) add("  " + l);
  }

 private:
  struct Frame {
    std::string key;
    std::vector<std::string> lines;
  };
  static std::string with_choices(std::string_view doc, const std::vector<std::string>& choices) {
    if (choices.empty()) return std::string(doc);
    std::string c = "one of";
    for (std::size_t i = 0; i < choices.size(); ++i) c += (i ? " | " : " ") + choices[i];
    return doc.empty() ? c : std::string(doc) + "; " + c;
  }
  void add(std::string l) { frames_.back().lines.push_back(std::move(l)); }
  void documentation_only() override { documentation_only_ = true; }
  // "key: value  # [unit] doc", the comment aligned at column 40 where possible.
  void line(std::string_view key, const std::string& value, std::string_view unit,
            std::string_view doc) {
    std::string l = std::string(key) + ": " + value;
    std::string comment;
    if (!unit.empty()) comment = "[" + std::string(unit) + "]";
    if (!doc.empty()) comment += (comment.empty() ? "" : " ") + std::string(doc);
    if (documentation_only_)
      comment += (comment.empty() ? "" : " ") + std::string("(documentation only)");
    documentation_only_ = false;
    if (!comment.empty()) {
      const std::size_t indent = 2 * (frames_.size() - 1);
      const std::size_t width = l.size() + indent;
      l += std::string(width < 38 ? 38 - width : 0, ' ') + "  # " + comment;
    }
    add(std::move(l));
  }

  std::vector<Frame> frames_;
  bool documentation_only_ = false;  // for the next key
};

}  // namespace

std::string to_yaml(const Scenario& s) {
  Scenario copy = s;
  YamlWriter w;
  visit(w, copy);
  return w.text();
}

}  // namespace skinsim::scenario
