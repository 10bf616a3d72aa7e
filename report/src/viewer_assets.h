// The viewer's page template and script, embedded at build time (embed.cmake).
#pragma once

#include <string_view>

namespace skinsim::report {

extern const std::string_view kViewerHtml;  // report/viewer/viewer.html
extern const std::string_view kViewerJs;    // report/viewer/viewer.js

}  // namespace skinsim::report
