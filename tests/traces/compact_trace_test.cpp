// The compact traces (gzip.h, event trace v2): what is written compressed, on a writer
// thread, reads back as the very records of the plain files; the bytes are fixed; the diff
// compares a compressed trace with a plain one and finds a one-field change where it is.
#include <gtest/gtest.h>

#include <zlib.h>

#include <map>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/background_writer.h"
#include "skinsim/traces/diff.h"
#include "skinsim/traces/event_trace.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/signal_trace.h"
#include "skinsim/traces/vcd.h"
#include "test_util.h"

namespace tr = skinsim::traces;
namespace fs = std::filesystem;

namespace {

// Events as the co-simulation makes them (names carrying their owner) and others (names
// without it, names that only look prefixed), with and without payloads.
std::vector<tr::EventRecord> random_events(std::uint64_t seed, int n) {
  skinsim::Rng rng(seed, "compact_trace_test");
  const std::pair<const char*, const char*> kinds[] = {
      {"senscon", "senscon.adc_start"}, {"senscon", "senscon.shm_commit"},
      {"planner", "planner.step"},      {"planner", "step"},
      {"servo", "servo.inner_tick"},    {"host", "hostile.watchdog"},
      {"faults", "fault.open"},         {"a", "a.b.c"}};
  std::vector<tr::EventRecord> out;
  std::int64_t t = 0;
  std::uint64_t seq = 5;
  for (int i = 0; i < n; ++i) {
    t += static_cast<std::int64_t>(rng.next_u64() % 3 == 0 ? 0 : rng.next_u64() % 200000);
    seq = rng.next_u64() % 4 == 0 ? seq - rng.next_u64() % 5 : seq + rng.next_u64() % 9;
    const auto& k = kinds[rng.next_u64() % 8];
    tr::EventRecord e{.time_ns = t,
                      .priority = static_cast<int>(rng.next_u64() % 40) - 5,
                      .owner = k.first,
                      .name = k.second,
                      .sequence = seq,
                      .scheduled_at_ns = t - static_cast<std::int64_t>(rng.next_u64() % 2000000)};
    if (i % 5 == 0) e.add("fault", "led_dead").add("module", static_cast<int>(i % 5));
    if (i % 11 == 0) e.add("q_rad", rng.uniform(-1, 1));
    out.push_back(std::move(e));
  }
  return out;
}

std::string gunzip_file(const fs::path& p) { return tr::gunzip(tr::read_file(p), p.string()); }

void write_events(const fs::path& file, const std::vector<tr::EventRecord>& ev,
                  tr::EventTraceOptions o) {
  tr::EventTraceWriter w(file, o);
  for (const auto& e : ev) w.on_event(e);
  w.finish();
}

}  // namespace

TEST(Gzip, RoundTripAndFixedHeader) {
  skinsim::Rng rng(11, "gzip");
  std::string text;
  for (int i = 0; i < 200000; ++i)
    text += tr::format_int(static_cast<std::int64_t>(rng.next_u64() % 1000)) + ",";
  const std::string z = tr::gzip_compress(text);
  ASSERT_TRUE(tr::is_gzip(z));
  EXPECT_LT(z.size(), text.size() / 2);
  EXPECT_EQ(tr::gunzip(z, "x"), text);
  // Modification time (bytes 4-7) zero: no clock in the file.
  EXPECT_EQ(z.substr(4, 4), std::string(4, '\0'));
  EXPECT_EQ(tr::gzip_compress(text), z);
  // Concatenated members are one stream (what the writer makes, chunk by chunk).
  EXPECT_EQ(tr::gunzip(z + tr::gzip_compress("tail\n"), "x"), text + "tail\n");
  // And zlib's own gzip reader, as zcat and pandas' gzip module do, agrees.
  const auto dir = tr::testing::scratch_dir();
  tr::write_file_atomic(dir / "a.gz", z + tr::gzip_compress("tail\n"));
  gzFile f = gzopen((dir / "a.gz").c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::string back(text.size() + 100, '\0');
  const int n = gzread(f, back.data(), static_cast<unsigned>(back.size()));
  gzclose(f);
  back.resize(static_cast<std::size_t>(n));
  EXPECT_EQ(back, text + "tail\n");
}

TEST(Gzip, DamagedDataIsAnInputErrorNamingTheFile) {
  std::string z = tr::gzip_compress(std::string(100000, 'a') + "b");
  const auto dir = tr::testing::scratch_dir();
  tr::write_file_atomic(dir / "t.csv.gz", z.substr(0, z.size() / 2));
  try {
    tr::read_trace_text(dir / "t.csv.gz");
    FAIL() << "no error";
  } catch (const skinsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv.gz"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      {
        tr::TraceLineReader r(dir / "t.csv.gz");
        std::string line;
        while (r.getline(line)) {
        }
      },
      skinsim::InputError);
}

