// Any skinsim YAML file read with the scenario loader's own visitor (a study uses it): one
// document whose root is a map, every key read as a visit() function declares it, every
// problem a Diagnostic FILE:LINE:COL at the offending entry.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/scenario/load.h"
#include "skinsim/scenario/visitor.h"

namespace skinsim::scenario {

// What to say of a file with no document, or whose root is not a map (", got ..." follows).
struct YamlFileKind {
  std::string empty;    // "empty study: expected a map with 'study' and 'parameters'"
  std::string not_map;  // "expected a map (study, parameters, plots) at the top level"
};

// Reads `text` (named `file_name` in diagnostics): `read(v)` with the loading visitor over
// the root map (types, ranges, unknown, duplicate and missing keys), then `check(v, so_far)`
// with a visitor whose error(path, message) is reported at the file's position of `path`,
// a path from the root ("parameters[1].values[0]"); `so_far` is what reading reported.
// Returns every diagnostic, in file order (line, column). Neither runs if the text is not
// one YAML document with a map at its root.
std::vector<Diagnostic> read_yaml_file(
    std::string_view text, const std::string& file_name, const YamlFileKind& kind,
    const std::function<void(ParamVisitor&)>& read,
    const std::function<void(ParamVisitor&, const std::vector<Diagnostic>&)>& check);

}  // namespace skinsim::scenario
