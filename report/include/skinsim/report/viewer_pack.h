// The viewer's number series packed into one compressed blob (docs/viewer.md): integer
// series as zigzag varints (optionally as differences of successive values, times), real
// series as little-endian IEEE doubles, all of them deflated (zlib) and written as base64,
// which the page inflates with the browser's DecompressionStream("deflate").
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace skinsim::report {

// An integer series built value by value (the same bytes as SeriesPack::add_ints of the
// whole vector, without holding it: a 600 s run's VCD has 7 million changes).
class IntSeries {
 public:
  IntSeries(std::string name, bool delta, double scale = 1.0)
      : name_(std::move(name)), delta_(delta), scale_(scale) {}
  void push(std::int64_t v);
  std::size_t count() const { return count_; }
  std::size_t held_bytes() const { return bytes_.capacity(); }
  // Reads the values pushed back, in order (decoded from the packed bytes).
  class Reader {
   public:
    explicit Reader(const IntSeries& s) : s_(s) {}
    bool next(std::int64_t& value);

   private:
    const IntSeries& s_;
    std::size_t at_ = 0;
    std::int64_t prev_ = 0;
  };

 private:
  friend class SeriesPack;
  std::string name_, bytes_;
  bool delta_;
  double scale_;
  std::int64_t prev_ = 0;
  std::size_t count_ = 0;
};

class SeriesPack {
 public:
  SeriesPack();
  SeriesPack(const SeriesPack&) = delete;
  SeriesPack& operator=(const SeriesPack&) = delete;
  ~SeriesPack();
  // A series built by IntSeries (its bytes are freed; the const one is copied).
  void add(IntSeries&& series);
  void add(const IntSeries& series);
  // An integer series; `delta`: stored as differences (time stamps); `scale`: the page
  // multiplies each value by it (1e-9: ns to s).
  void add_ints(const std::string& name, const std::vector<std::int64_t>& values, bool delta,
                double scale = 1.0);
  // A real series, stored exactly (8 bytes a value).
  void add_reals(const std::string& name, const std::vector<double>& values);
  // {"encoding": "zlib-base64", "series": [{name, kind, count, delta, scale}...], "data": ...};
  // the pack is left empty (its bytes are freed as soon as they are deflated).
  nlohmann::json finish();

 private:
  // The series' bytes are deflated as they come (the same stream as deflate_zlib of them
  // all): a 600 s run's 60 MB of series are never held whole.
  void append(std::string_view bytes);
  void deflate_pending(bool finish);
  nlohmann::json series_ = nlohmann::json::array();
  std::string pending_, packed_;
  std::size_t size_ = 0;
  struct Deflater;
  std::unique_ptr<Deflater> z_;
};

// zlib (RFC 1950) compression at level 1 (as small as level 6 on these series within 3 %,
// 4x faster): the same input gives the same bytes.
std::string deflate_zlib(const std::string& bytes);
// Standard base64 with padding (RFC 4648).
std::string base64(const std::string& bytes);

}  // namespace skinsim::report
