// Loading a scenario: file or text -> YAML tree -> Scenario, then the --set overrides,
// each checked like the file; all problems as Diagnostics. Also the scenario hash.
#include "skinsim/scenario/load.h"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <system_error>

#include "pose_checks.h"
#include "skinsim/core/error.h"
#include "skinsim/core/input_file.h"
#include "skinsim/scenario/keys.h"
#include "yaml_reader.h"

namespace skinsim::scenario {
namespace {

using detail::Origin;
using detail::YamlReader;

Diagnostic file_error(const std::string& file, int line, int col, std::string message) {
  return Diagnostic{file, line, col, "", std::move(message)};
}

bool same_check(const Diagnostic& a, const Diagnostic& b) {
  return a.key_path == b.key_path && a.message == b.message;
}

// What the loader says of a file that is no scenario at all.
const YamlFileKind kScenarioFile{
    "empty scenario: expected a map of sections (write {} to take every default)",
    "expected a map of sections (name, arm, world, hardware, ...) at the top level"};

// One parsed --set: the overlay tree {a: {b: {"[2]": {c: value}}}}, or an error message.
struct SetOverride {
  std::string origin;  // "--set key=value"
  YAML::Node overlay;
  std::string error;
};

SetOverride parse_set(const std::string& text) {
  SetOverride s;
  s.origin = "--set " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    s.error = "expected key.path=value, got '" + text + "'";
    return s;
  }
  const std::string path = text.substr(0, eq);
  // Tokens: names separated by '.', each optionally followed by [index]s.
  std::vector<std::string> tokens;
  std::size_t i = 0;
  const auto bad_path = [&](const std::string& why) {
    s.error = "bad key path '" + path + "': " + why;
    return s;
  };
  while (i < path.size()) {
    std::size_t j = i;
    while (j < path.size() && (std::isalnum(static_cast<unsigned char>(path[j])) || path[j] == '_'))
      ++j;
    if (j == i) return bad_path("expected a key name at position " + std::to_string(i + 1));
    tokens.push_back(path.substr(i, j - i));
    i = j;
    while (i < path.size() && path[i] == '[') {
      std::size_t k = i + 1;
      while (k < path.size() && std::isdigit(static_cast<unsigned char>(path[k]))) ++k;
      if (k == i + 1 || k >= path.size() || path[k] != ']' || k - i > 10)
        return bad_path("expected [index] at position " + std::to_string(i + 1));
      tokens.push_back("[" + std::to_string(std::stoul(path.substr(i + 1, k - i - 1))) + "]");
      i = k + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.' || i + 1 == path.size())
        return bad_path("expected '.' and a key name at position " + std::to_string(i + 1));
      ++i;
    }
  }
  YAML::Node value;
  try {
    value.reset(YAML::Load(text.substr(eq + 1)));
  } catch (const YAML::Exception& e) {
    s.error = path + ": malformed value: " + e.msg;
    return s;
  } catch (const std::exception& e) {
    s.error = path + ": malformed value: " + e.what();
    return s;
  }
  for (auto t = tokens.rbegin(); t != tokens.rend(); ++t) {
    YAML::Node wrap(YAML::NodeType::Map);
    wrap[*t] = value;
    value.reset(wrap);  // rebind (operator= would overwrite the node in place)
  }
  s.overlay.reset(value);
  return s;
}

// Visits `s` with a reader over `root`; value problems and checks go to the two lists.
void read_into(Scenario& s, const YAML::Node& root, Origin origin, std::vector<Diagnostic>& values,
               std::vector<Diagnostic>& checks) {
  YamlReader r(root, std::move(origin), values, checks);
  visit(r, s);
  r.finish();
}

// Applies the --set overrides to `result`, given the file's own check results.
void apply_sets(LoadResult& result, const std::vector<std::string>& sets,
                std::vector<Diagnostic> file_checks) {
  if (sets.empty()) {
    result.diagnostics.insert(result.diagnostics.end(), file_checks.begin(), file_checks.end());
    detail::sort_by_position(result.diagnostics);
    return;
  }
  detail::sort_by_position(result.diagnostics);
  std::vector<std::vector<Diagnostic>> set_checks;
  std::vector<std::string> origins;
  for (const std::string& text : sets) {
    SetOverride o = parse_set(text);
    origins.push_back(o.origin);
    set_checks.emplace_back();
    if (!o.error.empty()) {
      result.diagnostics.push_back(file_error(o.origin, 0, 0, o.error));
      continue;
    }
    read_into(result.scenario, o.overlay, Origin{o.origin, false, true}, result.diagnostics,
              set_checks.back());
  }
  // Cross-field checks on the final values; each attributed to where it first appeared.
  std::vector<Diagnostic> unused, final_checks;
  read_into(result.scenario, YAML::Node(), Origin{"--set", false, true, true}, unused,
            final_checks);
  for (const Diagnostic& c : final_checks) {
    const auto in_file = std::find_if(file_checks.begin(), file_checks.end(),
                                      [&](const Diagnostic& f) { return same_check(f, c); });
    if (in_file != file_checks.end()) {
      result.diagnostics.push_back(*in_file);
      continue;
    }
    Diagnostic d = c;
    for (const auto& list : set_checks) {
      const auto it = std::find_if(list.begin(), list.end(),
                                   [&](const Diagnostic& f) { return same_check(f, c); });
      if (it != list.end()) {
        d = *it;
        break;
      }
    }
    result.diagnostics.push_back(d);
  }
}

// A pose check whose pose a --set changed is reported at that --set (the last one that
// names the start, the targets, or the whole host section).
void attribute_to_sets(std::vector<Diagnostic>& ds, const std::vector<std::string>& sets) {
  for (Diagnostic& d : ds) {
    const bool start = d.key_path.rfind("host.start", 0) == 0;
    for (auto it = sets.rbegin(); it != sets.rend(); ++it) {
      const std::string& t = *it;
      const bool names = t.rfind("host=", 0) == 0 || (start ? t.rfind("host.start_theta", 0) == 0
                                                            : t.rfind("host.targets", 0) == 0);
      if (!names) continue;
      d.file = "--set " + t;
      d.line = d.col = 0;
      break;
    }
  }
}

}  // namespace

