// The loading visitor (see yaml_reader.h).
#include "yaml_reader.h"

#include <cmath>

#include "skinsim/scenario/duration.h"
#include "skinsim/scenario/number_text.h"
#include "text_util.h"

namespace skinsim::scenario::detail {
namespace {

// A usable mark of `node`, or `fallback` when the node has none.
YAML::Mark mark_of(const YAML::Node& node, const YAML::Mark& fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark m = node.Mark();
  return m.is_null() ? fallback : m;
}

// `text` shortened for a message.
std::string clip(const std::string& text) {
  if (text.size() <= 60) return text;
  return text.substr(0, 57) + "...";
}

// " (unit)" or "".
std::string unit_note(std::string_view unit) {
  return unit.empty() ? std::string() : " (" + std::string(unit) + ")";
}

bool in_range(double x, const Range& r) {
  if (r.min && (r.min_exclusive ? !(x > *r.min) : !(x >= *r.min))) return false;
  if (r.max && (r.max_exclusive ? !(x < *r.max) : !(x <= *r.max))) return false;
  return true;
}

// "[3]" -> 3 (as written by the --set overlay), or nullopt.
std::optional<std::size_t> patch_index(const std::string& key) {
  if (key.size() < 3 || key.front() != '[' || key.back() != ']') return std::nullopt;
  const auto i = parse_integer(std::string_view(key).substr(1, key.size() - 2));
  if (!i || *i < 0) return std::nullopt;
  return static_cast<std::size_t>(*i);
}

}  // namespace

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "'" + clip(node.Scalar()) + "'";
}

std::string describe_range(const Range& r, std::string_view unit_suffix) {
  const std::string u(unit_suffix);
  if (r.min && r.max)
    return std::string("in ") + (r.min_exclusive ? "(" : "[") + format_number(*r.min) + u + ", " +
           format_number(*r.max) + u + (r.max_exclusive ? ")" : "]");
  if (r.min) return (r.min_exclusive ? "> " : ">= ") + format_number(*r.min) + u;
  if (r.max) return (r.max_exclusive ? "< " : "<= ") + format_number(*r.max) + u;
  return "";
}

YamlReader::YamlReader(const YAML::Node& root, Origin origin, std::vector<Diagnostic>& values,
                       std::vector<Diagnostic>& checks)
    : origin_(std::move(origin)), values_(values), checks_(checks) {
  YAML::Mark start;
  start.line = 0;
  start.column = 0;
  push_frame("", root, start, !origin_.set_mode);
}

void YamlReader::finish() {
  while (!frames_.empty()) pop_frame();
}

void YamlReader::report(std::vector<Diagnostic>& to, const YAML::Mark& mark,
                        const std::string& key_path, const std::string& message) {
  Diagnostic d;
  d.file = origin_.file;
  if (origin_.use_marks && !mark.is_null()) {
    d.line = mark.line + 1;
    d.col = mark.column + 1;
  }
  d.key_path = key_path;
  d.message = key_path.empty() ? message : key_path + ": " + message;
  to.push_back(std::move(d));
}

void YamlReader::report_value(const YAML::Node& node, const std::string& key_path,
                              const std::string& message) {
  report(values_, mark_of(node, frames_.back().mark), key_path, message);
}

std::string YamlReader::path_of(std::string_view key) const {
  const std::string& base = frames_.back().path;
  if (key.empty()) return base;
  if (base.empty() || key.front() == '[') return base + std::string(key);
  return base + "." + std::string(key);
}

void YamlReader::push_frame(std::string path, const YAML::Node& node, const YAML::Mark& fallback,
                            bool fresh) {
  Frame f;
  f.path = std::move(path);
  f.mark = mark_of(node, fallback);
  f.fresh = fresh;
  f.present = node.IsDefined() && (node.IsMap() || node.IsNull());
  if (node.IsDefined() && node.IsMap()) {
    f.node.reset(node);
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node k = it->first;
      const std::string where = f.path.empty() ? "" : f.path + ": ";
      if (!k.IsScalar()) {
        report(values_, mark_of(k, f.mark), f.path,
               "expected a key name, got " + describe(k) + " as a key");
        continue;
      }
      const std::string name = k.Scalar();
      const auto found = f.index.find(name);
      const std::string full = f.path.empty() ? name : f.path + "." + name;
      if (found != f.index.end()) {
        const YAML::Mark first = mark_of(f.entries[found->second].key_node, f.mark);
        report(values_, mark_of(k, f.mark), full,
               "duplicate key (first given at line " + std::to_string(first.line + 1) + ")");
        continue;
      }
      f.index.emplace(name, f.entries.size());
      f.entries.push_back(Entry{name, k, it->second, false});
    }
  }
  frames_.push_back(std::move(f));
}

