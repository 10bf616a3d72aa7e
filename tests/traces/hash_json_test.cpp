// SHA-256 against the FIPS 180-2 test vectors and the coreutils sha256sum tool; JSON
// output layout.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <thread>

#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/background_writer.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/json_io.h"
#include "test_util.h"

namespace tr = skinsim::traces;
namespace fs = std::filesystem;

TEST(Sha256, FipsTestVectors) {
  EXPECT_EQ(tr::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(tr::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(tr::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  const std::string million_a(1'000'000, 'a');
  EXPECT_EQ(tr::sha256_hex(million_a),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, FileHashEqualsStringHashAcrossBufferBoundaries) {
  const auto dir = tr::testing::scratch_dir();
  std::string big;
  for (int i = 0; i < 200000; ++i) big += static_cast<char>('a' + i % 23);
  tr::write_file_atomic(dir / "big.bin", big);
  EXPECT_EQ(tr::sha256_file(dir / "big.bin"), tr::sha256_hex(big));
  EXPECT_THROW(tr::sha256_file(dir / "missing"), skinsim::InputError);
}

TEST(Sha256, TraceHashIsWhatSha256sumComputes) {
  const auto dir = tr::testing::scratch_dir();
  tr::write_file_atomic(dir / "joints.csv", "time_ns,q_rad\n0,1\n");
  tr::write_file_atomic(dir / "events.events", "1 0 a b 0 0\n");
  fs::create_directories(dir / "adc");
  tr::write_file_atomic(dir / "adc" / "samples.csv", "time_ns,code_count\n0,7\n");
  tr::write_file_atomic(dir / "digital.vcd", "$enddefinitions $end\n");
  tr::write_file_atomic(dir / "summary.json", "{}\n");  // not a trace
  tr::write_file_atomic(dir / "cspace.png", "png");     // not a trace
  EXPECT_EQ(tr::trace_files(dir), (std::vector<std::string>{"adc/samples.csv", "digital.vcd",
                                                            "events.events", "joints.csv"}));
  if (std::system("command -v sha256sum > /dev/null 2>&1") != 0) GTEST_SKIP() << "no sha256sum";
  const std::string cmd =
      "cd '" + dir.string() +
      "' && sha256sum adc/samples.csv digital.vcd events.events joints.csv | sha256sum";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[128] = {};
  ASSERT_NE(std::fgets(buf, sizeof buf, p), nullptr);
  ::pclose(p);
  EXPECT_EQ(tr::trace_sha256(dir), std::string(buf).substr(0, 64));
  // Any change to a trace file changes the hash; a change to a non-trace file does not.
  const std::string h = tr::trace_sha256(dir);
  tr::write_file_atomic(dir / "summary.json", "{\"x\": 1}\n");
  EXPECT_EQ(tr::trace_sha256(dir), h);
  tr::write_file_atomic(dir / "joints.csv", "time_ns,q_rad\n0,2\n");
  EXPECT_NE(tr::trace_sha256(dir), h);
}

// Files hashed as they are written (FileOptions::hash: plain, gzip on the caller's thread,
// gzip on a writer thread, several chunks each) give the trace hash of their bytes read
// back; the noted digest is what trace_sha256 takes (a planted one shows), once, and not
// for a file changed since (same size, new contents).
TEST(Sha256, DigestsNotedAtTheWriteAreTheFilesAndUsedWhileUnchanged) {
  const auto dir = tr::testing::scratch_dir();
  std::string text;
  for (int i = 0; i < 120000; ++i) text += std::to_string(i * 7919 % 100003) + ",";
  tr::BackgroundWriter writer;
  const std::vector<std::pair<std::string, tr::FileOptions>> files{
      {"a.csv", {.hash = true}},
      {"b.events.gz", {.gzip = true, .hash = true}},
      {"c.vcd.gz", {.gzip = true, .writer = &writer, .hash = true}},
      {"d.csv", {}}};
  for (const auto& [name, opt] : files) {
    tr::AtomicFile f(dir / name, opt);
    for (std::size_t p = 0; p < text.size(); p += 1000) f.write(text.substr(p, 1000));
    f.commit();
  }
  std::string listing;  // the reference: every file read back
  for (const auto& [name, opt] : files)
    listing += tr::sha256_hex(tr::read_file(dir / name)) + "  " + name + "\n";
  const std::vector<std::string> names{"a.csv", "b.events.gz", "c.vcd.gz", "d.csv"};
  EXPECT_EQ(tr::trace_sha256(dir, names), tr::sha256_hex(listing));
  const std::string planted(64, '0');
  tr::note_written_sha256(dir / "a.csv", planted);
  EXPECT_EQ(tr::trace_sha256(dir, {"a.csv"}), tr::sha256_hex(planted + "  a.csv\n"));
  const std::string real =
      tr::sha256_hex(tr::sha256_hex(tr::read_file(dir / "a.csv")) + "  a.csv\n");
  EXPECT_EQ(tr::trace_sha256(dir, {"a.csv"}), real);  // the note was taken
  tr::note_written_sha256(dir / "a.csv", planted);
  std::string changed = tr::read_file(dir / "a.csv");
  changed[10] = changed[10] == '1' ? '2' : '1';
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a later modification time
  {
    std::ofstream out(dir / "a.csv", std::ios::binary | std::ios::trunc);
    out << changed;
  }
  EXPECT_EQ(tr::trace_sha256(dir, {"a.csv"}),
            tr::sha256_hex(tr::sha256_hex(changed) + "  a.csv\n"));
}

TEST(JsonIo, KeysSortedAndLayoutFixed) {
  nlohmann::json j;
  j["zeta"] = 1;
  j["alpha"] = {{"b", 0.1}, {"a", true}};
  j["mid"] = "x";
  EXPECT_EQ(tr::json_text(j),
            "{\n  \"alpha\": {\n    \"a\": true,\n    \"b\": 0.1\n  },\n  \"mid\": \"x\",\n  "
            "\"zeta\": 1\n}\n");
}

TEST(JsonIo, DoublesRoundTripAndNonFiniteIsRejected) {
  const auto dir = tr::testing::scratch_dir();
  nlohmann::json j;
  j["v"] = 0.1 + 0.2;
  j["tiny"] = 5e-324;
  tr::write_json_file(dir / "s.json", j);
  const auto back = tr::read_json_file(dir / "s.json");
  EXPECT_EQ(back["v"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(back["tiny"].get<double>(), 5e-324);
  nlohmann::json bad;
  bad["a"]["b"] = std::nan("");
  try {
    tr::json_text(bad);
    FAIL();
  } catch (const skinsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/a/b"), std::string::npos);
  }
  tr::write_file_atomic(dir / "broken.json", "{\"a\": }");
  EXPECT_THROW(tr::read_json_file(dir / "broken.json"), skinsim::InputError);
}

TEST(JsonIo, InvalidUtf8IsReplacedNotThrownAfterTheWork) {
  nlohmann::json j;
  j["name"] = std::string("bad \xff\xfe name");
  j["ok"] = "caf\xc3\xa9";
  EXPECT_EQ(
      tr::json_text(j),
      "{\n  \"name\": \"bad \xef\xbf\xbd\xef\xbf\xbd name\",\n  \"ok\": \"caf\xc3\xa9\"\n}\n");
}

TEST(JsonIo, OrderedObjectsKeepTheirOrderAndTheFiniteCheck) {
  nlohmann::ordered_json j;
  j["z"] = 1;
  j["a"] = 2;
  EXPECT_EQ(tr::json_text(j), "{\n  \"z\": 1,\n  \"a\": 2\n}\n");
  j["a"] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(tr::json_text(j), skinsim::InputError);
}
