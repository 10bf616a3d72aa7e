// Suggestions for a mistyped subcommand (command_suggest.h).
#include "command_suggest.h"

#include <algorithm>

namespace skinsim::apps {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment: a swap of two neighbours ("rnu" for "run") is one edit too.
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string closest_name(const std::string& word, const std::vector<std::string>& names) {
  std::string best, prefixed;
  std::size_t best_d = word.size() + 1, prefixes = 0;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(word, n);
    if (d < best_d) {
      best_d = d;
      best = n;
    }
    if (!word.empty() && n.rfind(word, 0) == 0) {
      ++prefixes;
      prefixed = n;
    }
  }
  if (best_d <= 2 && 2 * best_d < word.size()) return best;
  return prefixes == 1 ? prefixed : "";
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc,
                                              const char* const* argv) {
  const CLI::App* at = &app;
  std::string path = "skinsim";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    const auto subs = at->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty() || word.empty() || word[0] == '-') return std::nullopt;
    std::vector<std::string> names;
    const CLI::App* next = nullptr;
    for (const auto* s : subs) {
      names.push_back(s->get_name());
      if (s->get_name() == word) next = s;
    }
    if (next) {
      at = next;
      path += " " + word;
      continue;
    }
    // A command that takes positionals (not only subcommands) owns its words.
    if (at->get_require_subcommand_min() == 0) return std::nullopt;
    std::string msg = path + ": unknown command '" + word + "'";
    const std::string near = closest_name(word, names);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    msg += "\nthe commands are: " + list + " (" + path + " --help)";
    return msg;
  }
  return std::nullopt;
}

}  // namespace skinsim::apps
