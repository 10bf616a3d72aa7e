// Atomic output. A file is written to a temporary name in its own folder, flushed to disk
// and renamed into place, so a reader sees either the old file or the complete new one,
// never a partial one. OutputDir (output_dir.h) does the same for a whole run folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>

namespace skinsim::traces {

class BackgroundWriter;
class GzipEncoder;
namespace detail {
class Sha256;
}

struct FileOptions {
  bool gzip = false;                   // the bytes go out as one gzip member (gzip.h)
  BackgroundWriter* writer = nullptr;  // compressed and written on that thread; null: here
  bool hash = false;  // the bytes' SHA-256 made as they are written, noted at the commit
                      // for trace_sha256 (hash.h: note_written_sha256)
};

// A file being written under a temporary name next to `target`. commit() makes it appear
// as `target`; destroying it without commit() removes the temporary and leaves `target`
// as it was.
class AtomicFile {
 public:
  // Opens `target`.tmp-<unique> for writing; throws skinsim::InputError if it cannot or if
  // `target` is not a regular file (check_output_file).
  explicit AtomicFile(std::filesystem::path target, FileOptions options = {});
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  // Appends raw bytes (buffered; whole chunks go to the writer thread when there is one).
  void write(std::string_view bytes) {
    buffer_.append(bytes);
    if (buffer_.size() >= kChunkBytes) send_chunk();
  }
  // write() from a job on the writer thread: the same chunks, each compressed and written
  // there at once. The caller drains the writer before commit() (which reads the buffer).
  void write_on_writer(std::string_view bytes) {
    buffer_.append(bytes);
    if (buffer_.size() >= kChunkBytes) {
      put(buffer_);
      buffer_.clear();
    }
  }
  // A writer-thread job that could not make its bytes: commit() fails.
  void set_write_failed() { write_failed_ = true; }
  // Flushes, fsyncs and renames onto the target; throws skinsim::InputError on any I/O
  // failure (the temporary is then removed). With a writer thread, waits for its jobs.
  void commit();
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  static constexpr std::size_t kChunkBytes = 1 << 18;
  void send_chunk();
  void put(const std::string& chunk);  // on the writer thread, or here
  void wait_for_writer();

  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  std::string buffer_;
  std::unique_ptr<GzipEncoder> gzip_;
  std::unique_ptr<detail::Sha256> sha256_;  // FileOptions::hash: of the bytes put
  std::string packed_;                      // gzip output of one chunk (writer side)
  BackgroundWriter* writer_ = nullptr;
  bool write_failed_ = false;  // set by put(); read after wait_for_writer()
  bool committed_ = false;
};

// Files under `folder` (an OutputDir's staging folder) skip their own fsyncs: the folder's
// files are flushed together before it is published (output_dir.h). A file of a
// folder not registered so is flushed at its commit, as before.
void defer_sync_under(const std::filesystem::path& folder);
void end_defer_sync(const std::filesystem::path& folder);
bool sync_deferred(const std::filesystem::path& file);

// Throws skinsim::InputError unless `target` may be replaced by a new file: it does not
// exist yet, or it is a regular file. A folder, a symbolic link, a device, a fifo or a
// socket is refused (the rename would replace the node itself, not write into it).
void check_output_file(const std::filesystem::path& target);

// Writes `content` to `target` atomically (AtomicFile + commit).
void write_file_atomic(const std::filesystem::path& target, std::string_view content);

// Reads a whole file as bytes; throws skinsim::InputError if it cannot be read or is a
// folder.
std::string read_file(const std::filesystem::path& file);

// A name unique within this process and across processes: "<stem>.tmp-<pid>-<n>".
std::filesystem::path unique_temp_sibling(const std::filesystem::path& target);

}  // namespace skinsim::traces
