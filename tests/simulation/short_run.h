// What the simulation tests of a short rectangle run share (compact_traces_test.cpp,
// traced_outputs_test.cpp): the scenario, its shortening and a per-process folder name.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace skinsim::testing {

inline const std::string kRectangle =
    std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml";
// Through the first contact (about 2.5 s) and some contour following.
inline const std::vector<std::string> kShort{"sim.max_time=4"};

// `prefix`_<pid>_`name` under the temp folder, removed (not created: a run makes it).
inline std::filesystem::path run_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  (prefix + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace skinsim::testing
