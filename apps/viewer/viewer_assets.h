// The viewer's page template and script, embedded at build time (embed.cmake).
#pragma once

#include <string_view>

namespace skinsim::apps {

extern const std::string_view kViewerHtml;  // apps/viewer/viewer.html
extern const std::string_view kViewerJs;    // apps/viewer/viewer.js

}  // namespace skinsim::apps
