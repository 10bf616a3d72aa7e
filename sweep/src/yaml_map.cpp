// The study file's map reader (see yaml_map.h).
#include "yaml_map.h"

#include "suggest.h"

namespace skinsim::sweep::detail {

void DiagSink::error(const YAML::Mark& mark, const std::string& path,
                     const std::string& message) const {
  scenario::Diagnostic d;
  d.file = file;
  if (!mark.is_null()) {
    d.line = mark.line + 1;
    d.col = mark.column + 1;
  }
  d.key_path = path;
  d.message = path.empty() ? message : path + ": " + message;
  out->push_back(std::move(d));
}

YAML::Mark mark_of(const YAML::Node& node, const YAML::Mark& fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark m = node.Mark();
  return m.is_null() ? fallback : m;
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  const std::string& s = node.Scalar();
  return "'" + (s.size() <= 60 ? s : s.substr(0, 57) + "...") + "'";
}

MapReader::MapReader(const DiagSink& sink, const YAML::Node& node, std::string path,
                     const YAML::Mark& fallback)
    : sink_(sink), path_(std::move(path)), mark_(mark_of(node, fallback)) {
  if (!node.IsDefined() || !node.IsMap()) {
    sink_.error(mark_, path_, "expected a map, got " + describe(node));
    return;
  }
  ok_ = true;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;
    if (!k.IsScalar()) {
      sink_.error(mark_of(k, mark_), path_,
                  "expected a key name, got " + describe(k) + " as a key");
      continue;
    }
    bool dup = false;
    for (const Entry& e : entries_) {
      if (e.key != k.Scalar()) continue;
      sink_.error(mark_of(k, mark_), path_of(e.key),
                  "duplicate key (first given at line " +
                      std::to_string(mark_of(e.key_node, mark_).line + 1) + ")");
      dup = true;
    }
    if (!dup) entries_.push_back(Entry{k.Scalar(), k, it->second, false});
  }
}

std::string MapReader::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

YAML::Node MapReader::take(const std::string& key) {
  known_.push_back(key);
  for (Entry& e : entries_) {
    if (e.key != key) continue;
    e.used = true;
    return e.value;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node MapReader::key_node(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return e.key_node;
  return YAML::Node(YAML::NodeType::Undefined);
}

void MapReader::finish() {
  for (const Entry& e : entries_) {
    if (e.used) continue;
    std::string message = "unknown key";
    const std::string near = closest(e.key, known_);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    sink_.error(mark_of(e.key_node, mark_), path_of(e.key), message);
  }
}

}  // namespace skinsim::sweep::detail