void YamlReader::pop_frame() {
  Frame& f = frames_.back();
  for (const Entry& e : f.entries) {
    if (e.used) continue;
    const std::string full = f.path.empty() ? e.key : f.path + "." + e.key;
    std::string message = "unknown key";
    const std::string near = closest(e.key, f.known);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    report(values_, mark_of(e.key_node, f.mark), full, message);
  }
  if (f.fresh && f.present) {
    for (const std::string& r : f.required)
      if (!f.index.count(r))
        report(values_, f.mark, f.path.empty() ? r : f.path + "." + r, "missing required key");
  }
  frames_.pop_back();
}

YamlReader::Entry* YamlReader::take(std::string_view key) {
  Frame& f = frames_.back();
  const std::string k(key);
  f.known.push_back(k);
  const auto it = f.index.find(k);
  if (it == f.index.end()) return nullptr;
  Entry& e = f.entries[it->second];
  e.used = true;
  return &e;
}

std::optional<double> YamlReader::scalar_number(const YAML::Node& node, const std::string& key_path,
                                                const std::string& expected) {
  std::optional<double> x;
  if (node.IsScalar()) x = parse_number(node.Scalar());
  if (!x) report_value(node, key_path, "expected " + expected + ", got " + describe(node));
  return x;
}

bool YamlReader::check_range(const YAML::Node& node, const std::string& key_path, double x,
                             const Range& range, const std::string& what, std::string_view unit) {
  if (in_range(x, range)) return true;
  report_value(node, key_path,
               "expected " + what + " " + describe_range(range) + unit_note(unit) + ", got " +
                   clip(node.Scalar()));
  return false;
}

void YamlReader::number(std::string_view key, double& value, const Range& range,
                        std::string_view unit, std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  const std::string path = path_of(key);
  const std::optional<double> x = scalar_number(e->value, path, "a number" + unit_note(unit));
  if (x && check_range(e->value, path, *x, range, "a number", unit)) value = *x;
}

void YamlReader::integer(std::string_view key, std::int64_t& value, const Range& range,
                         std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  const std::string path = path_of(key);
  std::optional<std::int64_t> x;
  if (e->value.IsScalar()) x = parse_integer(e->value.Scalar());
  if (!x) {
    report_value(e->value, path, "expected an integer, got " + describe(e->value));
    return;
  }
  if (check_range(e->value, path, static_cast<double>(*x), range, "an integer", "")) value = *x;
}

void YamlReader::boolean(std::string_view key, bool& value, std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  const std::optional<bool> b =
      e->value.IsScalar() ? parse_boolean(e->value.Scalar()) : std::nullopt;
  if (b)
    value = *b;
  else
    report_value(e->value, path_of(key), "expected true or false, got " + describe(e->value));
}

std::optional<std::string> YamlReader::scalar_text(const YAML::Node& node,
                                                   const std::string& key_path,
                                                   const std::vector<std::string>& choices) {
  std::string s;
  if (node.IsScalar()) {
    s = node.Scalar();
  } else if (!node.IsNull() || !choices.empty()) {
    report_value(
        node, key_path,
        (choices.empty() ? "expected a string" : "expected one of " + quoted_list(choices)) +
            ", got " + describe(node));
    return std::nullopt;
  }
  if (!choices.empty()) {
    bool ok = false;
    for (const std::string& c : choices) ok = ok || c == s;
    if (!ok) {
      std::string message = "expected one of " + quoted_list(choices) + ", got " + describe(node);
      const std::string near = closest(s, choices);
      if (!near.empty()) message += "; did you mean '" + near + "'?";
      report_value(node, key_path, message);
      return std::nullopt;
    }
  }
  return s;
}

void YamlReader::text(std::string_view key, std::string& value,
                      const std::vector<std::string>& choices, std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  if (auto s = scalar_text(e->value, path_of(key), choices)) value = std::move(*s);
}

