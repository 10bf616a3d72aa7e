// VCD writer checked by an independent minimal VCD parser written here (not the library's
// reader): syntax rules of IEEE 1364 §18 as GTKWave needs them, and the value of every
// line at every time against the changes that were fed in.
#include "skinsim/traces/vcd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/background_writer.h"
#include "test_util.h"

namespace tr = skinsim::traces;
using skinsim::SimTime;

namespace {
struct MiniVar {
  int width;
  std::string path;  // dotted scope path + name
};
struct MiniVcd {
  std::map<std::string, MiniVar> vars;  // by identifier code
  std::vector<std::pair<long long, std::map<std::string, unsigned long long>>>
      steps;  // time -> id -> value
  std::string timescale;
};

// Parses whitespace tokens; fails the test on any rule violation.
MiniVcd mini_parse(const std::string& text) {
  MiniVcd out;
  std::istringstream in(text);
  std::vector<std::string> tok;
  for (std::string t; in >> t;) tok.push_back(t);
  std::size_t i = 0;
  std::vector<std::string> scopes;
  bool defs_done = false;
  long long last_time = -1;
  auto until_end = [&] {
    std::vector<std::string> body;
    ++i;
    while (i < tok.size() && tok[i] != "$end") body.push_back(tok[i++]);
    EXPECT_LT(i, tok.size()) << "unterminated section";
    return body;
  };
  for (; i < tok.size(); ++i) {
    const std::string& t = tok[i];
    if (!defs_done) {
      EXPECT_EQ(t[0], '$') << "only $ sections before $enddefinitions, got " << t;
      if (t == "$timescale") {
        for (const auto& b : until_end()) out.timescale += b;
      } else if (t == "$scope") {
        const auto b = until_end();
        EXPECT_EQ(b.size(), 2u);
        EXPECT_EQ(b[0], "module");
        scopes.push_back(b[1]);
      } else if (t == "$upscope") {
        EXPECT_TRUE(until_end().empty());
        EXPECT_FALSE(scopes.empty());
        scopes.pop_back();
      } else if (t == "$var") {
        const auto b = until_end();
        EXPECT_TRUE(b.size() == 4 || b.size() == 5);
        EXPECT_EQ(b[0], "wire");
        const int w = std::stoi(b[1]);
        for (char c : b[2]) EXPECT_TRUE(c >= 33 && c <= 126) << "identifier char " << int(c);
        EXPECT_EQ(out.vars.count(b[2]), 0u) << "duplicate identifier " << b[2];
        if (w > 1) {
          EXPECT_EQ(b.size(), 5u);
          EXPECT_EQ(b[4], "[" + std::to_string(w - 1) + ":0]");
        } else {
          EXPECT_EQ(b.size(), 4u);
        }
        std::string path;
        for (const auto& s : scopes) path += s + ".";
        out.vars[b[2]] = {w, path + b[3]};
      } else if (t == "$enddefinitions") {
        until_end();
        EXPECT_TRUE(scopes.empty()) << "unbalanced $scope";
        defs_done = true;
      } else {
        until_end();  // $version, $date, $comment
      }
      continue;
    }
    if (t[0] == '#') {
      const long long now = std::stoll(t.substr(1));
      EXPECT_GT(now, last_time) << "timestamps must increase";
      last_time = now;
      out.steps.push_back({now, {}});
    } else if (t == "$dumpvars" || t == "$end") {
      EXPECT_FALSE(out.steps.empty()) << "$dumpvars before #0";
    } else {
      EXPECT_FALSE(out.steps.empty()) << "value change before the first timestamp";
      std::string id, bits;
      if (t[0] == 'b') {
        bits = t.substr(1);
        id = tok.at(++i);
      } else {
        bits = t.substr(0, 1);
        id = t.substr(1);
      }
      EXPECT_EQ(out.vars.count(id), 1u) << "undeclared id " << id;
      if (!out.vars.count(id)) continue;
      EXPECT_EQ(static_cast<int>(bits.size()), out.vars[id].width) << "full-width vector values";
      unsigned long long v = 0;
      for (char c : bits) {
        EXPECT_TRUE(c == '0' || c == '1');
        v = v * 2 + static_cast<unsigned long long>(c == '1');
      }
      out.steps.back().second[id] = v;
    }
  }
  EXPECT_TRUE(defs_done);
  return out;
}
}  // namespace

