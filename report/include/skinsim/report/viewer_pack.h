// The viewer's number series packed into one compressed blob (docs/viewer.md): integer
// series as zigzag varints (optionally as differences of successive values, times), real
// series as little-endian IEEE doubles, all of them deflated (zlib) and written as base64,
// which the page inflates with the browser's DecompressionStream("deflate").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace skinsim::report {

class SeriesPack {
 public:
  // An integer series; `delta`: stored as differences (time stamps); `scale`: the page
  // multiplies each value by it (1e-9: ns to s).
  void add_ints(const std::string& name, const std::vector<std::int64_t>& values, bool delta,
                double scale = 1.0);
  // A real series, stored exactly (8 bytes a value).
  void add_reals(const std::string& name, const std::vector<double>& values);
  // {"encoding": "zlib-base64", "series": [{name, kind, count, delta, scale}...], "data": ...}
  nlohmann::json finish() const;

 private:
  nlohmann::json series_ = nlohmann::json::array();
  std::string bytes_;
};

// zlib (RFC 1950) compression at level 1 (as small as level 6 on these series within 3 %,
// 4x faster): the same input gives the same bytes.
std::string deflate_zlib(const std::string& bytes);
// Standard base64 with padding (RFC 4648).
std::string base64(const std::string& bytes);

}  // namespace skinsim::report
