// Write-to-temporary-then-rename for single files.
#include "skinsim/traces/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>

#include "sha256.h"
#include "skinsim/core/error.h"
#include "skinsim/core/input_file.h"
#include "skinsim/traces/background_writer.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/hash.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
std::atomic<unsigned long> temp_counter{0};

struct DeferredFolders {
  std::mutex mutex;
  std::set<std::string> folders;  // with a trailing '/'
};
DeferredFolders& deferred() {
  static DeferredFolders d;
  return d;
}

// fsync a path opened read-only (file or folder); best effort for folders.
bool fsync_path(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}
}  // namespace

void defer_sync_under(const fs::path& folder) {
  std::lock_guard lock(deferred().mutex);
  deferred().folders.insert(folder.string() + "/");
}

void end_defer_sync(const fs::path& folder) {
  std::lock_guard lock(deferred().mutex);
  deferred().folders.erase(folder.string() + "/");
}

bool sync_deferred(const fs::path& file) {
  const std::string f = file.string();
  std::lock_guard lock(deferred().mutex);
  for (const auto& d : deferred().folders)
    if (f.compare(0, d.size(), d) == 0) return true;
  return false;
}

fs::path unique_temp_sibling(const fs::path& target) {
  std::string name = target.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++);
  return target.parent_path() / name;
}

void check_output_file(const fs::path& target) {
  const std::string name = target.filename().string();
  if (target.empty() || name.empty() || name == "." || name == "..")
    throw skinsim::InputError("output file '" + target.string() + "' names no file");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw skinsim::InputError("cannot inspect output file " + target.string() + ": " +
                              ec.message());
  if (!fs::exists(st)) {
    const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    if (!fs::is_directory(parent, ec))
      throw skinsim::InputError("output file " + target.string() + ": the folder " +
                                parent.string() + " does not exist");
    return;
  }
  if (fs::is_regular_file(st)) return;
  const char* what = fs::is_directory(st) ? "a folder"
                     : fs::is_symlink(st) ? "a symbolic link"
                     : fs::is_fifo(st)    ? "a fifo"
                     : fs::is_socket(st)  ? "a socket"
                                          : "a device";
  throw skinsim::InputError("output file " + target.string() + " is " + what +
                            ", not a regular file: nothing written (skinsim replaces only "
                            "regular files; name a new or regular file)");
}

AtomicFile::AtomicFile(fs::path target, FileOptions options)
    : target_(std::move(target)), writer_(options.writer) {
  check_output_file(target_);
  if (options.gzip) gzip_ = std::make_unique<GzipEncoder>();
  if (options.hash) sha256_ = std::make_unique<detail::Sha256>();
  temp_ = unique_temp_sibling(target_);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw skinsim::InputError("cannot create " + temp_.string() + ": " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  wait_for_writer();  // its jobs refer to this file
  out_.close();
  std::error_code ec;
  fs::remove(temp_, ec);  // a destructor must not throw; a leftover temp is harmless
}

void AtomicFile::put(const std::string& chunk) {
  if (write_failed_) return;
  try {
    if (gzip_) {
      packed_.clear();
      gzip_->add_member(chunk, packed_);
      out_.write(packed_.data(), static_cast<std::streamsize>(packed_.size()));
      if (sha256_) sha256_->update(packed_.data(), packed_.size());
    } else {
      out_.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      if (sha256_) sha256_->update(chunk.data(), chunk.size());
    }
    if (!out_) write_failed_ = true;
  } catch (...) {  // libdeflate out of memory: commit() reports it
    write_failed_ = true;
  }
}

void AtomicFile::send_chunk() {
  if (!writer_) {
    put(buffer_);
    buffer_.clear();
    return;
  }
  auto chunk = std::make_shared<std::string>(std::move(buffer_));
  buffer_ = std::string();
  buffer_.reserve(kChunkBytes + 4096);
  writer_->post([this, chunk] { put(*chunk); });
}

void AtomicFile::wait_for_writer() {
  if (writer_) writer_->drain();
}

void AtomicFile::commit() {
  send_chunk();
  wait_for_writer();
  if (write_failed_) out_.setstate(std::ios::badbit);
  out_.flush();
  const bool write_ok = static_cast<bool>(out_);
  out_.close();
  std::error_code ec;
  if (!write_ok || out_.fail()) {
    fs::remove(temp_, ec);
    committed_ = true;
    throw skinsim::InputError("cannot write " + target_.string());
  }
  const bool deferred_sync = sync_deferred(target_);  // the folder is flushed as a whole
  if (!deferred_sync && !fsync_path(temp_, O_RDONLY)) {
    fs::remove(temp_, ec);
    committed_ = true;
    throw skinsim::InputError("cannot flush " + temp_.string() + ": " + std::strerror(errno));
  }
  try {
    check_output_file(target_);  // the target may have changed while it was written
  } catch (...) {
    fs::remove(temp_, ec);
    committed_ = true;
    throw;
  }
  fs::rename(temp_, target_, ec);
  committed_ = true;
  if (ec) {
    fs::remove(temp_, ec);
    throw skinsim::InputError("cannot rename onto " + target_.string() + ": " + ec.message());
  }
  if (sha256_) {
    try {
      note_written_sha256(target_, sha256_->hex());
    } catch (...) {  // no note: trace_sha256 reads the file
    }
  }
  if (deferred_sync) return;
  const fs::path parent = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  fsync_path(parent, O_RDONLY | O_DIRECTORY);  // makes the rename durable (best effort)
}

void write_file_atomic(const fs::path& target, std::string_view content) {
  AtomicFile f(target);
  f.write(content);
  f.commit();
}

std::string read_file(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec))  // opens fine on Linux and reads as empty: refuse instead
    throw skinsim::InputError("cannot read " + file.string() + ": it is a folder, not a file");
  if (const std::string why = non_regular_input_message(file); !why.empty())  // a fifo blocks
    throw skinsim::InputError(why);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw skinsim::InputError("cannot read " + file.string() + ": " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw skinsim::InputError("error reading " + file.string());
  return ss.str();
}

}  // namespace skinsim::traces
