// The run viewer's C++ side (issue 19): the packing the page decodes (checked with an
// independent decoder and zlib's own inflate), the streaming trace readers (against the
// traces library's strict readers), the page's data block (no early </script>) and the
// data of the paper's rectangle golden run. The page itself is tested in Chromium
// (tests/apps/viewer_check.sh).
#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "skinsim/core/error.h"
#include "skinsim/report/traced_series.h"
#include "skinsim/report/viewer_data.h"
#include "skinsim/report/viewer_pack.h"
#include "skinsim/report/viewer_page.h"
#include "skinsim/report/viewer_read.h"
#include "skinsim/scenario/load.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/signal_trace.h"
#include "skinsim/traces/vcd.h"

namespace skinsim::report {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SKINSIM_BINARY_DIR) / "apps_test_scratch" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string inflate(const std::string& z) {
  z_stream s{};
  EXPECT_EQ(inflateInit(&s), Z_OK);
  std::string out;
  char buf[1 << 16];
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(z.data()));
  s.avail_in = static_cast<uInt>(z.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    s.next_out = reinterpret_cast<Bytef*>(buf);
    s.avail_out = sizeof buf;
    rc = inflate(&s, Z_NO_FLUSH);
    out.append(buf, sizeof buf - s.avail_out);
  }
  EXPECT_EQ(rc, Z_STREAM_END);
  inflateEnd(&s);
  return out;
}

std::string unbase64(const std::string& text) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  unsigned bits = 0;
  int n = 0;
  for (const char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<unsigned>(val(c));
    n += 6;
    if (n >= 8) {
      n -= 8;
      out.push_back(static_cast<char>((bits >> n) & 0xff));
    }
  }
  return out;
}

// The page's decoding (viewer.js unpack), written again: zigzag LEB128, deltas summed.
std::vector<std::int64_t> decode_varints(const std::string& bytes, std::size_t& pos,
                                         std::size_t count, bool delta) {
  std::vector<std::int64_t> out;
  std::int64_t prev = 0;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t z = 0;
    int shift = 0;
    unsigned char b = 0;
    do {
      b = static_cast<unsigned char>(bytes.at(pos++));
      z |= std::uint64_t(b & 0x7f) << shift;
      shift += 7;
    } while (b & 0x80);
    const std::int64_t v =
        (z & 1) ? -static_cast<std::int64_t>((z + 1) / 2) : static_cast<std::int64_t>(z / 2);
    prev = delta ? prev + v : v;
    out.push_back(prev);
  }
  return out;
}