void YamlReader::duration(std::string_view key, SimTime& value, const Range& range_s,
                          std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  const std::string path = path_of(key);
  std::string why;
  std::optional<SimTime> t;
  if (e->value.IsScalar()) t = parse_duration(e->value.Scalar(), &why);
  if (!t) {
    if (why.empty()) why = "expected a duration such as '36 ms' or a number of seconds";
    report_value(e->value, path, why + ", got " + describe(e->value));
    return;
  }
  if (!in_range(t->seconds(), range_s) ||
      (range_s.min && *range_s.min == 0.0 && range_s.min_exclusive && t->count_ns() <= 0)) {
    report_value(e->value, path,
                 "expected a duration " + describe_range(range_s, " s") + ", got " +
                     clip(e->value.Scalar()));
    return;
  }
  value = *t;
}

void YamlReader::numbers(std::string_view key, std::vector<double>& values, const Range& each,
                         std::optional<std::size_t> size, std::string_view unit, std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  const std::string path = path_of(key);
  if (e->value.IsNull()) {
    if (size && *size != 0)
      report_value(e->value, path,
                   "expected a list of " + std::to_string(*size) + " numbers, got nothing");
    else
      values.clear();
    return;
  }
  if (!e->value.IsSequence()) {
    report_value(e->value, path,
                 "expected a list of numbers" + unit_note(unit) + ", got " + describe(e->value));
    return;
  }
  if (size && e->value.size() != *size) {
    report_value(e->value, path,
                 "expected a list of exactly " + std::to_string(*size) + " numbers, got " +
                     std::to_string(e->value.size()));
    return;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < e->value.size(); ++i) {
    const YAML::Node item = e->value[i];
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    const std::optional<double> x = scalar_number(item, item_path, "a number" + unit_note(unit));
    if (!x || !check_range(item, item_path, *x, each, "a number", unit)) {
      ok = false;
      continue;
    }
    out.push_back(*x);
  }
  if (ok) values = std::move(out);
}

void YamlReader::texts(std::string_view key, std::vector<std::string>& values,
                       const std::vector<std::string>& choices, std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  const std::string path = path_of(key);
  if (e->value.IsNull()) {
    values.clear();
    return;
  }
  if (!e->value.IsSequence()) {
    report_value(e->value, path, "expected a list of strings, got " + describe(e->value));
    return;
  }
  std::vector<std::string> out;
  bool ok = true;
  for (std::size_t i = 0; i < e->value.size(); ++i) {
    const YAML::Node item = e->value[i];
    auto s = scalar_text(item, path + "[" + std::to_string(i) + "]", choices);
    if (!s) {
      ok = false;
      continue;
    }
    out.push_back(std::move(*s));
  }
  if (ok) values = std::move(out);
}

void YamlReader::yaml_values(std::string_view key, std::vector<std::string>& values,
                             std::string_view) {
  Entry* e = take(key);
  if (!e) return;
  const std::string path = path_of(key);
  const std::string expected =
      "expected a non-empty list of values (scalars, or flat lists for list keys)";
  if (!e->value.IsSequence() || e->value.size() == 0) {
    report_value(e->value, path, expected + ", got " + describe(e->value));
    return;
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < e->value.size(); ++i) {
    const YAML::Node item = e->value[i];
    bool flat = item.IsScalar() || item.IsSequence();
    if (item.IsSequence())
      for (const auto& x : item) flat = flat && x.IsScalar();
    if (!flat) {
      report_value(
          item, path + "[" + std::to_string(i) + "]",
          "expected a value (a scalar, or a flat list for a list key), got " + describe(item));
      continue;
    }
    YAML::Emitter text;
    if (item.IsScalar())
      text << item.Scalar();
    else
      text << YAML::Flow << item;
    out.emplace_back(text.c_str());
  }
  if (out.size() == e->value.size()) values = std::move(out);
}

bool YamlReader::given(std::string_view key) const {
  return frames_.back().index.count(std::string(key)) > 0;
}

void YamlReader::require(std::string_view key) { frames_.back().required.emplace_back(key); }

void YamlReader::value_error(std::string_view key, const std::string& message) {
  const Frame& f = frames_.back();
  const auto it = f.index.find(std::string(key));
  const YAML::Node node = it == f.index.end() ? YAML::Node() : f.entries[it->second].value;
  report_value(node, path_of(key), message);
}

