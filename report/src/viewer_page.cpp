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

}  // namespace

std::string viewer_html(const nlohmann::json& data) {
  // '<' only occurs inside JSON strings, where \u003c means the same: no "</script>" or
  // "<!--" can end the data block early.
  std::string json;
  for (const char c : data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) {
    if (c == '<')
      json += "\\u003c";
    else
      json += c;
  }
  std::string page(kViewerHtml);
  fill(page, "/*@SKINSIM_SCRIPT@*/", kViewerJs);
  fill(page, "/*@SKINSIM_DATA@*/", json);
  return page;
}

void write_viewer(const scenario::Scenario& s, const std::filesystem::path& run_dir,
                  const std::filesystem::path& file) {
  traces::write_file_atomic(file, viewer_html(viewer_data(s, run_dir)));
}

}  // namespace skinsim::report