TEST(ViewerPack, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(ViewerPack, SeriesComeBackExactlyThroughZlibAndBase64) {
  std::mt19937_64 rng(19);
  std::vector<std::int64_t> times, values;
  std::int64_t t = 0;
  for (int i = 0; i < 5000; ++i) {
    t += static_cast<std::int64_t>(rng() % 3'000'000'000ull);  // up to 3 s apart, in ns
    times.push_back(t);
    values.push_back(static_cast<std::int64_t>(rng() % 2001) - 1000);
  }
  // The ends of what the page reads exactly (|v| < 2^53) and both signs.
  values.insert(values.end(), {0, -1, 1, (1ll << 53) - 1, -(1ll << 53) + 1});
  std::vector<double> reals{0.1, -0.0, 1e-300, std::numeric_limits<double>::infinity(), 3.25};
  SeriesPack pack;
  pack.add_ints("t", times, true, 1e-9);
  pack.add_ints("v", values, false);
  pack.add_reals("r", reals);
  pack.add_ints("dv", values, true);
  const json j = pack.finish();
  ASSERT_EQ(j["encoding"], "zlib-base64");
  const std::string bytes = inflate(unbase64(j["data"]));
  ASSERT_EQ(bytes.size(), j["bytes"].get<std::size_t>());
  std::size_t pos = 0;
  const auto& s = j["series"];
  EXPECT_EQ(s[0]["scale"], 1e-9);
  EXPECT_EQ(decode_varints(bytes, pos, s[0]["count"], true), times);
  EXPECT_EQ(decode_varints(bytes, pos, s[1]["count"], false), values);
  ASSERT_EQ(s[2]["kind"], "f64");
  for (const double r : reals) {
    double got = 0;
    std::memcpy(&got, bytes.data() + pos, 8);
    pos += 8;
    EXPECT_EQ(std::signbit(got), std::signbit(r));
    EXPECT_EQ(got, r);
  }
  EXPECT_EQ(decode_varints(bytes, pos, s[3]["count"], true), values);
  EXPECT_EQ(pos, bytes.size());
}

// IntSeries::Reader (the plots' pass over the run's own samples) against the values pushed
// and the page's decoder.
TEST(ViewerPack, IntSeriesReadsBackWhatWasPushed) {
  std::mt19937_64 rng(23);
  std::vector<std::int64_t> values{0, -1, 1, (1ll << 62), -(1ll << 62)};
  for (int i = 0; i < 3000; ++i) values.push_back(static_cast<std::int64_t>(rng() >> (rng() % 64)));
  for (const bool delta : {false, true}) {
    IntSeries s("x", delta);
    for (const auto v : values) s.push(v);
    std::vector<std::int64_t> back;
    IntSeries::Reader r(s);
    for (std::int64_t v = 0; r.next(v);) back.push_back(v);
    EXPECT_EQ(back, values);
    EXPECT_EQ(s.count(), values.size());
  }
}

// The run's own samples: the same series as pack_samples of the file, and a value the file
// cannot give back (NaN) or a pair out of range hands the readers back to the files.
TEST(TracedSeries, SamplesPackAsTheFileWouldAndOddValuesDeferToIt) {
  const fs::path root(SKINSIM_SOURCE_DIR);
  const scenario::Scenario s =
      scenario::load_scenario_or_throw(root / "scenarios/paper/rectangle.yaml", {});
  TracedSeries tap(s);
  tap.adc_sample(1000, 0, 3, 17, 1.234567891, true);
  tap.adc_sample(2000, 4, 15, 255, -0.0, false);
  EXPECT_TRUE(tap.adc_exact());
  EXPECT_TRUE(tap.lit_pairs_exact());
  std::vector<std::array<std::int64_t, 4>> seen;
  tap.for_each_sample([&](std::int64_t t, int m, int p, int on) { seen.push_back({t, m, p, on}); });
  EXPECT_EQ(seen, (std::vector<std::array<std::int64_t, 4>>{{1000, 0, 3, 1}, {2000, 4, 15, 0}}));
  SeriesPack pack;
  tap.add_samples(pack);
  const json j = pack.finish();
  const std::string bytes = inflate(unbase64(j["data"]));
  std::size_t pos = 0;
  const auto& series = j["series"];
  ASSERT_EQ(series.size(), 5u);
  EXPECT_EQ(series[3]["name"], "adc.v");
  std::vector<std::vector<std::int64_t>> got;
  for (const auto& x : series) got.push_back(decode_varints(bytes, pos, x["count"], x["delta"]));
  const int ppm = s.hardware.layout.pairs_per_module;
  EXPECT_EQ(got[1], (std::vector<std::int64_t>{3, 4 * ppm + 15}));
  EXPECT_EQ(got[3], (std::vector<std::int64_t>{1234568, 0}));  // llround(V * 1e6)
  tap.adc_sample(3000, 1, 16, 0, 0.5, true);                   // pair beyond the module's
  EXPECT_FALSE(tap.lit_pairs_exact());
  EXPECT_TRUE(tap.adc_exact());
  tap.adc_sample(4000, 1, 2, 0, std::nan(""), true);
  EXPECT_FALSE(tap.adc_exact());
}

TEST(ViewerRead, ColumnsAgreeWithTheTracesLibrary) {
  const fs::path file = fs::path(SKINSIM_SOURCE_DIR) / "traces/golden/rectangle/signals.csv";
  const auto cols = read_columns(file, {{"time_ns"}, {"cmd2_count"}, {"theta1_rad", 1e6}});
  const traces::SignalTrace t = traces::read_signal_trace(file);
  const auto& ref_t = t.columns[static_cast<std::size_t>(t.find("time_ns"))];
  const auto& ref_c = t.columns[static_cast<std::size_t>(t.find("cmd2_count"))];
  const auto& ref_q = t.columns[static_cast<std::size_t>(t.find("theta1_rad"))];
  ASSERT_EQ(cols[0].size(), t.rows());
  ASSERT_GT(t.rows(), 100u);
  for (std::size_t i = 0; i < t.rows(); ++i) {
    EXPECT_EQ(cols[0][i], ref_t.ints[i]);
    EXPECT_EQ(cols[1][i], ref_c.ints[i]);
    EXPECT_EQ(cols[2][i], std::llround(ref_q.reals[i] * 1e6));
  }
  EXPECT_THROW(read_columns(file, {{"no_such_column"}}), InputError);
  const fs::path bad = scratch() / "bad.csv";
  traces::write_file_atomic(bad, "time_ns,x\n0,1\n1,oops\n");
  try {
    read_columns(bad, {{"x"}});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3:3:"), std::string::npos) << e.what();
  }
}

// A long run's series go over the tap's budget: it lets go of them (exact no longer, so
// the readers take the files) and holds nothing more, whatever comes after.
TEST(TracedSeries, OverItsBudgetTheTapDefersToTheFiles) {
  const fs::path root(SKINSIM_SOURCE_DIR);
  const scenario::Scenario s =
      scenario::load_scenario_or_throw(root / "scenarios/paper/rectangle.yaml", {});
  TracedSeries tap(s);
  tap.vcd_variable("senscon.select", 8, false);
  std::mt19937_64 rng(7);
  std::int64_t t = 0;
  std::size_t n = 0;
  while (!tap.over_budget() && n < 40'000'000) {
    t += 1 + static_cast<std::int64_t>(rng() % 2'000'000);  // wide steps: several bytes each
    tap.adc_sample(t, static_cast<int>(n % 5), static_cast<int>(n % 16),
                   static_cast<std::int64_t>(rng() % 256), 1e-3 * static_cast<double>(rng() % 5000),
                   n % 3 == 0);
    tap.vcd_value(0, t, rng() % 256);
    ++n;
  }
  ASSERT_TRUE(tap.over_budget()) << n << " records";
  EXPECT_FALSE(tap.adc_exact());
  EXPECT_FALSE(tap.vcd_exact());
  EXPECT_FALSE(tap.lit_pairs_exact());
  tap.adc_sample(t + 1, 0, 0, 1, 1.0, true);  // ignored from now on
  std::size_t seen = 0;
  tap.for_each_sample([&](std::int64_t, int, int, int) { ++seen; });
  EXPECT_EQ(seen, 0u);
}

TEST(ViewerRead, VcdLinesAgreeWithTheTracesLibrary) {
  const fs::path dir = scratch(), file = dir / "d.vcd";
  std::mt19937_64 rng(7);
  {
    traces::VcdWriter w(file);
    const auto a = w.add_signal("senscon", "mux_addr", 4);
    const auto b = w.add_signal("modules", "digital_out0", 1);
    const auto c = w.add_signal("senscon", "adc_busy", 1);
    std::int64_t t = 0;
    for (int i = 0; i < 3000; ++i) {
      t += 1 + static_cast<std::int64_t>(rng() % 50000);
      w.change(SimTime::ns(t), a, rng() % 16);
      if (rng() % 3 == 0) w.change(SimTime::ns(t), b, rng() % 2);
      w.change(SimTime::ns(t), c, i % 2);
    }
    w.finish(SimTime::ns(t + 10));
  }
  const auto mine = read_vcd_lines(file);
  const traces::VcdTrace ref = traces::read_vcd(file);
  ASSERT_EQ(mine.size(), ref.vars.size());
  for (const auto& v : mine) {
    const auto it = ref.vars.find("skinsim." + v.name);
    ASSERT_NE(it, ref.vars.end()) << v.name;
    EXPECT_EQ(v.width, it->second.width);
    ASSERT_EQ(v.times_ns.size(), it->second.changes.size()) << v.name;
    for (std::size_t k = 0; k < v.times_ns.size(); ++k) {
      EXPECT_EQ(v.times_ns[k], it->second.changes[k].first);
      EXPECT_EQ(v.values[k], std::stoll(it->second.changes[k].second, nullptr, 2));
    }
  }
  EXPECT_EQ(mine[0].name, "senscon.mux_addr");
  traces::write_file_atomic(dir / "x.vcd", "$enddefinitions $end\n#0\n1?\n");
  EXPECT_THROW(read_vcd_lines(dir / "x.vcd"), InputError);  // an identifier never declared
}

// The data block holds any scenario text without ending the script early, and parses back.
TEST(ViewerPage, DataBlockCannotEndTheScriptEarly) {
  const json data = {{"scenario", "a</script><script>alert(1)</script><!--"}, {"n", 1.5}};
  const std::string page = viewer_html(data);
  const std::string open = "<script type=\"application/json\" id=\"skinsim-data\">";
  const auto at = page.find(open);
  ASSERT_NE(at, std::string::npos);
  const auto end = page.find("</script>", at);
  const std::string block = page.substr(at + open.size(), end - at - open.size());
  EXPECT_EQ(block.find('<'), std::string::npos);
  EXPECT_EQ(json::parse(block), data);
  EXPECT_EQ(page.find("/*@SKINSIM"), std::string::npos);  // both markers filled
  EXPECT_NE(page.find("window.skinsimViewer"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);  // nothing loaded from elsewhere
}

// The rectangle golden folder (no ADC samples, no VCD kept): every recorder row is in the
// page, the joint angles bit for bit, and the map marks the obstacle's cells.
TEST(ViewerData, GoldenRectangleRun) {
  const fs::path root(SKINSIM_SOURCE_DIR);
  const scenario::Scenario s =
      scenario::load_scenario_or_throw(root / "scenarios/paper/rectangle.yaml", {});
  const json d = viewer_data(s, root / "traces/golden/rectangle");
  EXPECT_EQ(d["format_version"], 1);
  EXPECT_EQ(d["scenario"], "rectangle");
  EXPECT_FALSE(d["has_adc"].get<bool>());
  EXPECT_EQ(d["skin"]["sites"].size(), 80u);
  EXPECT_EQ(d["summary"]["result"], "reached");
  EXPECT_FALSE(d["summary"].contains("wall_time_s"));  // the page is the same every run
  const traces::SignalTrace sig =
      traces::read_signal_trace(root / "traces/golden/rectangle/signals.csv");
  const std::string bytes = inflate(unbase64(d["pack"]["data"]));
  std::size_t pos = 0;
  bool checked = false;
  for (const auto& series : d["pack"]["series"]) {
    const std::size_t n = series["count"];
    if (series["kind"] == "f64") {
      if (series["name"] == "sig.theta2") {
        const auto& ref = sig.columns[static_cast<std::size_t>(sig.find("theta2_rad"))].reals;
        ASSERT_EQ(n, ref.size());
        for (std::size_t i = 0; i < n; ++i) {
          double v = 0;
          std::memcpy(&v, bytes.data() + pos + 8 * i, 8);
          ASSERT_EQ(v, ref[i]) << i;
        }
        checked = true;
      }
      pos += 8 * n;
    } else {
      decode_varints(bytes, pos, n, series["delta"]);
    }
  }
  EXPECT_TRUE(checked);
  EXPECT_EQ(pos, bytes.size());
  const auto& c = d["cspace"];
  const std::string bits = inflate(unbase64(c["collides"]));
  std::size_t set = 0;
  for (const char b : bits)
    set += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned char>(b)));
  const std::size_t cells = c["n1"].get<std::size_t>() * c["n2"].get<std::size_t>();
  EXPECT_EQ(bits.size(), (cells + 7) / 8);
  EXPECT_GT(set, 500u);  // the box's C-space image
  EXPECT_LT(set, cells / 2);
}

}  // namespace
}  // namespace skinsim::report
