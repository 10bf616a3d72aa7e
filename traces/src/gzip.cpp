// gzip members with a fixed header (gzip.h).
#include "skinsim/traces/gzip.h"

#include <libdeflate.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "skinsim/core/error.h"
#include "skinsim/core/input_file.h"
#include "skinsim/traces/atomic_file.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

GzipEncoder::GzipEncoder(int level) : compressor_(libdeflate_alloc_compressor(level)) {
  if (!compressor_) throw std::runtime_error("libdeflate: cannot allocate a compressor");
}

GzipEncoder::~GzipEncoder() {
  libdeflate_free_compressor(static_cast<libdeflate_compressor*>(compressor_));
}

void GzipEncoder::add_member(std::string_view bytes, std::string& out) {
  if (bytes.empty()) return;
  auto* c = static_cast<libdeflate_compressor*>(compressor_);
  const std::size_t used = out.size();
  out.resize(used + libdeflate_gzip_compress_bound(c, bytes.size()));
  const std::size_t n =
      libdeflate_gzip_compress(c, bytes.data(), bytes.size(), out.data() + used, out.size() - used);
  if (n == 0) throw std::runtime_error("libdeflate: gzip output larger than its bound");
  out.resize(used + n);
}

std::string gzip_compress(std::string_view bytes, int level) {
  GzipEncoder e(level);
  std::string out;
  e.add_member(bytes, out);
  return out;
}

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string gunzip(std::string_view bytes, const std::string& origin) {
  std::string out;
  z_stream s{};
  if (inflateInit2(&s, 15 + 16) != Z_OK) throw std::runtime_error("zlib: inflateInit2 failed");
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  s.avail_in = static_cast<uInt>(bytes.size());
  out.reserve(bytes.size() * 6);
  for (;;) {
    if (out.capacity() - out.size() < (1u << 16)) out.reserve(out.capacity() * 2 + (1u << 16));
    const std::size_t used = out.size();
    out.resize(out.capacity());
    s.next_out = reinterpret_cast<Bytef*>(out.data() + used);
    s.avail_out = static_cast<uInt>(out.size() - used);
    const int rc = inflate(&s, Z_NO_FLUSH);
    out.resize(out.size() - s.avail_out);
    if (rc == Z_STREAM_END) {
      if (s.avail_in == 0) break;
      inflateReset(&s);  // a further member follows (what `cat a.gz b.gz` makes)
      continue;
    }
    if (rc != Z_OK || (s.avail_in == 0 && s.avail_out != 0)) {
      inflateEnd(&s);
      throw skinsim::InputError(origin + ": damaged or truncated gzip data (zlib: " +
                                (s.msg ? std::string(s.msg) : std::string("unexpected end")) + ")");
    }
  }
  inflateEnd(&s);
  return out;
}

std::optional<fs::path> find_trace(const fs::path& dir, std::string_view name) {
  std::error_code ec;
  const fs::path plain = dir / std::string(name);
  if (fs::is_regular_file(plain, ec)) return plain;
  const fs::path gz = dir / (std::string(name) + ".gz");
  if (fs::is_regular_file(gz, ec)) return gz;
  return std::nullopt;
}

std::string read_trace_text(const fs::path& file) {
  fs::path p = file;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(p, ec))) {
    const fs::path gz = fs::path(file.string() + ".gz");
    if (fs::is_regular_file(gz, ec)) p = gz;
  }
  std::string bytes = read_file(p);
  if (is_gzip(bytes)) return gunzip(bytes, p.string());
  return bytes;
}

TraceLineReader::TraceLineReader(const fs::path& file) : path_(file) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path_, ec))) {
    const fs::path gz = fs::path(file.string() + ".gz");
    if (fs::is_regular_file(gz, ec)) path_ = gz;
  }
  if (fs::is_directory(path_, ec))
    throw skinsim::InputError("cannot read " + path_.string() + ": it is a folder, not a file");
  if (const std::string why = non_regular_input_message(path_); !why.empty())
    throw skinsim::InputError(why);
  // gzopen reads a file without the gzip magic as it is ("transparent" mode).
  gzFile f = gzopen(path_.c_str(), "rb");
  if (!f) throw skinsim::InputError("cannot open " + path_.string() + ": " + std::strerror(errno));
  gzbuffer(f, 1 << 17);
  gz_ = f;
}

TraceLineReader::~TraceLineReader() {
  if (gz_) gzclose(static_cast<gzFile>(gz_));
}

bool TraceLineReader::fill() {
  if (eof_) return false;
  buf_.erase(0, pos_);
  pos_ = 0;
  const std::size_t used = buf_.size();
  constexpr std::size_t kRead = 1 << 16;
  buf_.resize(used + kRead);
  const int n = gzread(static_cast<gzFile>(gz_), buf_.data() + used, kRead);
  if (n < 0) {
    int code = 0;
    const char* msg = gzerror(static_cast<gzFile>(gz_), &code);
    throw skinsim::InputError(path_.string() + ": damaged or truncated gzip data (zlib: " +
                              std::string(msg ? msg : "read error") + ")");
  }
  buf_.resize(used + static_cast<std::size_t>(n));
  if (n == 0) {
    int code = 0;
    const char* msg = gzerror(static_cast<gzFile>(gz_), &code);
    if (code != Z_OK && code != Z_STREAM_END)
      throw skinsim::InputError(path_.string() + ": damaged or truncated gzip data (zlib: " +
                                std::string(msg ? msg : "read error") + ")");
    eof_ = true;
  }
  return n > 0;
}

bool TraceLineReader::getline(std::string& line) {
  for (;;) {
    const std::size_t nl = buf_.find('\n', pos_);
    if (nl != std::string::npos) {
      line.assign(buf_, pos_, nl - pos_);
      pos_ = nl + 1;
      return true;
    }
    if (!fill()) {
      if (pos_ >= buf_.size()) return false;
      line.assign(buf_, pos_, std::string::npos);  // a last line without '\n'
      pos_ = buf_.size();
      return true;
    }
  }
}

std::string_view logical_trace_name(std::string_view name) {
  constexpr std::string_view kGz = ".gz";
  if (name.size() > kGz.size() && name.substr(name.size() - kGz.size()) == kGz)
    return name.substr(0, name.size() - kGz.size());
  return name;
}

}  // namespace skinsim::traces
