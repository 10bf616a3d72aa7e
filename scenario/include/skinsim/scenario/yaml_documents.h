// Counting the documents of a YAML stream safely, for every skinsim file loader.
// yaml-cpp 0.7's YAML::LoadAll loops forever on a token that starts no node (a leading
// ','; jbeder/yaml-cpp#1040, fixed upstream by PR #1319), so documents are counted with
// an event Parser first. Needs yaml-cpp on the include path of the caller.
#pragma once

#include <yaml-cpp/mark.h>

#include <cstddef>
#include <string>
#include <vector>

namespace skinsim::scenario {

// Where the first `limit` documents of `text` start. Two equal starts mean the parser did
// not advance: the stream is malformed there. Throws YAML::ParserException on bad YAML.
std::vector<YAML::Mark> yaml_document_starts(const std::string& text, std::size_t limit);

}  // namespace skinsim::scenario