std::string format(const Diagnostic& d) {
  std::string out = d.file;
  if (d.line > 0) out += ":" + std::to_string(d.line) + ":" + std::to_string(d.col);
  return out + ": error: " + d.message;
}

std::string format(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (std::size_t i = 0; i < ds.size(); ++i) out += (i ? "\n" : "") + format(ds[i]);
  return out;
}

LoadResult load_scenario_from_string(std::string_view yaml_text, const std::string& file_name,
                                     const std::vector<std::string>& sets) {
  LoadResult result;
  const std::optional<YAML::Node> root =
      detail::parse_root(yaml_text, file_name, kScenarioFile, result.diagnostics);
  if (!root) return result;
  std::vector<Diagnostic> checks;
  try {
    read_into(result.scenario, *root, Origin{file_name, true, false}, result.diagnostics, checks);
  } catch (const std::exception& e) {  // defensive: a yaml-cpp surprise is bad input, not a crash
    result.diagnostics.push_back(
        file_error(file_name, 0, 0, std::string("cannot read: ") + e.what()));
    return result;
  }
  apply_sets(result, sets, std::move(checks));
  // The poses against the world only for an otherwise clean scenario (no cascades from
  // obstacles or limits that are themselves in error).
  if (result.diagnostics.empty()) {
    std::vector<Diagnostic> unused, poses;
    YamlReader r(*root, Origin{file_name, true, false}, unused, poses);
    check_host_poses(r, result.scenario);
    attribute_to_sets(poses, sets);
    result.diagnostics = std::move(poses);
  }
  return result;
}

LoadResult load_scenario(const std::filesystem::path& file, const std::vector<std::string>& sets) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    LoadResult r;
    r.diagnostics.push_back(file_error(name, 0, 0, "cannot open scenario file: no such file"));
    return r;
  }
  if (std::filesystem::is_directory(file, ec)) {
    LoadResult r;
    r.diagnostics.push_back(file_error(name, 0, 0, "cannot open scenario file: it is a directory"));
    return r;
  }
  if (const std::string kind = non_regular_input(file); !kind.empty()) {  // would block or not end
    LoadResult r;
    r.diagnostics.push_back(file_error(
        name, 0, 0, "cannot open scenario file: it is " + kind + ", not a regular file"));
    return r;
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf())) {
    // An empty file makes `text << rdbuf` fail too; tell it apart from a read failure.
    if (in && text.str().empty()) return load_scenario_from_string("", name, sets);
    LoadResult r;
    r.diagnostics.push_back(file_error(name, 0, 0, "cannot read scenario file"));
    return r;
  }
  return load_scenario_from_string(text.str(), name, sets);
}

LoadResult load_defaults(const std::vector<std::string>& sets) {
  LoadResult result;
  std::vector<Diagnostic> checks;
  read_into(result.scenario, YAML::Node(YAML::NodeType::Map), Origin{"(defaults)", false, false},
            result.diagnostics, checks);
  apply_sets(result, sets, std::move(checks));
  // The poses against the world only for an otherwise clean scenario (no cascades from
  // obstacles or limits that are themselves in error).
  if (result.diagnostics.empty()) {
    std::vector<Diagnostic> unused, poses;
    YamlReader r(YAML::Node(YAML::NodeType::Map), Origin{"(defaults)", false, false}, unused,
                 poses);
    check_host_poses(r, result.scenario);
    attribute_to_sets(poses, sets);
    result.diagnostics = std::move(poses);
  }
  return result;
}

Scenario load_scenario_or_throw(const std::filesystem::path& file,
                                const std::vector<std::string>& sets) {
  LoadResult r = load_scenario(file, sets);
  if (!r.ok()) throw InputError(format(r.diagnostics));
  return std::move(r.scenario);
}

std::string scenario_hash(const Scenario& s) {
  const std::string text = to_yaml(s);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(text.data(), text.size(), digest, &len, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("scenario_hash: EVP_Digest failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

}  // namespace skinsim::scenario