TEST(CompactTrace, EventsV2GzipReadBackAsTheV1Records) {
  const auto dir = tr::testing::scratch_dir();
  const auto events = random_events(7, 30000);
  write_events(dir / "full.events", events, {});
  tr::BackgroundWriter writer;
  write_events(dir / "compact.events.gz", events,
               {.compact = true, .file = {.gzip = true, .writer = &writer}});
  const auto full = tr::read_event_trace(dir / "full.events");
  const auto compact = tr::read_event_trace(dir / "compact.events.gz");
  ASSERT_EQ(full.size(), events.size());
  EXPECT_TRUE(full == events);
  EXPECT_TRUE(compact == events);
  // Smaller before compression too, and far smaller after.
  const std::string v2 = gunzip_file(dir / "compact.events.gz");
  EXPECT_EQ(v2.rfind("# skinsim event trace v2\n", 0), 0u);
  EXPECT_LT(v2.size(), fs::file_size(dir / "full.events"));
  EXPECT_LT(fs::file_size(dir / "compact.events.gz"), fs::file_size(dir / "full.events") / 3);
  // A name beginning with '.' has no compact form: refused, not misread.
  tr::EventTraceWriter w(dir / "dot.events", {.compact = true});
  EXPECT_THROW(w.on_event(tr::EventRecord{.owner = "a", .name = ".x"}), skinsim::InputError);
}

TEST(CompactTrace, EventsV2ErrorsArePositioned) {
  const std::string text =
      "# skinsim event trace v2\n# dt_ns priority owner name dsequence dscheduled_ns\n"
      "5 1 a .b 3 0\n-4 1 a .b 1 0\n";
  try {
    tr::parse_event_trace(text, "e.events");
    FAIL() << "no error";
  } catch (const skinsim::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("e.events:4:1:", 0), 0u) << e.what();
  }
  const auto ok = tr::parse_event_trace(
      "# skinsim event trace v2\n5 1 a .b 3 -2\n0 2 a c -1 1 k=v\n", "e.events");
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_EQ(ok[0], (tr::EventRecord{5, 1, "a", "a.b", 3, -2, {}}));
  EXPECT_EQ(ok[1], (tr::EventRecord{5, 2, "a", "c", 2, 6, {{"k", "v"}}}));
}

TEST(CompactTrace, SignalsAndVcdGzipHoldThePlainBytes) {
  const auto dir = tr::testing::scratch_dir();
  skinsim::Rng rng(5, "compact_signals");
  tr::BackgroundWriter writer;
  const tr::FileOptions gz{.gzip = true, .writer = &writer};
  const std::vector<tr::ColumnSpec> cols{{"time_ns", tr::ColumnType::kInt},
                                         {"v_V", tr::ColumnType::kReal},
                                         {"mode", tr::ColumnType::kText}};
  tr::SignalTraceWriter plain(dir / "s.csv", cols), packed(dir / "s.csv.gz", cols, gz);
  tr::VcdWriter vp(dir / "d.vcd"), vz(dir / "d.vcd.gz", "skinsim", gz);
  const auto a = vp.add_signal("bus", "addr", 4), az = vz.add_signal("bus", "addr", 4);
  const auto r = vp.add_real("m0", "out_V"), rz = vz.add_real("m0", "out_V");
  for (int i = 0; i < 100000; ++i) {
    const double v = rng.uniform(-5, 5);
    const auto t = skinsim::SimTime::ns(i * 1000);
    for (auto* w : {&plain, &packed})
      w->add_time(t).add_real(v).add_text(i % 3 ? "free" : "follow").end_row();
    vp.change(t, a, i % 16);
    vz.change(t, az, i % 16);
    vp.change_real(t, r, v);
    vz.change_real(t, rz, v);
  }
  plain.finish();
  packed.finish();
  vp.finish(skinsim::SimTime::ms(200));
  vz.finish(skinsim::SimTime::ms(200));
  EXPECT_EQ(gunzip_file(dir / "s.csv.gz"), tr::read_file(dir / "s.csv"));
  EXPECT_EQ(gunzip_file(dir / "d.vcd.gz"), tr::read_file(dir / "d.vcd"));
  EXPECT_EQ(tr::format_signal_trace(tr::read_signal_trace(dir / "s.csv.gz")),
            tr::read_file(dir / "s.csv"));
  // Only the .gz on disk: the plain name finds it (the readers of a run folder do this).
  fs::remove(dir / "s.csv");
  EXPECT_EQ(tr::read_signal_trace(dir / "s.csv").rows(), 100000u);
  EXPECT_EQ(tr::find_trace(dir, "s.csv"), dir / "s.csv.gz");
  EXPECT_EQ(tr::find_trace(dir, "d.vcd"), dir / "d.vcd");
  EXPECT_FALSE(tr::find_trace(dir, "none.csv"));
  // Streamed line by line: the same lines as the plain file.
  tr::TraceLineReader lz(dir / "d.vcd.gz");
  std::string all, line;
  while (lz.getline(line)) all += line + "\n";
  EXPECT_EQ(all, tr::read_file(dir / "d.vcd"));
}

