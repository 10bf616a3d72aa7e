// The receiver calibration's disk cache (calibration_cache.h).
#include "skinsim/hardware_models/calibration_cache.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver_fields.h"
#include "skinsim/hardware_models/table_cache.h"
#include "skinsim/numerics/cvode.h"

namespace skinsim::hardware_models {
namespace {

// FNV-1a of the key: the file name.
std::string key_hash(const std::string& s) {
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%llx", h);
  return buf;
}

// A double as exact text (hex float) and back.
std::string exact_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

}  // namespace

std::string calibration_cache_key(const std::string& what, const ReceiverParams& p,
                                  const ModuleParams& m, double input, int code_version) {
  return "receiver-calibration-v" + std::to_string(code_version) + ";" + what + ";circuit-v" +
         std::to_string(envelope::kTablesCodeVersion) + ";SUNDIALS " +
         numerics::sundials_version() + ";input " + exact_text(input) + ";" +
         receiver_params_key(p, m);
}

std::filesystem::path calibration_cache_file(const std::string& key) {
  const std::filesystem::path dir = envelope::table_cache_dir();
  if (dir.empty()) return {};
  return dir / ("receiver_calibration_" + key_hash(key) + ".txt");
}

bool write_calibration_file(const std::filesystem::path& file, const std::string& key,
                            double value) {
  return envelope::write_checksummed_file(file, key, exact_text(value) + "\n");
}

bool read_calibration_file(const std::filesystem::path& file, const std::string& key,
                           double& value) {
  std::string body;
  if (!envelope::read_checksummed_file(file, key, body)) return false;
  // Exactly one hex float and the newline.
  if (body.empty() || body.back() != '\n') return false;
  body.pop_back();
  char* end = nullptr;
  const double v = std::strtod(body.c_str(), &end);
  if (body.empty() || end != body.c_str() + body.size()) return false;
  if (!std::isfinite(v) || !(v > 0.0)) return false;
  value = v;
  return true;
}

double cached_calibration(const std::string& key, const std::function<double()>& compute) {
  const std::filesystem::path file =
      envelope::table_cache_enabled() ? calibration_cache_file(key) : std::filesystem::path();
  double value = 0.0;
  if (!file.empty() && read_calibration_file(file, key, value)) return value;
  value = compute();
  if (!file.empty()) write_calibration_file(file, key, value);
  return value;
}

}  // namespace skinsim::hardware_models
