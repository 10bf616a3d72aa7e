// SHA-256 through OpenSSL's EVP interface.
#include "skinsim/traces/hash.h"

#include <openssl/evp.h>

#include <array>
#include <fstream>
#include <memory>

#include "skinsim/core/error.h"
#include "skinsim/core/input_file.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
struct CtxDeleter {
  void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
};

// Incremental SHA-256; throws std::runtime_error if OpenSSL fails (out of memory).
class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new()) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1) {
      throw std::runtime_error("OpenSSL SHA-256 init failed");
    }
  }
  void update(const void* data, std::size_t n) {
    if (EVP_DigestUpdate(ctx_.get(), data, n) != 1)
      throw std::runtime_error("OpenSSL SHA-256 update failed");
  }
  std::string hex() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int len = 0;
    if (EVP_DigestFinal_ex(ctx_.get(), md.data(), &len) != 1)
      throw std::runtime_error("OpenSSL SHA-256 final failed");
    static constexpr char kHex[] = "0123456789abcdef";
    std::string s;
    for (unsigned int i = 0; i < len; ++i) {
      s += kHex[md[i] >> 4];
      s += kHex[md[i] & 15];
    }
    return s;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, CtxDeleter> ctx_;
};

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Sha256 h;
  h.update(bytes.data(), bytes.size());
  return h.hex();
}

std::string sha256_file(const fs::path& file) {
  if (const std::string why = non_regular_input_message(file); !why.empty())  // a fifo blocks
    throw skinsim::InputError(why);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw skinsim::InputError("cannot read " + file.string());
  Sha256 h;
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

std::string trace_sha256(const fs::path& dir, const std::vector<std::string>& files) {
  std::string listing;
  for (const auto& f : files) listing += sha256_file(dir / f) + "  " + f + "\n";
  return sha256_hex(listing);
}

std::string trace_sha256(const fs::path& dir) { return trace_sha256(dir, trace_files(dir)); }

}  // namespace skinsim::traces