TEST(CompactTrace, SameInputSameBytes) {
  const auto events = random_events(9, 20000);
  std::string first;
  for (int k = 0; k < 2; ++k) {
    const auto dir = tr::testing::scratch_dir();
    tr::BackgroundWriter writer;
    write_events(dir / "e.events.gz", events,
                 {.compact = true, .file = {.gzip = true, .writer = &writer}});
    const std::string bytes = tr::read_file(dir / "e.events.gz");
    if (k == 0)
      first = bytes;
    else
      EXPECT_TRUE(bytes == first);
  }
}

// A golden with the plain v1 file against a run with the compressed v2 one: the same
// records compare same; one payload field changed at one event is found there.
TEST(CompactTrace, DiffComparesCompressedWithPlainAndFindsOneChange) {
  const auto root = tr::testing::scratch_dir();
  const auto events = random_events(13, 5000);
  fs::create_directories(root / "golden");
  fs::create_directories(root / "same");
  fs::create_directories(root / "changed");
  write_events(root / "golden" / "trace.events", events, {});
  write_events(root / "same" / "trace.events.gz", events,
               {.compact = true, .file = {.gzip = true}});
  auto changed = events;
  std::size_t k = 3001;
  while (changed[k].payload.empty()) ++k;
  changed[k].payload[0].second = "led_weak";
  write_events(root / "changed" / "trace.events.gz", changed,
               {.compact = true, .file = {.gzip = true}});
  const tr::Tolerances exact;
  const tr::DiffReport same = tr::diff_dirs(root / "golden", root / "same", exact);
  EXPECT_TRUE(same.same()) << same.to_text();
  ASSERT_EQ(same.files.size(), 1u);
  EXPECT_EQ(same.files[0].file, "trace.events");
  const tr::DiffReport d = tr::diff_dirs(root / "golden", root / "changed", exact);
  ASSERT_FALSE(d.same());
  EXPECT_EQ(d.differences(), 1u) << d.to_text();
  const auto& f = d.files.at(0);
  ASSERT_EQ(f.status, tr::DiffStatus::kDifferent);
  for (const auto& s : f.signals) {
    if (s.status == tr::DiffStatus::kSame) continue;
    EXPECT_EQ(s.name, changed[k].owner + "/" + changed[k].name);
    ASSERT_TRUE(s.first);
    EXPECT_EQ(s.first->time_ns, changed[k].time_ns);
  }
  // The hash takes the compressed file as a trace, as stored.
  EXPECT_EQ(tr::trace_files(root / "same"), (std::vector<std::string>{"trace.events.gz"}));
}

