// Staging folder + one rename: a run folder appears complete or not at all, and only over
// a folder skinsim made.
#include "skinsim/traces/output_dir.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <future>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
// Strips trailing separators so "out/" and "out" name the same folder.
fs::path normalise(fs::path p) {
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return fs::path(s);
}

// rename(2) that swaps two existing paths atomically; false if the kernel refuses.
bool exchange_paths(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a;
  (void)b;
  errno = ENOSYS;
  return false;
#endif
}

bool fsync_file(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

// Every file under `dir`, then `dir`, on disk. The files' fsyncs run at once: the file
// system commits them together (one journal commit for all instead of one each; syncfs
// would also wait for every other program's writes).
bool sync_tree(const fs::path& dir) {
  std::vector<fs::path> files, dirs{dir};
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (fs::is_regular_file(st)) files.push_back(it->path());
    if (fs::is_directory(st)) dirs.push_back(it->path());
  }
  if (ec) return false;
  std::vector<std::future<bool>> done;
  for (const auto& f : files)
    done.push_back(std::async(std::launch::async, [&f] { return fsync_file(f, O_RDONLY); }));
  bool ok = true;
  for (auto& d : done) ok = d.get() && ok;
  for (const auto& d : dirs) ok = fsync_file(d, O_RDONLY | O_DIRECTORY) && ok;
  return ok;
}

void sync_folder(const fs::path& dir) {  // best effort
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The first file under `dir` that `rule.command` does not write (its extension is not one
// of rule.legacy_extensions, or it is a link, fifo, device), "" if none. The marker and
// leftovers of an interrupted write (NAME.tmp-...) count as the command's own.
std::string foreign_file(const fs::path& dir, const OutputRule& rule) {
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    if (fs::is_directory(st)) continue;
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    if (!fs::is_regular_file(st)) return rel;
    const std::string name = it->path().filename().string();
    if (rel == kOutputMarker || name.find(".tmp-") != std::string::npos) continue;
    bool known = false;
    for (const auto& ext : rule.legacy_extensions) known = known || ends_with(name, ext);
    if (!known) return rel;
  }
  return ec ? std::string("(unreadable: ") + ec.message() + ")" : "";
}

// A marker-less folder that holds only what rule.command writes (see OutputRule).
bool is_legacy_folder(const fs::path& dir, const OutputRule& rule) {
  if (rule.legacy_required.empty()) return false;
  std::error_code ec;
  for (const auto& name : rule.legacy_required)
    if (!fs::is_regular_file(fs::symlink_status(dir / name, ec))) return false;
  return foreign_file(dir, rule).empty();
}

OutputRule make_rule(std::string command, bool force, std::vector<std::string> required,
                     std::vector<std::string> extensions) {
  OutputRule r;
  r.command = std::move(command);
  r.force = force;
  r.legacy_required = std::move(required);
  r.legacy_extensions = std::move(extensions);
  return r;
}
}  // namespace

OutputRule run_output_rule(bool force) {
  return make_rule("run", force, {"summary.json", "scenario.yaml"},
                   {".csv", ".events", ".vcd", ".csv.gz", ".events.gz", ".vcd.gz", ".yaml", ".json",
                    ".png", ".svg", ".gp", ".dat", ".html", ".gtkw", ".filter", ".fst"});
}
OutputRule timing_output_rule(bool force) {
  return make_rule("timing", force, {"timing.json"},
                   {".json", ".md", ".vcd", ".vcd.gz", ".png", ".svg", ".gp", ".dat", ".gtkw",
                    ".filter", ".fst"});
}
OutputRule cspace_output_rule(bool force) {
  return make_rule("cspace", force, {"cspace.csv"}, {".csv", ".png", ".svg", ".gp", ".dat"});
}
OutputRule response_output_rule(bool force) {
  return make_rule("response", force, {"response.csv", "calibration.json"},
                   {".csv", ".json", ".png", ".gp"});
}
OutputRule receiver_output_rule(bool force) {
  return make_rule("receiver", force, {"receiver.csv", "receiver.params.json"},
                   {".csv", ".json", ".cir", ".out", ".log"});
}
OutputRule study_output_rule(bool force) {
  return make_rule("study", force, {"study.json"},
                   {".json", ".csv", ".yaml", ".md", ".png", ".svg", ".gp", ".dat"});
}
OutputRule worlds_output_rule(bool force) {
  return make_rule("worlds generate", force, {"worlds.csv"}, {".yaml", ".csv"});
}

