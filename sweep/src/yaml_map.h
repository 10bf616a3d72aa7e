// Reading the maps of a study file (private to sweep/src): each key taken by name, unknown
// keys reported with "did you mean", duplicates reported, every problem at its position.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "skinsim/scenario/load.h"

namespace skinsim::sweep::detail {

// Where diagnostics of one file go.
struct DiagSink {
  std::string file;
  std::vector<scenario::Diagnostic>* out;
  // Adds "FILE:LINE:COL: error: PATH: MESSAGE" at `mark` (no position if the mark is null).
  void error(const YAML::Mark& mark, const std::string& path, const std::string& message) const;
};

// A usable mark of `node`, or `fallback` when the node has none.
YAML::Mark mark_of(const YAML::Node& node, const YAML::Mark& fallback);
// "a map", "a list", "nothing", "'text'".
std::string describe(const YAML::Node& node);

class MapReader {
 public:
  // `node` should be a map at `path`; anything else is reported once (and reads nothing).
  MapReader(const DiagSink& sink, const YAML::Node& node, std::string path,
            const YAML::Mark& fallback);
  // The value of `key` (an undefined node if absent); marks the key as known.
  YAML::Node take(const std::string& key);
  // The key node of `key` (for positions), undefined if absent.
  YAML::Node key_node(const std::string& key) const;
  // Reports unknown keys (with a suggestion among the keys taken so far).
  void finish();
  // "path.key" (or "key" at the root).
  std::string path_of(const std::string& key) const;
  const YAML::Mark& mark() const { return mark_; }
  bool is_map() const { return ok_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node, value;
    bool used = false;
  };
  DiagSink sink_;
  std::string path_;
  YAML::Mark mark_;
  bool ok_ = false;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
};

}  // namespace skinsim::sweep::detail