void YamlReader::error(std::string_view key, const std::string& message) {
  // Follow the dotted path as far as the YAML spells it, for the best position.
  const Frame& f = frames_.back();
  YAML::Mark mark = f.mark;
  YAML::Node node = f.node;
  std::string_view rest = key;
  while (!rest.empty() && node.IsDefined() && !node.IsNull()) {
    std::string_view part;
    if (rest.front() == '[') {
      const auto close = rest.find(']');
      part = rest.substr(0, close == std::string_view::npos ? rest.size() : close + 1);
    } else {
      part = rest.substr(0, std::min(rest.find('.'), rest.find('[')));
    }
    rest.remove_prefix(part.size());
    if (!rest.empty() && rest.front() == '.') rest.remove_prefix(1);
    YAML::Node next;
    if (part.front() == '[') {
      const auto i = patch_index(std::string(part));
      if (!i || !node.IsSequence() || *i >= node.size()) break;
      next = node[*i];
    } else {
      if (!node.IsMap()) break;
      for (auto it = node.begin(); it != node.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == part) {
          next = it->second;
          break;
        }
      if (!next.IsDefined()) break;
    }
    node.reset(next);  // rebind (operator= would overwrite the tree's node)
    mark = mark_of(node, mark);
  }
  report(checks_, mark, path_of(key), message);
}

bool YamlReader::enter_section(std::string_view key) {
  Entry* e = take(key);
  const std::string path = path_of(key);
  YAML::Node node;
  if (e) {
    if (e->value.IsMap()) {
      node.reset(e->value);
    } else if (!e->value.IsNull()) {
      report_value(e->value, path, "expected a map, got " + describe(e->value));
    }
  }
  push_frame(path, node, e ? mark_of(e->value, frames_.back().mark) : frames_.back().mark,
             frames_.back().fresh && e != nullptr);
  return true;
}

void YamlReader::leave_section() { pop_frame(); }

std::optional<std::size_t> YamlReader::enter_list(std::string_view key, std::size_t current) {
  Entry* e = take(key);
  if (!e && origin_.recheck) {  // every element as it is, nothing patched
    ListState l;
    l.path = path_of(key);
    l.mark = frames_.back().mark;
    l.patch = true;
    lists_.push_back(std::move(l));
    return current;
  }
  if (!e) return std::nullopt;
  const std::string path = path_of(key);
  ListState l;
  l.path = path;
  l.node = e->value;
  l.mark = mark_of(e->value, frames_.back().mark);
  std::size_t n = 0;
  if (e->value.IsSequence()) {
    n = e->value.size();
  } else if (e->value.IsNull()) {
    n = 0;
  } else if (e->value.IsMap() && origin_.set_mode) {
    // A --set of key[i].field: patch the existing elements.
    l.patch = true;
    n = current;
    for (auto it = e->value.begin(); it != e->value.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
      const auto i = patch_index(k);
      if (!i) {
        report_value(e->value, path,
                     "expected a list; address an element as " + std::string(key) + "[i], got '" +
                         clip(k) + "'");
        return std::nullopt;
      }
      if (*i >= current) {
        report_value(e->value, path + k,
                     "index out of range: the list has " + std::to_string(current) +
                         " elements (replace the whole list to add elements)");
        return std::nullopt;
      }
      l.patches[*i] = it->second;
    }
  } else {
    report_value(e->value, path, "expected a list, got " + describe(e->value));
    return std::nullopt;
  }
  lists_.push_back(std::move(l));
  return n;
}

bool YamlReader::patching_list() const { return !lists_.empty() && lists_.back().patch; }

void YamlReader::enter_element(std::size_t index) {
  const ListState& l = lists_.back();
  const std::string path = l.path + "[" + std::to_string(index) + "]";
  YAML::Node node;
  bool fresh = true;
  if (l.patch) {
    const auto it = l.patches.find(index);
    if (it != l.patches.end()) node.reset(it->second);
    fresh = false;
  } else {
    node.reset(l.node[index]);
  }
  const YAML::Mark mark = mark_of(node, l.mark);
  if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
    report(values_, mark, path, "expected a map, got " + describe(node));
    fresh = false;  // one error for this element is enough
  }
  push_frame(path, node, mark, fresh);
}

void YamlReader::leave_element() { pop_frame(); }

void YamlReader::leave_list() { lists_.pop_back(); }

}  // namespace skinsim::scenario::detail
