// A private work folder of one case (cases run on threads of one process), removed with it.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <string>

namespace skinsim::sweep::detail {

class CaseWorkDir {
 public:
  // fs::temp_directory_path()/skinsim-study-<what>-<pid>-case<index>, made empty.
  CaseWorkDir(const std::string& what, std::size_t index) {
    path_ = std::filesystem::temp_directory_path() /
            ("skinsim-study-" + what + "-" + std::to_string(::getpid()) + "-case" +
             std::to_string(index));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~CaseWorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  CaseWorkDir(const CaseWorkDir&) = delete;
  CaseWorkDir& operator=(const CaseWorkDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace skinsim::sweep::detail