// With a writer thread the signal rows and the VCD's value lines are formatted there from
// binary records: the bytes of the same writer without the thread (its lines made on the
// caller's thread), plain and compressed (the same writes, so the same gzip members).
// Random rows and changes over many batches: ints of every size, reals with -0, tiny and
// huge magnitudes, text cells; VCD changes that collapse within an instant, changes back
// to the current value (nothing written) and reals whose -0 and 0 differ.
TEST(CompactTrace, WriterThreadWritesTheBytesOfTheCallersThread) {
  const auto dir = tr::testing::scratch_dir();
  skinsim::Rng rng(21, "writer_thread_bytes");
  tr::BackgroundWriter writer;
  const std::vector<tr::ColumnSpec> cols{{"time_ns", tr::ColumnType::kInt},
                                         {"n_count", tr::ColumnType::kInt},
                                         {"v_V", tr::ColumnType::kReal},
                                         {"mode", tr::ColumnType::kText},
                                         {"w_V", tr::ColumnType::kReal}};
  struct Files {
    std::unique_ptr<tr::SignalTraceWriter> csv;
    std::unique_ptr<tr::VcdWriter> vcd;
    std::vector<tr::VcdSignal> sig;
  };
  std::vector<Files> files;
  for (const auto& [name, opt] : std::vector<std::pair<std::string, tr::FileOptions>>{
           {"sync", {}},
           {"thread", {.writer = &writer}},
           {"sync_gz", {.gzip = true}},
           {"thread_gz", {.gzip = true, .writer = &writer}}}) {
    Files f;
    const std::string gz = opt.gzip ? ".gz" : "";
    f.csv = std::make_unique<tr::SignalTraceWriter>(dir / (name + ".csv" + gz), cols, opt);
    f.vcd = std::make_unique<tr::VcdWriter>(dir / (name + ".vcd" + gz), "skinsim", opt);
    f.sig = {f.vcd->add_signal("bus", "addr", 4), f.vcd->add_signal("bus", "busy", 1),
             f.vcd->add_real("m0", "out_V"), f.vcd->add_signal("bus", "wide", 64, 7),
             f.vcd->add_real("m1", "code", -1.5)};
    files.push_back(std::move(f));
  }
  const char* modes[] = {"free", "follow", "x"};
  std::int64_t t = 0;
  for (int i = 0; i < 150000; ++i) {
    t += static_cast<std::int64_t>(rng.next_u64() % 4 == 0 ? 0 : rng.next_u64() % 5000);
    const auto n = static_cast<std::int64_t>(rng.next_u64()) >> (rng.next_u64() % 64);
    const double v = rng.uniform(-5, 5) * std::pow(10.0, rng.uniform(-300, 300));
    const double w = i % 7 == 0 ? -0.0 : (i % 11 == 0 ? 0.0 : rng.uniform(0, 1));
    const char* mode = modes[rng.next_u64() % 3];
    const auto addr = rng.next_u64() % 16, busy = rng.next_u64() % 2, wide = rng.next_u64();
    const int changes = static_cast<int>(rng.next_u64() % 4);
    for (auto& f : files) {
      const auto at = skinsim::SimTime::ns(t);
      f.csv->add_time(at).add_int(n).add_real(v).add_text(mode).add_real(w).end_row();
      for (int c = 0; c < changes; ++c) {  // several changes of one instant collapse
        f.vcd->change(at, f.sig[0], (addr + static_cast<std::uint64_t>(c)) % 16);
        f.vcd->change(at, f.sig[1], busy);
      }
      f.vcd->change_real(at, f.sig[2], w);
      if (i % 5 == 0) f.vcd->change(at, f.sig[3], wide);
      if (i % 3 == 0) f.vcd->change_real(at, f.sig[4], v);
    }
  }
  for (auto& f : files) {
    f.csv->finish();
    f.vcd->finish(skinsim::SimTime::ns(t + 10));
  }
  const std::string csv = tr::read_file(dir / "sync.csv"), vcd = tr::read_file(dir / "sync.vcd");
  ASSERT_GT(csv.size(), 3u << 20);  // many batches and chunks
  ASSERT_GT(vcd.size(), 4u << 20);
  EXPECT_TRUE(tr::read_file(dir / "thread.csv") == csv);
  EXPECT_TRUE(tr::read_file(dir / "thread.vcd") == vcd);
  EXPECT_TRUE(tr::read_file(dir / "thread_gz.csv.gz") == tr::read_file(dir / "sync_gz.csv.gz"));
  EXPECT_TRUE(tr::read_file(dir / "thread_gz.vcd.gz") == tr::read_file(dir / "sync_gz.vcd.gz"));
  EXPECT_TRUE(gunzip_file(dir / "thread_gz.csv.gz") == csv);
  EXPECT_TRUE(gunzip_file(dir / "thread_gz.vcd.gz") == vcd);
  // And the rows read back are the values written (not only the two paths agreeing).
  const tr::SignalTrace back = tr::read_signal_trace(dir / "thread.csv");
  EXPECT_EQ(back.rows(), 150000u);
  EXPECT_EQ(tr::format_signal_trace(back), csv);
}

