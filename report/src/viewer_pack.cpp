// Packing of the viewer's series (viewer_pack.h).
#include "skinsim/report/viewer_pack.h"

#include <zlib.h>

#include <bit>
#include <cstring>
#include <stdexcept>

namespace skinsim::report {
namespace {

// Zigzag then LEB128: small magnitudes of either sign take few bytes.
void put_varint(std::string& out, std::int64_t v) {
  std::uint64_t z = (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
  while (z >= 0x80) {
    out.push_back(static_cast<char>((z & 0x7f) | 0x80));
    z >>= 7;
  }
  out.push_back(static_cast<char>(z));
}

}  // namespace

void SeriesPack::add_ints(const std::string& name, const std::vector<std::int64_t>& values,
                          bool delta, double scale) {
  std::int64_t prev = 0;
  for (const std::int64_t v : values) {
    put_varint(bytes_, delta ? v - prev : v);
    prev = v;
  }
  series_.push_back({{"name", name},
                     {"kind", "varint"},
                     {"count", values.size()},
                     {"delta", delta},
                     {"scale", scale}});
}

void SeriesPack::add_reals(const std::string& name, const std::vector<double>& values) {
  static_assert(std::endian::native == std::endian::little, "the page reads little-endian");
  const std::size_t at = bytes_.size();
  bytes_.resize(at + values.size() * sizeof(double));
  if (!values.empty())
    std::memcpy(bytes_.data() + at, values.data(), values.size() * sizeof(double));
  series_.push_back({{"name", name}, {"kind", "f64"}, {"count", values.size()}});
}

nlohmann::json SeriesPack::finish() const {
  return {{"encoding", "zlib-base64"},
          {"series", series_},
          {"bytes", bytes_.size()},
          {"data", base64(deflate_zlib(bytes_))}};
}

std::string deflate_zlib(const std::string& bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string out(size, '\0');
  const int rc =
      compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uLong>(bytes.size()), 1);
  if (rc != Z_OK) throw std::runtime_error("zlib compress2 failed: " + std::to_string(rc));
  out.resize(size);
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto b0 = static_cast<unsigned char>(bytes[i]),
               b1 = static_cast<unsigned char>(bytes[i + 1]),
               b2 = static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[b0 >> 2];
    out += kAlphabet[((b0 & 3) << 4) | (b1 >> 4)];
    out += kAlphabet[((b1 & 15) << 2) | (b2 >> 6)];
    out += kAlphabet[b2 & 63];
  }
  if (i < bytes.size()) {
    const auto b0 = static_cast<unsigned char>(bytes[i]);
    const bool two = i + 1 < bytes.size();
    const auto b1 = two ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    out += kAlphabet[b0 >> 2];
    out += kAlphabet[((b0 & 3) << 4) | (b1 >> 4)];
    out += two ? kAlphabet[(b1 & 15) << 2] : '=';
    out += '=';
  }
  return out;
}

}  // namespace skinsim::report