TEST(Vcd, RandomDigitalLinesParseBackWithTheValuesFedIn) {
  const auto dir = tr::testing::scratch_dir();
  struct Line {
    const char* scope;
    const char* name;
    int width;
  };
  const std::vector<Line> lines = {{"senscon", "mux_addr", 4},      {"senscon", "module_select", 3},
                                   {"senscon", "adc_start", 1},     {"senscon.modules", "dout0", 1},
                                   {"senscon.modules", "dout1", 1}, {"", "host_abort", 1}};
  // Reference: value of each line after each time, from the changes fed in.
  std::map<long long, std::vector<unsigned long long>> expected;
  std::vector<unsigned long long> cur(lines.size(), 0);
  cur[0] = 3;  // an initial value
  {
    tr::VcdWriter vcd(dir / "digital.vcd");
    std::vector<tr::VcdSignal> sig;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      sig.push_back(vcd.add_signal(lines[k].scope, lines[k].name, lines[k].width, cur[k]));
    }
    expected[0] = cur;
    skinsim::Rng rng(11, "vcd_test");
    long long t = 0;
    for (int i = 0; i < 3000; ++i) {
      if (rng.next_u64() % 3 == 0) t += 1 + static_cast<long long>(rng.next_u64() % 10000);
      const std::size_t k = rng.next_u64() % lines.size();
      const auto v = rng.next_u64() & ((1ull << lines[k].width) - 1);
      vcd.change(SimTime::ns(t), sig[k], v);
      cur[k] = v;
      expected[t] = cur;
    }
    vcd.finish(SimTime::ns(t + 100));
  }
  const std::string text = tr::read_file(dir / "digital.vcd");
  const MiniVcd m = mini_parse(text);
  EXPECT_EQ(m.timescale, "1ns");
  ASSERT_EQ(m.vars.size(), lines.size());
  std::set<std::string> paths;
  for (const auto& [id, v] : m.vars) paths.insert(v.path);
  EXPECT_TRUE(paths.count("skinsim.senscon.mux_addr"));
  EXPECT_TRUE(paths.count("skinsim.senscon.modules.dout1"));
  EXPECT_TRUE(paths.count("skinsim.host_abort"));
  // Replay the parsed changes and compare with the reference at every reference time.
  std::map<std::string, unsigned long long> now;
  std::map<std::string, std::size_t> index_of;  // id -> line index, by path
  for (const auto& [id, v] : m.vars) {
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const std::string p = std::string("skinsim.") +
                            (*lines[k].scope ? std::string(lines[k].scope) + "." : "") +
                            lines[k].name;
      if (p == v.path) index_of[id] = k;
    }
  }
  ASSERT_EQ(index_of.size(), lines.size());
  ASSERT_FALSE(m.steps.empty());
  EXPECT_EQ(m.steps.front().first, 0);
  EXPECT_EQ(m.steps.front().second.size(), lines.size()) << "$dumpvars lists every line at #0";
  EXPECT_EQ(m.steps.back().first, (--expected.end())->first + 100);
  std::size_t s = 0;
  for (const auto& [t, values] : expected) {
    while (s < m.steps.size() && m.steps[s].first <= t) {
      for (const auto& [id, v] : m.steps[s].second) now[id] = v;
      ++s;
    }
    for (const auto& [id, k] : index_of)
      ASSERT_EQ(now[id], values[k]) << "line " << lines[k].name << " at " << t;
  }
  // No timestamp without a change (except the final end marker), no change to the same value.
  std::map<std::string, unsigned long long> prev;
  for (std::size_t i = 0; i + 1 < m.steps.size(); ++i) {
    EXPECT_FALSE(m.steps[i].second.empty()) << "empty timestamp #" << m.steps[i].first;
    for (const auto& [id, v] : m.steps[i].second) {
      if (i > 0) {
        EXPECT_NE(prev[id], v) << "redundant change";
      }
      prev[id] = v;
    }
  }
}

