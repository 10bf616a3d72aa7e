// Parsing one YAML document for a file loader, and reading any file with the loading
// visitor (yaml_file.h). The scenario loader and the study loader share both.
#include "skinsim/scenario/yaml_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <tuple>

#include "skinsim/scenario/yaml_documents.h"
#include "yaml_reader.h"

namespace skinsim::scenario::detail {
namespace {

Diagnostic file_error(const std::string& file, int line, int col, std::string message) {
  return Diagnostic{file, line, col, "", std::move(message)};
}

// Position of a yaml-cpp mark as (line, col), 1-based; (0, 0) when unknown.
Diagnostic at_mark(const std::string& file, const YAML::Mark& m, std::string message) {
  return file_error(file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1,
                    std::move(message));
}

// The root node of the single document of `text`, or nullopt after reporting why not.
// Documents are counted with a Parser first, not with YAML::LoadAll: yaml-cpp 0.7 loops
// forever there on a token that starts no node (a leading ','; jbeder/yaml-cpp#1040, fixed
// upstream by PR #1319). A document that does not advance the parser is malformed.
std::optional<YAML::Node> parse_document(const std::string& text, const std::string& file,
                                         const YamlFileKind& kind, std::vector<Diagnostic>& out) {
  const std::vector<YAML::Mark> starts = yaml_document_starts(text, 2);
  if (starts.size() >= 2) {
    const YAML::Mark first = starts[0], second = starts[1];
    if (second.pos == first.pos) {
      const std::size_t at = static_cast<std::size_t>(std::max(0, first.pos));
      const std::string what = at < text.size() ? "'" + text.substr(at, 1) + "'" : "end of input";
      out.push_back(at_mark(file, first, "malformed YAML: unexpected " + what));
    } else {
      out.push_back(at_mark(file, second, "expected one YAML document, found several"));
    }
    return std::nullopt;
  }
  YAML::Node root = YAML::Load(text);
  if (starts.empty() || root.IsNull()) {
    out.push_back(file_error(file, 0, 0, kind.empty));
    return std::nullopt;
  }
  if (!root.IsMap()) {
    out.push_back(at_mark(file, root.Mark(), kind.not_map + ", got " + describe(root)));
    return std::nullopt;
  }
  return root;
}

}  // namespace

std::optional<YAML::Node> parse_root(std::string_view text, const std::string& file,
                                     const YamlFileKind& kind, std::vector<Diagnostic>& out) {
  try {
    return parse_document(std::string(text), file, kind, out);
  } catch (const YAML::ParserException& e) {
    out.push_back(at_mark(file, e.mark, "malformed YAML: " + e.msg));
  } catch (const std::exception& e) {
    out.push_back(file_error(file, 0, 0, std::string("malformed YAML: ") + e.what()));
  }
  return std::nullopt;
}

void sort_by_position(std::vector<Diagnostic>& ds) {
  std::stable_sort(ds.begin(), ds.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.line, a.col) < std::tie(b.line, b.col);
  });
}

}  // namespace skinsim::scenario::detail

namespace skinsim::scenario {

std::vector<Diagnostic> read_yaml_file(
    std::string_view text, const std::string& file_name, const YamlFileKind& kind,
    const std::function<void(ParamVisitor&)>& read,
    const std::function<void(ParamVisitor&, const std::vector<Diagnostic>&)>& check) {
  std::vector<Diagnostic> out;
  const std::optional<YAML::Node> root = detail::parse_root(text, file_name, kind, out);
  if (!root) return out;
  const detail::Origin origin{file_name, true, false};
  try {
    std::vector<Diagnostic> checks;
    detail::YamlReader r(*root, origin, out, checks);
    read(r);
    r.finish();
    out.insert(out.end(), checks.begin(), checks.end());
    // A reader that is never finished: it only places the checks' errors.
    std::vector<Diagnostic> unused;
    detail::YamlReader placer(*root, origin, unused, checks);
    checks.clear();
    check(placer, out);
    out.insert(out.end(), checks.begin(), checks.end());
  } catch (const std::exception& e) {  // a yaml-cpp surprise is bad input, not a crash
    out.push_back(detail::file_error(file_name, 0, 0, std::string("cannot read: ") + e.what()));
  }
  detail::sort_by_position(out);
  return out;
}

}  // namespace skinsim::scenario
