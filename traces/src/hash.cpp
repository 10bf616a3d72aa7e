// SHA-256 through OpenSSL's EVP interface.
#include "skinsim/traces/hash.h"

#include <openssl/evp.h>

#include <array>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "sha256.h"
#include "skinsim/core/error.h"
#include "skinsim/core/input_file.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
}  // namespace

std::string sha256_hex(std::string_view bytes) {
  detail::Sha256 h;
  h.update(bytes.data(), bytes.size());
  return h.hex();
}

std::string sha256_file(const fs::path& file) {
  if (const std::string why = non_regular_input_message(file); !why.empty())  // a fifo blocks
    throw skinsim::InputError(why);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw skinsim::InputError("cannot read " + file.string());
  detail::Sha256 h;
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    h.update(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw skinsim::InputError("error reading " + file.string());
  return h.hex();
}

bool is_trace_file(std::string_view p) {
  if (ends_with(p, ".gz")) p.remove_suffix(3);  // the compact outputs (gzip.h)
  return ends_with(p, ".csv") || ends_with(p, ".events") || ends_with(p, ".vcd");
}

std::vector<std::string> trace_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (auto& f : list_files(dir)) {
    if (is_trace_file(f)) out.push_back(std::move(f));
  }
  return out;
}

namespace {
// The digests noted by note_written_sha256, by file, with what the file was then.
struct Written {
  std::uintmax_t size = 0;
  fs::file_time_type modified;
  std::string hex;
};
std::mutex written_mutex;
std::map<std::string, Written> written;

bool file_now(const fs::path& file, std::uintmax_t& size, fs::file_time_type& modified) {
  std::error_code ec, ec2;
  size = fs::file_size(file, ec);
  modified = fs::last_write_time(file, ec2);
  return !ec && !ec2;
}

// The noted digest of `file` if it is still the file written (the note is used once).
std::optional<std::string> take_written_sha256(const fs::path& file) {
  Written w;
  {
    std::lock_guard lock(written_mutex);
    const auto it = written.find(file.lexically_normal().string());
    if (it == written.end()) return std::nullopt;
    w = std::move(it->second);
    written.erase(it);
  }
  std::uintmax_t size = 0;
  fs::file_time_type modified;
  if (!file_now(file, size, modified) || size != w.size || modified != w.modified)
    return std::nullopt;
  return w.hex;
}
}  // namespace

void note_written_sha256(const fs::path& file, std::string hex) {
  Written w{.hex = std::move(hex)};
  if (!file_now(file, w.size, w.modified)) return;
  std::lock_guard lock(written_mutex);
  written[file.lexically_normal().string()] = std::move(w);
}

std::string trace_sha256(const fs::path& dir, const std::vector<std::string>& files) {
  std::string listing;
  for (const auto& f : files) {
    const auto noted = take_written_sha256(dir / f);  // hashed as it was written
    listing += (noted ? *noted : sha256_file(dir / f)) + "  " + f + "\n";
  }
  return sha256_hex(listing);
}

std::string trace_sha256(const fs::path& dir) { return trace_sha256(dir, trace_files(dir)); }

}  // namespace skinsim::traces
