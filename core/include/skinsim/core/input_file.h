// Input files must be regular files: opening a FIFO for reading blocks until some writer
// comes, and a device can read without end, so readers check the kind before they open.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace skinsim {

// What `path` is when it is not a regular file ("a fifo", "a character device", ...), or ""
// for a regular file, a missing path (the opener reports that) and the process's own
// standard input (`skinsim show-config /dev/stdin < file`: given on purpose, already open).
inline std::string non_regular_input(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return "";
  struct stat in {};
  if (::fstat(STDIN_FILENO, &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino &&
      !S_ISDIR(st.st_mode))
    return "";
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISFIFO(st.st_mode)) return "a fifo";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "a special file";
}

// "cannot read FILE: it is a fifo, not a regular file" for a non-regular input, else "".
inline std::string non_regular_input_message(const std::filesystem::path& path,
                                             const std::string& what = "") {
  const std::string kind = non_regular_input(path);
  if (kind.empty()) return "";
  return "cannot read " + (what.empty() ? std::string() : what + " ") + path.string() + ": it is " +
         kind + ", not a regular file";
}

}  // namespace skinsim
