// The loading visitor: fills a parameter struct from a YAML tree, checking types and
// ranges, and collects Diagnostics (unknown keys with "did you mean", missing required
// keys, duplicate keys, wrong types, out-of-range values, failed cross-field checks).
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "skinsim/scenario/load.h"
#include "skinsim/scenario/visitor.h"
#include "skinsim/scenario/yaml_file.h"

namespace skinsim::scenario::detail {

// Where a YAML tree came from: the scenario file (marks are reported) or one --set.
struct Origin {
  std::string file;       // file name, or "--set key=value"
  bool use_marks = true;  // false for --set: its marks are not file positions
  bool set_mode = false;  // lists may be patched by "[i]" keys; elements are not fresh
  // The final pass after --set overrides (no YAML): lists are visited with their current
  // elements too, so the cross-field checks inside list elements run on the final values.
  bool recheck = false;
};

class YamlReader final : public ParamVisitor {
 public:
  // `root` is a map, or null (nothing given: every value keeps its current value).
  // Value problems go to `values`, failed cross-field checks (error()) to `checks`.
  YamlReader(const YAML::Node& root, Origin origin, std::vector<Diagnostic>& values,
             std::vector<Diagnostic>& checks);
  // Reports the unknown and missing keys of the root map; call after visit().
  void finish();

  bool reading() const override { return true; }
  void number(std::string_view key, double& value, const Range& range, std::string_view unit,
              std::string_view doc) override;
  void integer(std::string_view key, std::int64_t& value, const Range& range,
               std::string_view doc) override;
  void boolean(std::string_view key, bool& value, std::string_view doc) override;
  void text(std::string_view key, std::string& value, const std::vector<std::string>& choices,
            std::string_view doc) override;
  void duration(std::string_view key, SimTime& value, const Range& range_s,
                std::string_view doc) override;
  void numbers(std::string_view key, std::vector<double>& values, const Range& each,
               std::optional<std::size_t> size, std::string_view unit,
               std::string_view doc) override;
  void texts(std::string_view key, std::vector<std::string>& values,
             const std::vector<std::string>& choices, std::string_view doc) override;
  void yaml_values(std::string_view key, std::vector<std::string>& values,
                   std::string_view doc) override;
  bool given(std::string_view key) const override;
  void require(std::string_view key) override;
  void error(std::string_view key, const std::string& message) override;
  using ParamVisitor::integer;

 protected:
  bool enter_section(std::string_view key) override;
  void leave_section() override;
  std::optional<std::size_t> enter_list(std::string_view key, std::size_t current) override;
  void enter_element(std::size_t index) override;
  void leave_element() override;
  void leave_list() override;
  bool patching_list() const override;
  void value_error(std::string_view key, const std::string& message) override;

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node, value;
    bool used = false;
  };
  // One map being read (a section, a list element, or the root).
  struct Frame {
    std::string path;            // "arm.geometry", "world.obstacles[0]", "" for the root
    YAML::Node node;             // the map, or null when absent
    YAML::Mark mark;             // where problems of this map are reported
    std::vector<Entry> entries;  // in file order, first occurrence of each key
    std::map<std::string, std::size_t> index;
    std::vector<std::string> known, required;
    bool fresh = false;    // created from the YAML (required keys apply)
    bool present = false;  // the YAML spells this map out (possibly empty)
  };
  struct ListState {
    std::string path;
    YAML::Node node;  // the sequence, or the patch map
    YAML::Mark mark;
    bool patch = false;
    std::map<std::size_t, YAML::Node> patches;
  };

  void push_frame(std::string path, const YAML::Node& node, const YAML::Mark& fallback, bool fresh);
  void pop_frame();
  // The entry of `key` in the current frame (marked used), or nullptr when absent.
  Entry* take(std::string_view key);
  std::string path_of(std::string_view key) const;
  void report(std::vector<Diagnostic>& to, const YAML::Mark& mark, const std::string& key_path,
              const std::string& message);
  void report_value(const YAML::Node& node, const std::string& key_path,
                    const std::string& message);
  // Number from a scalar, or nullopt after reporting what was expected.
  std::optional<double> scalar_number(const YAML::Node& node, const std::string& key_path,
                                      const std::string& expected);
  bool check_range(const YAML::Node& node, const std::string& key_path, double x,
                   const Range& range, const std::string& what, std::string_view unit);
  std::optional<std::string> scalar_text(const YAML::Node& node, const std::string& key_path,
                                         const std::vector<std::string>& choices);

  Origin origin_;
  std::vector<Diagnostic>& values_;
  std::vector<Diagnostic>& checks_;
  std::vector<Frame> frames_;
  std::vector<ListState> lists_;
};

// The root map of the single YAML document of `text`, or nullopt after adding the reason
// (malformed, several documents, empty, not a map) to `out`.
std::optional<YAML::Node> parse_root(std::string_view text, const std::string& file,
                                     const YamlFileKind& kind, std::vector<Diagnostic>& out);
// Sorts a file's diagnostics into file order (line, column); stable for equal positions.
void sort_by_position(std::vector<Diagnostic>& ds);

// How a node is described in "got ..." ("a map", "a list", "nothing", "'abc'").
std::string describe(const YAML::Node& node);
// "> 0", ">= 0", "in [0, 1]", "" for no bounds.
std::string describe_range(const Range& r, std::string_view unit_suffix = "");

}  // namespace skinsim::scenario::detail