TEST(Vcd, IdentifierCodesAreUniqueAndPrintable) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < 20000; ++i) {
    const std::string id = tr::VcdWriter::id_code(i);
    for (char c : id) ASSERT_TRUE(c >= 33 && c <= 126);
    ASSERT_TRUE(seen.insert(id).second) << i;
  }
  EXPECT_EQ(tr::VcdWriter::id_code(93).size(), 1u);
  EXPECT_EQ(tr::VcdWriter::id_code(94).size(), 2u);
}

TEST(Vcd, RejectsMisuse) {
  const auto dir = tr::testing::scratch_dir();
  tr::VcdWriter vcd(dir / "x.vcd");
  const auto a = vcd.add_signal("s", "a", 4);
  EXPECT_THROW(vcd.add_signal("s", "a", 1), skinsim::InputError);
  EXPECT_THROW(vcd.add_signal("s", "bad name", 1), skinsim::InputError);
  EXPECT_THROW(vcd.change(SimTime::ns(5), a, 16), skinsim::InputError);  // 5 bits in a 4-bit line
  vcd.change(SimTime::ns(5), a, 15);
  EXPECT_THROW(vcd.add_signal("s", "late", 1), skinsim::InputError);
  EXPECT_THROW(vcd.change(SimTime::ns(4), a, 1), skinsim::InputError);
}

TEST(Vcd, LibraryReaderAgreesWithWriter) {
  const auto dir = tr::testing::scratch_dir();
  {
    tr::VcdWriter vcd(dir / "d.vcd");
    const auto m = vcd.add_signal("senscon", "mux_addr", 4);
    const auto s = vcd.add_signal("senscon", "adc_start", 1);
    vcd.change(SimTime::ns(100), m, 9);
    vcd.change(SimTime::ns(100), s, 1);
    vcd.change(SimTime::ns(150), s, 0);
    vcd.change(SimTime::ns(150), s, 1);  // collapses: last value at a time wins
    vcd.change(SimTime::ns(200), s, 0);
    vcd.finish(SimTime::ns(1000));
  }
  const auto t = tr::read_vcd(dir / "d.vcd");
  ASSERT_EQ(t.vars.size(), 2u);
  using C = std::vector<std::pair<std::int64_t, std::string>>;
  EXPECT_EQ(t.vars.at("skinsim.senscon.mux_addr").changes, (C{{0, "0000"}, {100, "1001"}}));
  EXPECT_EQ(t.vars.at("skinsim.senscon.adc_start").changes, (C{{0, "0"}, {100, "1"}, {200, "0"}}));
  EXPECT_EQ(t.end_time_ns, 1000);
}

TEST(Vcd, ReaderErrorsArePositioned) {
  try {
    tr::parse_vcd(
        "$timescale 1 ns $end\n$scope module a $end\n$var wire 1 ! x $end\n$upscope "
        "$end\n$enddefinitions $end\n#0\n1?\n",
        "d.vcd");
    FAIL();
  } catch (const skinsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.vcd:7:1: unknown identifier '?'"), std::string::npos)
        << e.what();
  }
}

