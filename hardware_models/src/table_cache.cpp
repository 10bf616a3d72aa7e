// The envelope tables' disk cache: folder, key, checksummed file format, --no-cache switch
// (table_cache.h).
#include "skinsim/hardware_models/table_cache.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "skinsim/hardware_models/receiver_fields.h"
#include "skinsim/numerics/cvode.h"

namespace skinsim::hardware_models::envelope {
namespace {

std::atomic<bool> g_enabled{true};

// FNV-1a: the file name of a key and the checksum of a file's contents.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}
std::string hex(std::uint64_t v) {
  std::ostringstream os;
  os << std::hex << v;
  return os.str();
}

constexpr const char* kChecksumTag = "checksum ";
constexpr std::size_t kMaxFileBytes = 1 << 22;  // a table is about 20 kB
constexpr std::size_t kMaxGrid = 1024;

// The table's numbers as text, in the order read_body expects.
std::string body_text(const EnvelopeTables& t) {
  std::ostringstream out;
  out.precision(17);  // round-trips every double
  out << t.lock_threshold_a << " " << t.pulse_grid_a.size() << " " << t.ambient_grid_a.size()
      << "\n";
  for (double v : t.pulse_grid_a) out << v << " ";
  out << "\n";
  for (double v : t.ambient_grid_a) out << v << " ";
  out << "\n";
  for (double v : t.v1_rise_v) out << v << " ";
  out << "\n";
  for (double v : t.v2_rise_v) out << v << " ";
  out << "\n";
  return out.str();
}

bool increasing(const std::vector<double>& x) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) return false;
  return true;
}

// Parses body_text's output; false unless it is exactly a table of a possible shape.
bool read_body(const std::string& body, EnvelopeTables& t) {
  std::istringstream in(body);
  std::size_t np = 0, na = 0;
  if (!(in >> t.lock_threshold_a >> np >> na)) return false;
  if (np < 2 || np > kMaxGrid || na < 1 || na > kMaxGrid) return false;
  t.pulse_grid_a.resize(np);
  t.ambient_grid_a.resize(na);
  t.v1_rise_v.resize(np * na);
  t.v2_rise_v.resize(np * na);
  for (auto* v : {&t.pulse_grid_a, &t.ambient_grid_a, &t.v1_rise_v, &t.v2_rise_v})
    for (double& x : *v)
      if (!(in >> x) || !std::isfinite(x)) return false;
  in >> std::ws;
  return in.eof() && std::isfinite(t.lock_threshold_a) && t.lock_threshold_a > 0.0 &&
         increasing(t.pulse_grid_a) && increasing(t.ambient_grid_a);
}

}  // namespace

std::filesystem::path table_cache_dir(const char* skinsim_cache_dir, const char* xdg_cache_home,
                                      const char* home) {
  if (skinsim_cache_dir) return *skinsim_cache_dir ? skinsim_cache_dir : "";
  if (xdg_cache_home && *xdg_cache_home == '/')
    return std::filesystem::path(xdg_cache_home) / "skinsim";
  if (home && *home) return std::filesystem::path(home) / ".cache" / "skinsim";
  return {};
}

std::filesystem::path table_cache_dir() {
  return table_cache_dir(std::getenv("SKINSIM_CACHE_DIR"), std::getenv("XDG_CACHE_HOME"),
                         std::getenv("HOME"));
}

std::string table_cache_key(const ReceiverParams& p, const ModuleParams& m, int code_version) {
  return "envelope-tables-v" + std::to_string(code_version) + ";SUNDIALS " +
         numerics::sundials_version() + ";" + receiver_params_key(p, m);
}

std::string table_cache_file_name(const std::string& key) {
  return "receiver_envelope_" + hex(fnv1a(key)) + ".txt";
}

bool write_checksummed_file(const std::filesystem::path& file, const std::string& key,
                            const std::string& body) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  const std::string text = key + "\n" + body;
  // One temporary name per process and write: parallel processes and threads may build
  // the same entry.
  static std::atomic<unsigned long> serial{0};
  const auto tmp = file.string() + ".tmp." + std::to_string(::getpid()) + "." +
                   std::to_string(serial.fetch_add(1));
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text << kChecksumTag << hex(fnv1a(text)) << "\n";
    if (!out.flush()) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

bool read_checksummed_file(const std::filesystem::path& file, const std::string& key,
                           std::string& body) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxFileBytes) return false;
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) return false;
  // key line, body, "checksum <hex of key line and body>" line.
  if (text.compare(0, key.size() + 1, key + "\n") != 0) return false;
  const std::size_t tag = text.rfind(std::string("\n") + kChecksumTag);
  if (tag == std::string::npos || tag < key.size()) return false;
  const std::string covered = text.substr(0, tag + 1);
  const std::string stored = text.substr(tag + 1 + std::string(kChecksumTag).size());
  if (stored != hex(fnv1a(covered)) + "\n") return false;
  body = covered.substr(key.size() + 1);
  return true;
}

bool write_table_file(const std::filesystem::path& file, const std::string& key,
                      const EnvelopeTables& t) {
  return write_checksummed_file(file, key, body_text(t));
}

bool read_table_file(const std::filesystem::path& file, const std::string& key, EnvelopeTables& t) {
  std::string body;
  return read_checksummed_file(file, key, body) && read_body(body, t);
}

bool table_cache_enabled() { return g_enabled.load(std::memory_order_relaxed); }

TableCacheScope::TableCacheScope(bool enabled) : saved_(g_enabled.exchange(enabled)) {}
TableCacheScope::~TableCacheScope() { g_enabled.store(saved_); }

}  // namespace skinsim::hardware_models::envelope
