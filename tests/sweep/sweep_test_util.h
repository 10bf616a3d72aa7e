// Helpers of the sweep tests: a temporary folder with a base scenario and study files.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "skinsim/scenario/load.h"
#include "skinsim/sweep/study.h"

namespace skinsim::sweep::testing {

// A fresh temporary folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "sweep_test_XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/name and returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// Reads a whole file.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Loads `study` (written as study.yaml next to a minimal base scenario) and returns the
// formatted diagnostics, one per line, naming the file relatively so the expected texts do
// not depend on the temporary folder.
inline std::string errors_of(const TempDir& dir, const std::string& study) {
  dir.write("base.yaml", "name: base\n");
  const auto file = dir.write("study.yaml", study);
  std::string out = scenario::format(load_study(file).diagnostics);
  for (std::size_t at; (at = out.find(file.string())) != std::string::npos;)
    out.replace(at, file.string().size(), "study.yaml");
  return out;
}

}  // namespace skinsim::sweep::testing