OutputRule output_rule_of(std::string_view command) {
  if (command == "run") return run_output_rule(false);
  if (command == "timing") return timing_output_rule(false);
  if (command == "cspace") return cspace_output_rule(false);
  if (command == "response") return response_output_rule(false);
  if (command == "study") return study_output_rule(false);
  if (command == "receiver") return receiver_output_rule(false);
  if (command == "worlds generate") return worlds_output_rule(false);
  OutputRule unknown;  // a command of a later version: its files are not known here
  unknown.command = std::string(command);
  return unknown;
}

std::string output_marker_command(const fs::path& dir) {
  std::error_code ec;
  const fs::path marker = dir / kOutputMarker;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return "";
  if (fs::file_size(marker, ec) > 256 || ec) return "";
  std::string text;
  try {
    text = read_file(marker);
  } catch (const skinsim::InputError&) {
    return "";
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::string prefix = "skinsim ";
  if (text.rfind(prefix, 0) != 0 || text.size() == prefix.size() ||
      text.find('\n') != std::string::npos)
    return "";
  return text.substr(prefix.size());
}

void write_output_marker(const fs::path& dir, std::string_view command) {
  write_file_atomic(dir / kOutputMarker, "skinsim " + std::string(command) + "\n");
}

void check_output_dir(const fs::path& dir_in, const OutputRule& rule) {
  const fs::path dir = normalise(dir_in);
  const std::string name = dir.filename().string();
  if (dir.empty() || name.empty() || name == "." || name == "..")
    throw skinsim::InputError("output folder '" + dir_in.string() +
                              "' names no folder of its own: give it a name (not '.', '..' or /)");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw skinsim::InputError("cannot inspect output folder " + dir.string() + ": " + ec.message());
  if (!fs::exists(st)) return;
  if (fs::is_symlink(st))
    throw skinsim::InputError("output folder " + dir.string() +
                              " is a symbolic link: nothing written; give the folder itself or "
                              "another -o");
  if (!fs::is_directory(st))
    throw skinsim::InputError("output folder " + dir.string() +
                              " exists and is not a folder: nothing written; choose another -o");
  const bool empty = fs::is_empty(dir, ec);
  if (ec)
    throw skinsim::InputError("cannot read output folder " + dir.string() + ": " + ec.message());
  if (empty) return;
  const std::string made_by = output_marker_command(dir);
  if (!made_by.empty()) {
    if (made_by != rule.command && !rule.force)
      throw skinsim::InputError("output folder " + dir.string() + " was made by `skinsim " +
                                made_by + "`, not `skinsim " + rule.command +
                                "`: nothing written; use --force to replace it, or another -o");
    // Files put into a skinsim folder afterwards (notes, data) are not replaced either.
    const OutputRule maker = output_rule_of(made_by);
    const std::string stranger = maker.legacy_extensions.empty() ? "" : foreign_file(dir, maker);
    if (stranger.empty()) return;
    throw skinsim::InputError("output folder " + dir.string() + " (made by `skinsim " + made_by +
                              "`) holds " + stranger +
                              ", which skinsim did not write: nothing written or deleted; move it "
                              "out, or choose another -o");
  }
  if (is_legacy_folder(dir, rule)) return;
  throw skinsim::InputError("output folder " + dir.string() +
                            " exists, is not empty and was not made by skinsim (no " +
                            kOutputMarker +
                            " marker): nothing written or deleted; choose another -o (--force "
                            "does not replace folders skinsim did not make)");
}

OutputDir::OutputDir(fs::path final_dir, OutputRule rule)
    : final_(normalise(std::move(final_dir))), rule_(std::move(rule)) {
  if (final_.empty()) throw skinsim::InputError("empty output folder name");
  check_output_dir(final_, rule_);
  std::error_code ec;
  if (!final_.parent_path().empty()) fs::create_directories(final_.parent_path(), ec);
  if (ec) {
    throw skinsim::InputError("cannot create " + final_.parent_path().string() + ": " +
                              ec.message());
  }
  std::string templ = final_.string() + ".tmp-XXXXXX";
  if (::mkdtemp(templ.data()) == nullptr) {
    throw skinsim::InputError("cannot create staging folder " + templ + ": " +
                              std::strerror(errno));
  }
  staging_ = templ;
  defer_sync_under(staging_);  // flushed at commit(), all files at once
  // mkdtemp makes the folder 0700; a published run folder is readable like any other.
  fs::permissions(staging_,
                  fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                      fs::perms::others_read | fs::perms::others_exec,
                  ec);
  try {
    write_output_marker(staging_, rule_.command);
  } catch (...) {
    discard();
    throw;
  }
}

OutputDir::~OutputDir() {
  if (!committed_) discard();
}

void OutputDir::discard() {
  if (staging_.empty()) return;
  end_defer_sync(staging_);
  std::error_code ec;
  fs::remove_all(staging_, ec);  // nothing to do about a failure here; DIR is untouched
  staging_.clear();
}

fs::path OutputDir::path(std::string_view relative) const {
  if (committed_ || staging_.empty()) {
    throw skinsim::InputError("output folder " + final_.string() + " is already closed");
  }
  const fs::path rel(relative);
  if (rel.is_absolute() || rel.empty()) {
    throw skinsim::InputError("output file name must be relative: " + std::string(relative));
  }
  fs::path p = staging_ / rel;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec)
    throw skinsim::InputError("cannot create " + p.parent_path().string() + ": " + ec.message());
  return p;
}