// With a writer thread the checks still throw on the caller's thread, at the bad cell, and
// a file whose rows went on after a refused cell is still whole.
TEST(CompactTrace, WriterThreadChecksOnTheCallersThread) {
  const auto dir = tr::testing::scratch_dir();
  tr::BackgroundWriter writer;
  const tr::FileOptions opt{.gzip = true, .writer = &writer};
  tr::SignalTraceWriter w(
      dir / "s.csv.gz", {{"time_ns", tr::ColumnType::kInt}, {"mode", tr::ColumnType::kText}}, opt);
  w.add_time(skinsim::SimTime::ns(5));
  EXPECT_THROW(w.add_text("a,b"), skinsim::InputError);  // refused, nothing recorded
  EXPECT_THROW(w.add_int(3), skinsim::InputError);       // a text column
  w.add_text("ok").end_row();
  EXPECT_THROW(w.add_time(skinsim::SimTime::ns(4)), skinsim::InputError);  // backwards
  w.add_time(skinsim::SimTime::ns(6)).add_text("b").end_row();
  w.finish();
  EXPECT_EQ(gunzip_file(dir / "s.csv.gz"),
            "# skinsim signal trace v1\n# types: int,text\ntime_ns,mode\n5,ok\n6,b\n");
  tr::VcdWriter v(dir / "d.vcd.gz", "skinsim", opt);
  const auto a = v.add_signal("bus", "addr", 4);
  v.change(skinsim::SimTime::ns(10), a, 3);
  EXPECT_THROW(v.change(skinsim::SimTime::ns(10), a, 16), skinsim::InputError);  // too wide
  EXPECT_THROW(v.change(skinsim::SimTime::ns(9), a, 1), skinsim::InputError);    // backwards
  v.finish(skinsim::SimTime::ns(20));
  EXPECT_EQ(tr::read_vcd(dir / "d.vcd.gz").vars.at("skinsim.bus.addr").changes,
            (std::vector<std::pair<std::int64_t, std::string>>{{0, "0000"}, {10, "0011"}}));
}

// Events told by owner and name ids (the kernel's dispatches: each pair checked and sent
// to the writer thread once, then by number) among events told as records (those with a
// payload): the very lines of every event told as a record on the caller's thread, in the
// same gzip members; with or without a writer thread; v1 and v2. A bad token or a compact
// name beginning with '.' is refused at its first use by ids, as for a record.
TEST(CompactTrace, EventsByIdsWriteTheLinesOfTheRecords) {
  const auto dir = tr::testing::scratch_dir();
  const auto events = random_events(17, 60000);
  std::map<std::string, std::uint32_t> ids;  // texts to ids, as a kernel's interning
  const auto id = [&](const std::string& s) {
    return ids.emplace(s, static_cast<std::uint32_t>(ids.size())).first->second;
  };
  tr::BackgroundWriter writer;
  for (const bool compact : {false, true}) {
    const std::string v = compact ? "v2" : "v1";
    write_events(dir / (v + "_records.events.gz"), events,
                 {.compact = compact, .file = {.gzip = true}});
    for (const bool thread : {false, true}) {
      const std::string name = v + (thread ? "_thread" : "_here") + ".events.gz";
      tr::EventTraceWriter w(
          dir / name,
          {.compact = compact, .file = {.gzip = true, .writer = thread ? &writer : nullptr}});
      for (const auto& e : events) {
        if (!e.payload.empty()) {
          w.on_event(e);
          continue;
        }
        w.on_event(e.time_ns, e.priority, id(e.owner), e.owner, id(e.name) + 1000, e.name,
                   e.sequence, e.scheduled_at_ns);
      }
      w.finish();
      EXPECT_TRUE(tr::read_file(dir / name) == tr::read_file(dir / (v + "_records.events.gz")))
          << name;
    }
  }
  EXPECT_TRUE(tr::read_event_trace(dir / "v2_thread.events.gz") == events);
  for (const bool thread : {false, true}) {
    tr::EventTraceWriter w(dir / "bad.events.gz",
                           {.compact = true, .file = {.writer = thread ? &writer : nullptr}});
    w.on_event(5, 1, 0, "a", 0, "b", 1, 0);
    EXPECT_THROW(w.on_event(6, 1, 0, "a", 1, "b c", 2, 0), skinsim::InputError);
    EXPECT_THROW(w.on_event(6, 1, 0, "a", 2, ".x", 2, 0), skinsim::InputError);
    EXPECT_THROW(w.on_event(4, 1, 0, "a", 0, "b", 2, 0), skinsim::InputError);  // backwards
    w.on_event(7, 1, 0, "a", 0, "b", 3, 0);
    w.finish();
    EXPECT_EQ(tr::read_event_trace(dir / "bad.events.gz").size(), 2u);
  }
}