// Real variables: `$var real 64`, values as `r<shortest round trip> <id>`, read back to the
// same doubles by a strtod of the text (independent of the library's number reader).
TEST(Vcd, RealVariablesRoundTripAndRepeatsWriteNothing) {
  const auto dir = tr::testing::scratch_dir();
  skinsim::Rng rng(7, "vcd-real");
  std::vector<std::pair<long long, double>> fed;
  {
    tr::VcdWriter vcd(dir / "r.vcd");
    const auto w = vcd.add_signal("bus", "sel", 8);
    const auto v = vcd.add_real("module0", "analog_out_V", 5.0);
    long long t = 0;
    double last = 5.0;
    for (int k = 0; k < 200; ++k) {
      t += 1 + static_cast<long long>(rng.uniform(0, 1000));
      const double x = k % 7 == 0 ? last : rng.uniform(-1, 5) * std::pow(10.0, rng.uniform(-9, 3));
      vcd.change_real(SimTime::ns(t), v, x);
      vcd.change(SimTime::ns(t), w, static_cast<std::uint64_t>(k % 256));
      if (x != last) fed.emplace_back(t, x);
      last = x;
    }
    EXPECT_THROW(vcd.change(SimTime::ns(t), v, 1), skinsim::InputError);  // a real, not bits
    EXPECT_THROW(vcd.change_real(SimTime::ns(t), w, 1.0), skinsim::InputError);
    EXPECT_THROW(vcd.change_real(SimTime::ns(t), v, NAN), skinsim::InputError);
    vcd.finish(SimTime::ns(t + 10));
  }
  const std::string text = tr::read_file(dir / "r.vcd");
  EXPECT_NE(text.find("$var real 64 \" analog_out_V $end\n"), std::string::npos)
      << text.substr(0, 400);
  std::istringstream in(text.substr(text.find("$enddefinitions")));
  std::vector<std::pair<long long, double>> got;
  long long now = 0;
  for (std::string tok; in >> tok;) {
    if (tok[0] == '#') now = std::stoll(tok.substr(1));
    if (tok[0] != 'r') continue;
    std::string id;
    in >> id;
    EXPECT_EQ(id, "\"");
    if (now > 0) got.emplace_back(now, std::strtod(tok.c_str() + 1, nullptr));
  }
  EXPECT_EQ(got, fed);
  const auto t = tr::read_vcd(dir / "r.vcd");  // the library's reader keeps the text
  EXPECT_TRUE(t.vars.at("skinsim.module0.analog_out_V").real);
  EXPECT_EQ(t.vars.at("skinsim.module0.analog_out_V").changes.size(), fed.size() + 1);
}

// More signals than one word of pending bits (130): changed in a random order, some twice
// or back to their value within an instant; each instant's lines come in declaration
// order, one per signal whose value changed, with its last value (checked against a model
// of the rules kept here), on the caller's thread and through a writer thread alike.
TEST(Vcd, ManySignalsFlushInDeclarationOrder) {
  const auto dir = tr::testing::scratch_dir();
  constexpr std::size_t kSignals = 130;
  skinsim::Rng rng(3, "vcd_many_signals");
  tr::BackgroundWriter writer;
  tr::VcdWriter here(dir / "here.vcd"), there(dir / "there.vcd", "skinsim", {.writer = &writer});
  std::vector<tr::VcdSignal> a, b;
  for (std::size_t i = 0; i < kSignals; ++i) {
    a.push_back(here.add_signal("m", "s" + std::to_string(i), 2));
    b.push_back(there.add_signal("m", "s" + std::to_string(i), 2));
  }
  std::vector<std::uint64_t> value(kSignals, 0);
  std::vector<std::string> expected;  // the value lines after the header, with the stamps
  for (int step = 1; step <= 400; ++step) {
    std::map<std::size_t, std::uint64_t> last;  // this instant's last value per signal
    for (int k = 0; k < 40; ++k) {
      const std::size_t i = rng.next_u64() % kSignals;
      const std::uint64_t v = rng.next_u64() % 4;
      here.change(SimTime::ns(step * 10), a[i], v);
      there.change(SimTime::ns(step * 10), b[i], v);
      last[i] = v;
    }
    std::vector<std::string> lines;
    for (const auto& [i, v] : last) {  // a map: by index = declaration order
      if (v == value[i]) continue;
      value[i] = v;
      lines.push_back(std::string("b") + ((v >> 1) ? '1' : '0') + ((v & 1) ? '1' : '0') + " " +
                      tr::VcdWriter::id_code(i));
    }
    if (!lines.empty()) expected.push_back("#" + std::to_string(step * 10));
    expected.insert(expected.end(), lines.begin(), lines.end());
  }
  here.finish(SimTime::ns(5000));
  there.finish(SimTime::ns(5000));
  expected.push_back("#5000");
  const std::string text = tr::read_file(dir / "here.vcd");
  EXPECT_TRUE(tr::read_file(dir / "there.vcd") == text);
  const std::string head = "$dumpvars\n";
  std::size_t p = text.find(head);
  ASSERT_NE(p, std::string::npos);
  p = text.find("$end\n", p) + 5;  // past the initial values
  std::vector<std::string> got;
  std::istringstream in(text.substr(p));
  for (std::string line; std::getline(in, line);) got.push_back(line);
  EXPECT_EQ(got, expected);
}