void OutputDir::write(std::string_view relative, std::string_view content) const {
  write_file_atomic(path(relative), content);
}

void OutputDir::commit() {
  if (committed_) return;
  if (staging_.empty())
    throw skinsim::InputError("output folder " + final_.string() + " was discarded");
  try {
    check_output_dir(final_, rule_);  // DIR may have changed while the command ran
  } catch (...) {
    discard();
    throw;
  }
  // Every file on disk before the folder appears (the files skipped their own fsyncs).
  end_defer_sync(staging_);
  if (!sync_tree(staging_)) {
    const std::string why = std::strerror(errno);
    discard();
    throw skinsim::InputError("cannot flush " + final_.string() + " to disk: " + why);
  }
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(final_, ec))) {
    fs::rename(staging_, final_, ec);
    if (ec) {
      discard();
      throw skinsim::InputError("cannot publish " + final_.string() + ": " + ec.message());
    }
  } else if (exchange_paths(staging_, final_)) {
    fs::remove_all(staging_, ec);  // staging_ now holds the previous contents of DIR
  } else {
    // No RENAME_EXCHANGE (old kernel or file system): move the old folder aside first.
    const fs::path old = unique_temp_sibling(final_.string() + ".old");
    fs::rename(final_, old, ec);
    if (!ec) fs::rename(staging_, final_, ec);
    if (ec) {
      std::error_code ignore;
      if (!fs::exists(final_) && fs::exists(old)) fs::rename(old, final_, ignore);
      discard();
      throw skinsim::InputError("cannot publish " + final_.string() + ": " + ec.message());
    }
    fs::remove_all(old, ec);
  }
  committed_ = true;
  staging_.clear();
  sync_folder(final_.parent_path().empty() ? fs::path(".") : final_.parent_path());  // the rename
}

std::vector<std::string> list_files(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::string rel = fs::relative(entry.path(), dir).generic_string();
    if (rel != kOutputMarker) files.push_back(std::move(rel));
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace skinsim::traces
