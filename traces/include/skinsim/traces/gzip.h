// gzip (RFC 1952) files: written by libdeflate as a series of members, one per chunk of
// the writer (the same bytes in give the same bytes out: modification time 0, no file
// name, a fixed level and chunk size); read by zlib. A file of several members is one
// gzip file to every reader (RFC 1952 2.2): pandas reads them by their ".gz" ending
// (`pd.read_csv("adc_samples.csv.gz", comment="#")`), so do zcat, Python's gzip and GTKWave.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace skinsim::traces {

// The libdeflate level every compressed trace is written with (changing it, or the
// library's version, changes the bytes but not the content). Level 1: measured on the
// rectangle's traces, 3x zlib's speed at zlib level 3's size.
inline constexpr int kGzipLevel = 1;

// Compresses chunks into gzip members; one per thread at a time.
class GzipEncoder {
 public:
  explicit GzipEncoder(int level = kGzipLevel);
  GzipEncoder(const GzipEncoder&) = delete;
  GzipEncoder& operator=(const GzipEncoder&) = delete;
  ~GzipEncoder();
  // Appends `bytes` as one gzip member to `out` (nothing for no bytes).
  void add_member(std::string_view bytes, std::string& out);

 private:
  void* compressor_;  // libdeflate_compressor
};

// The whole of `bytes` as one gzip member.
std::string gzip_compress(std::string_view bytes, int level = kGzipLevel);
// True when `bytes` start with the gzip magic (1f 8b).
bool is_gzip(std::string_view bytes);
// The content of a gzip stream (one or more members); InputError naming `origin` on a
// damaged or truncated stream.
std::string gunzip(std::string_view bytes, const std::string& origin);

// A trace file's text: `file` itself, or `file`.gz when only that exists; gzip content is
// inflated. InputError when neither exists (naming `file`) or it cannot be read.
std::string read_trace_text(const std::filesystem::path& file);
// The path of trace `name` in `dir` as written: DIR/name, or DIR/name.gz (the compact
// outputs); nullopt when neither is a regular file.
std::optional<std::filesystem::path> find_trace(const std::filesystem::path& dir,
                                                std::string_view name);
// Reads a trace line by line without holding it whole: `file`, or `file`.gz when only
// that exists; gzip content is inflated, other content read as is.
class TraceLineReader {
 public:
  explicit TraceLineReader(const std::filesystem::path& file);  // InputError: cannot open
  TraceLineReader(const TraceLineReader&) = delete;
  TraceLineReader& operator=(const TraceLineReader&) = delete;
  ~TraceLineReader();
  // The next line without its '\n'; false at the end. InputError on a damaged file.
  bool getline(std::string& line);
  const std::filesystem::path& path() const { return path_; }

 private:
  bool fill();
  std::filesystem::path path_;
  void* gz_ = nullptr;  // gzFile
  std::string buf_;
  std::size_t pos_ = 0;
  bool eof_ = false;
};

// A trace's name without a ".gz" ending ("adc_samples.csv.gz" -> "adc_samples.csv").
std::string_view logical_trace_name(std::string_view name);

}  // namespace skinsim::traces
