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

void IntSeries::push(std::int64_t v) {
  put_varint(bytes_, delta_ ? v - prev_ : v);
  prev_ = v;
  ++count_;
}

bool IntSeries::Reader::next(std::int64_t& value) {
  const std::string& b = s_.bytes_;
  if (at_ >= b.size()) return false;
  std::uint64_t z = 0;
  for (int shift = 0; at_ < b.size(); shift += 7) {
    const auto c = static_cast<unsigned char>(b[at_++]);
    z |= static_cast<std::uint64_t>(c & 0x7f) << shift;
    if (c < 0x80) break;
  }
  const auto v = static_cast<std::int64_t>((z >> 1) ^ (~(z & 1) + 1));  // zigzag undone
  prev_ = s_.delta_ ? prev_ + v : v;
  value = prev_;
  return true;
}

struct SeriesPack::Deflater {
  z_stream s{};
};

SeriesPack::SeriesPack() : z_(std::make_unique<Deflater>()) {
  if (deflateInit(&z_->s, 1) != Z_OK) throw std::runtime_error("zlib deflateInit failed");
}

SeriesPack::~SeriesPack() { deflateEnd(&z_->s); }

void SeriesPack::append(std::string_view bytes) {
  pending_.append(bytes);
  size_ += bytes.size();
  if (pending_.size() >= (1u << 20)) deflate_pending(false);
}

void SeriesPack::deflate_pending(bool finish) {
  z_stream& z = z_->s;
  z.next_in = reinterpret_cast<Bytef*>(pending_.data());
  z.avail_in = static_cast<uInt>(pending_.size());
  for (;;) {
    const std::size_t used = packed_.size();
    const std::size_t room = deflateBound(&z, z.avail_in) + 256;
    packed_.resize(used + room);
    z.next_out = reinterpret_cast<Bytef*>(packed_.data() + used);
    z.avail_out = static_cast<uInt>(room);
    const int rc = deflate(&z, finish ? Z_FINISH : Z_NO_FLUSH);
    packed_.resize(used + (room - z.avail_out));
    if (rc == Z_STREAM_ERROR) throw std::runtime_error("zlib deflate failed");
    if (finish ? rc == Z_STREAM_END : (z.avail_in == 0 && z.avail_out != 0)) break;
  }
  pending_.clear();
}

void SeriesPack::add(IntSeries&& s) {
  add(static_cast<const IntSeries&>(s));
  s.bytes_ = std::string();
}

void SeriesPack::add(const IntSeries& s) {
  append(s.bytes_);
  series_.push_back({{"name", s.name_},
                     {"kind", "varint"},
                     {"count", s.count_},
                     {"delta", s.delta_},
                     {"scale", s.scale_}});
}

void SeriesPack::add_ints(const std::string& name, const std::vector<std::int64_t>& values,
                          bool delta, double scale) {
  IntSeries s(name, delta, scale);
  for (const std::int64_t v : values) s.push(v);
  add(std::move(s));
}

void SeriesPack::add_reals(const std::string& name, const std::vector<double>& values) {
  static_assert(std::endian::native == std::endian::little, "the page reads little-endian");
  std::string bytes(values.size() * sizeof(double), '\0');
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  append(bytes);
  series_.push_back({{"name", name}, {"kind", "f64"}, {"count", values.size()}});
}

nlohmann::json SeriesPack::finish() {
  deflate_pending(true);
  nlohmann::json j = {
      {"encoding", "zlib-base64"}, {"series", std::move(series_)}, {"bytes", size_}};
  j["data"] = base64(packed_);
  std::string().swap(packed_);
  series_ = nlohmann::json::array();
  return j;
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
