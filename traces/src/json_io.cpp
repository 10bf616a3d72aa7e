// Deterministic JSON output.
#include "skinsim/traces/json_io.h"

#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
// Throws on NaN/inf anywhere in `j`; `path` names the place for the message.
template <class Json>
void check_finite(const Json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.template get<double>())) {
    throw skinsim::InputError("JSON value at " + path + " is not finite");
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) check_finite(it.value(), path + "/" + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], path + "/" + std::to_string(i));
  }
}

// Invalid UTF-8 in a string (a scenario name, a file name) becomes U+FFFD instead of an
// exception after the work is done; valid text is written byte for byte.
template <class Json>
std::string dump_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}
}  // namespace

std::string json_text(const nlohmann::json& j) {
  check_finite(j, "");
  return dump_text(j);
}

std::string json_text(const nlohmann::ordered_json& j) {
  check_finite(j, "");
  return dump_text(j);
}

void write_json_file(const fs::path& file, const nlohmann::json& j) {
  write_file_atomic(file, json_text(j));
}

nlohmann::json read_json_file(const fs::path& file) {
  const std::string text = read_file(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw skinsim::InputError(file.string() + ": " + e.what());
  }
}

}  // namespace skinsim::traces
