// Fills the embedded page template with a run's data (viewer_page.h).
#include "skinsim/report/viewer_page.h"

#include <stdexcept>
#include <string_view>

#include "skinsim/report/viewer_data.h"
#include "skinsim/traces/atomic_file.h"
#include "viewer_assets.h"

namespace skinsim::report {
namespace {

// Replaces the one occurrence of `marker` in `page` by `content`.
void fill(std::string& page, std::string_view marker, std::string_view content) {
  const auto at = page.find(marker);
  if (at == std::string::npos || page.find(marker, at + 1) != std::string::npos)
    throw std::logic_error("viewer template: marker " + std::string(marker) + " not found once");
  page.replace(at, marker.size(), content);
}

// The data block's text. '<' only occurs inside JSON strings, where \u003c means the same:
// no "</script>" or "<!--" can end the data block early.
std::string data_text(const nlohmann::json& data) {
  std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (json.find('<') == std::string::npos) return json;  // the common case: no second copy
  std::string out;
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string page_text(std::string_view data) {
  std::string page(kViewerHtml);
  fill(page, "/*@SKINSIM_SCRIPT@*/", kViewerJs);
  fill(page, "/*@SKINSIM_DATA@*/", data);
  return page;
}

}  // namespace

std::string viewer_html(const nlohmann::json& data) { return page_text(data_text(data)); }

void write_viewer(const scenario::Scenario& s, const std::filesystem::path& run_dir,
                  const std::filesystem::path& file) {
  write_viewer_page(viewer_data(s, run_dir), file);
}

void write_viewer_page(nlohmann::json&& data, const std::filesystem::path& file) {
  std::string text = data_text(data);
  data = nlohmann::json();  // the data as JSON and as text are not held at once (600 s: 33 MB)
  traces::write_file_atomic(file, page_text(text));
}

}  // namespace skinsim::report
