// Trace comparison: tolerance tubes, first/worst reporting, events, VCD, folders, and a
// brute-force reference implementation of the matching rule of diff.h.
#include "skinsim/traces/diff.h"

#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/number_format.h"
#include "test_util.h"

namespace tr = skinsim::traces;
namespace fs = std::filesystem;
using skinsim::SimTime;

namespace {
// A trace with an integer time column (ns) and real columns.
tr::SignalTrace make_trace(const std::vector<std::int64_t>& t_ns,
                           const std::vector<std::pair<std::string, std::vector<double>>>& cols) {
  tr::SignalTrace t;
  t.columns.push_back({.name = "time_ns", .type = tr::ColumnType::kInt, .ints = t_ns});
  for (const auto& [name, v] : cols)
    t.columns.push_back({.name = name, .type = tr::ColumnType::kReal, .reals = v});
  return t;
}

// 1000 samples every 1.6 ms of a smooth joint angle.
struct Joint {
  std::vector<std::int64_t> t;
  std::vector<double> q;
};
Joint joint(std::int64_t shift_ns = 0) {
  Joint j;
  for (int i = 0; i < 1000; ++i) {
    j.t.push_back(1'600'000LL * i + shift_ns);
    j.q.push_back(std::sin(1e-3 * i) + 0.5);
  }
  return j;
}

tr::SignalDiff diff_q(const Joint& g, const Joint& r, tr::SignalTolerance tol) {
  return tr::diff_column(make_trace(g.t, {{"q_rad", g.q}}), 1, make_trace(r.t, {{"q_rad", r.q}}), 1,
                         tol);
}
}  // namespace

TEST(DiffColumn, IdenticalTracesHaveNoDifference) {
  const auto g = joint();
  const auto s = diff_q(g, g, {});
  EXPECT_EQ(s.status, tr::DiffStatus::kSame);
  EXPECT_EQ(s.differing_samples, 0u);
  EXPECT_FALSE(s.first);
  EXPECT_EQ(s.golden_samples, 1000u);
}

TEST(DiffColumn, SinglePerturbedSampleIsFirstAndWorstWithExactTimeAndValues) {
  const auto g = joint();
  auto r = g;
  r.q[437] += 1e-3;
  const auto s = diff_q(g, r, {.abs = 1e-6});
  EXPECT_EQ(s.status, tr::DiffStatus::kDifferent);
  EXPECT_EQ(s.differing_samples, 1u);
  EXPECT_EQ(s.golden_unmatched, 1u);
  EXPECT_EQ(s.run_unmatched, 1u);
  for (const auto& d : {s.first, s.worst}) {
    ASSERT_TRUE(d);
    EXPECT_EQ(d->time_ns, 437 * 1'600'000LL);
    EXPECT_DOUBLE_EQ(d->time_s, 0.6992);
    EXPECT_EQ(d->golden, tr::format_double(g.q[437]));
    EXPECT_EQ(d->run, tr::format_double(r.q[437]));
    EXPECT_EQ(*d->delta, r.q[437] - g.q[437]);
  }
}

TEST(DiffColumn, FirstIsEarliestAndWorstIsLargest) {
  const auto g = joint();
  auto r = g;
  r.q[100] -= 2e-4;
  r.q[800] += 5e-3;
  r.q[900] += 1e-4;
  const auto s = diff_q(g, r, {.abs = 1e-6});
  EXPECT_EQ(s.differing_samples, 3u);
  EXPECT_EQ(s.first->time_ns, 100 * 1'600'000LL);
  EXPECT_EQ(s.worst->time_ns, 800 * 1'600'000LL);
  EXPECT_EQ(*s.worst->delta, r.q[800] - g.q[800]);
}

TEST(DiffColumn, TimeShiftWithinToleranceMatchesBeyondFails) {
  // The run's samples are 300 ns late with the same values. For a value tolerance that
  // cannot absorb the change between two samples, only the time tube can make it match.
  const auto g = joint();
  const auto r = joint(300);
  EXPECT_EQ(diff_q(g, r, {.time_s = 300e-9}).status, tr::DiffStatus::kSame);  // exact in ns
  EXPECT_EQ(diff_q(g, r, {.time_s = 1e-6}).status, tr::DiffStatus::kSame);
  const auto s = diff_q(g, r, {.time_s = 299e-9});
  EXPECT_EQ(s.status, tr::DiffStatus::kDifferent);
  // With no window at all the reported candidate is the sample nearest in time.
  EXPECT_EQ(s.differing_samples, 2000u);  // every golden and every run time
  EXPECT_EQ(s.first->time_ns, 0);
  EXPECT_EQ(s.first->side, "golden");
  EXPECT_EQ(s.first->run, tr::format_double(r.q[0]));
}

TEST(DiffColumn, TimeToleranceInSecondsForRealTimeColumns) {
  // Same shift with a time_s column: the window rule in seconds.
  tr::SignalTrace g, r;
  g.columns.push_back({.name = "time_s", .type = tr::ColumnType::kReal});
  g.columns.push_back({.name = "q_rad", .type = tr::ColumnType::kReal});
  r = g;
  for (int i = 0; i < 100; ++i) {
    g.columns[0].reals.push_back(0.01 * i);
    r.columns[0].reals.push_back(0.01 * i + 0.002);
    g.columns[1].reals.push_back(i);
    r.columns[1].reals.push_back(i);
  }
  EXPECT_EQ(tr::diff_column(g, 1, r, 1, {.time_s = 0.0025}).status, tr::DiffStatus::kSame);
  EXPECT_EQ(tr::diff_column(g, 1, r, 1, {.time_s = 0.0015}).differing_samples, 200u);
}

TEST(DiffColumn, ValueToleranceAbsoluteAndRelative) {
  Joint g;
  g.t = {0, 1000, 2000};
  g.q = {1000.0, -1000.0, 0.0};
  Joint r = g;
  r.q = {1000.0009, -1000.0009, 0.0};
  EXPECT_EQ(diff_q(g, r, {.rel = 1e-6}).status, tr::DiffStatus::kSame);  // 0.9e-3 <= 1e-3
  r.q = {1000.0011, -1000.0, 0.0};
  EXPECT_EQ(diff_q(g, r, {.rel = 1e-6}).differing_samples, 1u);
  EXPECT_EQ(diff_q(g, r, {.abs = 1e-4, .rel = 1e-6}).status,
            tr::DiffStatus::kSame);  // 1.1e-3 <= 1.1e-3+
  // At zero a relative tolerance allows nothing.
  r.q = {1000.0, -1000.0, 1e-12};
  EXPECT_EQ(diff_q(g, r, {.rel = 0.5}).differing_samples, 1u);
  EXPECT_EQ(diff_q(g, r, {.abs = 1e-11}).status, tr::DiffStatus::kSame);
}

TEST(DiffColumn, NanMatchesOnlyNan) {
  Joint g;
  g.t = {0, 1};
  g.q = {std::nan(""), 1.0};
  Joint r = g;
  EXPECT_EQ(diff_q(g, r, {.abs = 1}).status, tr::DiffStatus::kSame);
  r.q = {0.0, 1.0};
  const auto s = diff_q(g, r, {.abs = 1e9});
  EXPECT_EQ(s.differing_samples, 1u);
  EXPECT_EQ(s.worst->golden, "nan");
}

TEST(DiffColumn, DiscreteColumnsIgnoreValueToleranceButHonourTime) {
  // A mode switch from 0 to 1 at sample 10 in the golden and at sample 11 in the run.
  tr::SignalTrace g, r;
  g.columns.push_back({.name = "time_ns", .type = tr::ColumnType::kInt});
  g.columns.push_back({.name = "mode", .type = tr::ColumnType::kInt});
  r = g;
  for (int i = 0; i < 20; ++i) {
    g.columns[0].ints.push_back(1000 * i);
    r.columns[0].ints.push_back(1000 * i);
    g.columns[1].ints.push_back(i >= 10);
    r.columns[1].ints.push_back(i >= 11);
  }
  const auto exact = tr::diff_column(g, 1, r, 1, {.abs = 100});
  EXPECT_EQ(exact.kind, "discrete");
  EXPECT_EQ(exact.differing_samples, 1u);
  EXPECT_EQ(exact.first->time_ns, 10000);
  EXPECT_EQ(exact.first->golden, "1");
  EXPECT_EQ(exact.first->run, "0");
  EXPECT_EQ(tr::diff_column(g, 1, r, 1, {.time_s = 1e-6}).status, tr::DiffStatus::kSame);
  EXPECT_EQ(tr::diff_column(g, 1, r, 1, {.time_s = 0.9e-6}).status, tr::DiffStatus::kDifferent);
}

namespace {
// Brute-force reference of the rule in diff.h: every pair examined, no windows.
struct Reference {
  std::size_t golden_unmatched = 0, run_unmatched = 0;
  std::int64_t first_time = -1;
};
Reference brute_force(const Joint& g, const Joint& r, const tr::SignalTolerance& tol) {
  const double dt_ns = std::round(tol.time_s * 1e9);
  auto match = [&](std::size_t i, std::size_t j) {
    return std::fabs(static_cast<double>(r.t[j] - g.t[i])) <= dt_ns &&
           std::fabs(r.q[j] - g.q[i]) <= tol.abs + tol.rel * std::fabs(g.q[i]);
  };
  Reference ref;
  std::int64_t first = INT64_MAX;
  for (std::size_t i = 0; i < g.t.size(); ++i) {
    bool any = false;
    for (std::size_t j = 0; j < r.t.size(); ++j) any = any || match(i, j);
    if (!any) {
      ++ref.golden_unmatched;
      first = std::min(first, g.t[i]);
    }
  }
  for (std::size_t j = 0; j < r.t.size(); ++j) {
    bool any = false;
    for (std::size_t i = 0; i < g.t.size(); ++i) any = any || match(i, j);
    if (!any) {
      ++ref.run_unmatched;
      first = std::min(first, r.t[j]);
    }
  }
  ref.first_time = first == INT64_MAX ? -1 : first;
  return ref;
}
}  // namespace

TEST(DiffColumn, AgreesWithBruteForceOnRandomTraces) {
  skinsim::Rng rng(2024, "diff_brute_force");
  for (int trial = 0; trial < 200; ++trial) {
    Joint g, r;
    std::int64_t tg = 0, tr_ = 0;
    const int n = 1 + static_cast<int>(rng.next_u64() % 60),
              m = 1 + static_cast<int>(rng.next_u64() % 60);
    for (int i = 0; i < n; ++i) {
      tg += static_cast<std::int64_t>(rng.next_u64() % 4);  // repeated times allowed
      g.t.push_back(tg);
      g.q.push_back(std::round(rng.uniform(-5, 5)) * 0.25);
    }
    for (int j = 0; j < m; ++j) {
      tr_ += static_cast<std::int64_t>(rng.next_u64() % 4);
      r.t.push_back(tr_);
      r.q.push_back(std::round(rng.uniform(-5, 5)) * 0.25);
    }
    const tr::SignalTolerance tol{.abs = 0.25 * static_cast<double>(rng.next_u64() % 3),
                                  .rel = 0.1 * static_cast<double>(rng.next_u64() % 3),
                                  .time_s = 1e-9 * static_cast<double>(rng.next_u64() % 5)};
    const auto s = diff_q(g, r, tol);
    const auto ref = brute_force(g, r, tol);
    ASSERT_EQ(s.golden_unmatched, ref.golden_unmatched) << "trial " << trial;
    ASSERT_EQ(s.run_unmatched, ref.run_unmatched) << "trial " << trial;
    if (ref.first_time >= 0) {
      ASSERT_TRUE(s.first);
      ASSERT_EQ(*s.first->time_ns, ref.first_time) << "trial " << trial;
    } else {
      ASSERT_FALSE(s.first);
    }
  }
}

// ----------------------------------------------------------------------------- events

namespace {
std::vector<tr::EventRecord> poll_events() {
  std::vector<tr::EventRecord> ev;
  std::uint64_t seq = 0;
  for (int k = 0; k < 50; ++k) {
    const std::int64_t t = 100'000LL * k;
    ev.push_back(tr::EventRecord{.time_ns = t,
                                 .priority = 1,
                                 .owner = "senscon",
                                 .name = "select",
                                 .sequence = seq++,
                                 .scheduled_at_ns = t - 100}
                     .add("module", k % 5));
    ev.push_back({.time_ns = t + 10'000,
                  .priority = 1,
                  .owner = "senscon",
                  .name = "adc_read",
                  .sequence = seq++,
                  .scheduled_at_ns = t});
  }
  return ev;
}
}  // namespace

TEST(DiffEvents, IdenticalStreamsAreSame) {
  const auto ev = poll_events();
  for (const auto& s : tr::diff_event_traces(ev, ev, 0))
    EXPECT_EQ(s.status, tr::DiffStatus::kSame) << s.name;
}

TEST(DiffEvents, ShiftedEventMatchesOnlyWithinTimeTolerance) {
  const auto g = poll_events();
  auto r = g;
  r[21].time_ns += 500;  // the 11th adc_read
  auto find = [](const std::vector<tr::SignalDiff>& v, const std::string& n) {
    for (const auto& s : v) {
      if (s.name == n) return s;
    }
    return tr::SignalDiff{};
  };
  const auto exact = find(tr::diff_event_traces(g, r, 0), "senscon/adc_read");
  EXPECT_EQ(exact.status, tr::DiffStatus::kDifferent);
  EXPECT_EQ(exact.differing_samples, 1u);
  EXPECT_EQ(exact.first->time_ns, g[21].time_ns);
  EXPECT_EQ(*exact.first->delta, 500.0);
  EXPECT_EQ(exact.first->golden, tr::format_event(g[21]));
  EXPECT_EQ(exact.first->run, tr::format_event(r[21]));
  EXPECT_EQ(find(tr::diff_event_traces(g, r, 0), "senscon/select").status, tr::DiffStatus::kSame);
  EXPECT_EQ(find(tr::diff_event_traces(g, r, 499), "senscon/adc_read").status,
            tr::DiffStatus::kDifferent);
  EXPECT_EQ(find(tr::diff_event_traces(g, r, 500), "senscon/adc_read").status,
            tr::DiffStatus::kSame);
}

TEST(DiffEvents, PayloadAndMissingEventsAreDifferencesWhateverTheTolerance) {
  const auto g = poll_events();
  auto r = g;
  r[4].payload[0].second = "4";  // select of module 2 reports module 4
  r.pop_back();                  // the last adc_read never ran
  const auto d = tr::diff_event_traces(g, r, 1'000'000);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].name, "senscon/adc_read");
  EXPECT_EQ(d[0].differing_samples, 1u);
  EXPECT_EQ(d[0].golden_unmatched, 1u);
  EXPECT_FALSE(d[0].first->run);
  EXPECT_EQ(d[1].name, "senscon/select");
  EXPECT_EQ(d[1].first->time_ns, g[4].time_ns);
  EXPECT_NE(d[1].first->run->find("module=4"), std::string::npos);
}

TEST(DiffVcd, EdgeShiftWithinToleranceOnly) {
  tr::VcdTrace g;
  g.vars["skinsim.senscon.adc_start"] = {1, {{0, "0"}, {1000, "1"}, {2000, "0"}}};
  g.vars["skinsim.senscon.mux_addr"] = {4, {{0, "0000"}, {1000, "0101"}}};
  auto r = g;
  r.vars["skinsim.senscon.adc_start"].changes[2].first = 2040;
  EXPECT_EQ(tr::diff_vcd(g, r, 0)[0].status, tr::DiffStatus::kDifferent);
  EXPECT_EQ(*tr::diff_vcd(g, r, 0)[0].worst->delta, 40.0);
  EXPECT_EQ(tr::diff_vcd(g, r, 0)[1].status, tr::DiffStatus::kSame);
  EXPECT_EQ(tr::diff_vcd(g, r, 40)[0].status, tr::DiffStatus::kSame);
  r.vars["skinsim.senscon.mux_addr"].changes[1].second = "0110";
  EXPECT_EQ(tr::diff_vcd(g, r, 40)[1].status, tr::DiffStatus::kDifferent);
}

// ---------------------------------------------------------------------------- folders

namespace {
// A run folder: joints.csv, events.events, digital.vcd, summary.json; `perturb` changes
// one joint sample.
void write_run(const fs::path& dir, bool perturb, bool with_vcd = true) {
  fs::create_directories(dir);
  {
    tr::SignalTraceWriter w(dir / "joints.csv", {{"time_ns", tr::ColumnType::kInt},
                                                 {"theta1_rad", tr::ColumnType::kReal},
                                                 {"mode", tr::ColumnType::kText}});
    for (int i = 0; i < 200; ++i) {
      const double q = (perturb && i == 50) ? 0.3 : 0.001 * i;
      w.add_int(1'600'000LL * i).add_real(q).add_text(i < 100 ? "free" : "contour").end_row();
    }
    w.finish();
  }
  {
    tr::EventTraceWriter w(dir / "events.events");
    for (const auto& e : poll_events()) w.on_event(e);
    w.finish();
  }
  if (with_vcd) {
    tr::VcdWriter v(dir / "digital.vcd");
    const auto s = v.add_signal("senscon", "adc_start", 1);
    v.change(SimTime::ns(1000), s, 1);
    v.change(SimTime::ns(11000), s, 0);
    v.finish(SimTime::ns(20000));
  }
  tr::write_file_atomic(dir / "summary.json",
                        perturb ? "{\"wall_time_s\": 2}\n" : "{\"wall_time_s\": 1}\n");
}
}  // namespace

TEST(DiffDirs, SameRunIsSameAndSummaryIsNotCompared) {
  const auto root = tr::testing::scratch_dir();
  write_run(root / "golden", false);
  write_run(root / "run", false);
  tr::write_file_atomic(root / "run" / "summary.json", "{\"wall_time_s\": 99}\n");
  const auto rep = tr::diff_dirs(root / "golden", root / "run", {});
  EXPECT_TRUE(rep.same()) << rep.to_text();
  EXPECT_EQ(rep.differences(), 0u);
  ASSERT_EQ(rep.files.size(), 3u);
  EXPECT_EQ(rep.to_json()["result"], "same");
}

TEST(DiffDirs, PerturbedSampleIsReportedInJsonAndText) {
  const auto root = tr::testing::scratch_dir();
  write_run(root / "golden", false);
  write_run(root / "run", true);
  tr::Tolerances tol;
  tol.signals["theta1_rad"] = {.abs = 1e-9};
  tol.signals["no_such_column"] = {.abs = 1};
  const auto rep = tr::diff_dirs(root / "golden", root / "run", tol);
  EXPECT_FALSE(rep.same());
  EXPECT_EQ(rep.differences(), 1u);
  const auto j = rep.to_json();
  const auto& sig =
      j["files"][1]["signals"][0];  // files sorted: digital.vcd, events.events, joints.csv
  EXPECT_EQ(j["files"][2]["file"], "joints.csv");
  const auto& theta = j["files"][2]["signals"][0];
  EXPECT_EQ(theta["name"], "theta1_rad");
  EXPECT_EQ(theta["status"], "different");
  EXPECT_EQ(theta["differing_samples"], 1);
  EXPECT_EQ(theta["first"]["time_ns"], 50 * 1'600'000LL);
  EXPECT_EQ(theta["first"]["golden"].get<double>(), 0.001 * 50);
  EXPECT_EQ(theta["first"]["run"].get<double>(), 0.3);
  EXPECT_EQ(theta["worst"], theta["first"]);
  EXPECT_EQ(theta["tolerance"]["key"], "theta1_rad");
  EXPECT_EQ(sig["status"], "same");
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("no_such_column"), std::string::npos);
  const std::string text = rep.to_text();
  EXPECT_NE(text.find("DIFFERENT"), std::string::npos);
  EXPECT_NE(text.find("first: t=80000000 ns golden=0.05 run=0.3"), std::string::npos) << text;
}

TEST(DiffDirs, MissingFilesAreDifferencesMissingFolderIsBadInput) {
  const auto root = tr::testing::scratch_dir();
  write_run(root / "golden", false);
  write_run(root / "run", false, /*with_vcd=*/false);
  tr::write_file_atomic(root / "run" / "extra.csv", "time_ns,x_m\n0,1\n");
  const auto rep = tr::diff_dirs(root / "golden", root / "run", {});
  EXPECT_EQ(rep.differences(), 2u);
  EXPECT_EQ(rep.files[0].file, "digital.vcd");
  EXPECT_EQ(rep.files[0].status, tr::DiffStatus::kMissingInRun);
  EXPECT_EQ(rep.files[2].file, "extra.csv");
  EXPECT_EQ(rep.files[2].status, tr::DiffStatus::kMissingInGolden);
  EXPECT_THROW(tr::diff_dirs(root / "golden", root / "nope", {}), skinsim::InputError);
  EXPECT_THROW(tr::diff_dirs(root / "nope", root / "run", {}), skinsim::InputError);
}

// With --only-golden-files the run's extra trace files are listed, not differences; a
// file the golden has and the run lacks still is one.
TEST(DiffDirs, OnlyGoldenFilesIgnoresTheRunsExtraFiles) {
  const auto root = tr::testing::scratch_dir();
  write_run(root / "golden", false, /*with_vcd=*/false);
  write_run(root / "run", false);
  tr::write_file_atomic(root / "run" / "extra.csv", "time_ns,x_m\n0,1\n");
  EXPECT_EQ(tr::diff_dirs(root / "golden", root / "run", {}).differences(), 2u);
  const auto rep = tr::diff_dirs(root / "golden", root / "run", {}, true);
  EXPECT_TRUE(rep.same()) << rep.to_text();
  EXPECT_EQ(rep.ignored, (std::vector<std::string>{"digital.vcd", "extra.csv"}));
  EXPECT_EQ(rep.files.size(), 2u);
  EXPECT_NE(rep.to_text().find("not compared (not in the golden): digital.vcd extra.csv"),
            std::string::npos)
      << rep.to_text();
  EXPECT_EQ(rep.to_json()["ignored"].size(), 2u);
  fs::remove(root / "run" / "events.events");
  EXPECT_EQ(tr::diff_dirs(root / "golden", root / "run", {}, true).differences(), 1u);
}

// A row one side has and the other has not (no sample within the time tolerance) is
// reported as such, with the other side's nearest sample, not as "golden=0 run=0 delta=0".
TEST(DiffColumn, RowOfOneSideIsOnlyInThatSide) {
  const std::vector<std::int64_t> tg{0, 1000, 2000, 3000}, tr_{0, 1000, 3000};
  const auto g = make_trace(tg, {{"leave", {0, 0, 0, 0}}});
  const auto r = make_trace(tr_, {{"leave", {0, 0, 0}}});
  const auto s = tr::diff_column(g, 1, r, 1, {});
  EXPECT_EQ(s.status, tr::DiffStatus::kDifferent);
  EXPECT_EQ(s.golden_unmatched, 1u);
  EXPECT_EQ(s.run_unmatched, 0u);
  ASSERT_TRUE(s.first);
  EXPECT_EQ(s.first->only_in, "golden");
  EXPECT_EQ(s.first->time_ns, 2000);
  EXPECT_FALSE(s.first->delta);
  EXPECT_EQ(s.first->other_time_ns, 1000);  // nearest in time; ties go to the earlier one
  // The other way round: the run's extra row.
  const auto back = tr::diff_column(r, 1, g, 1, {});
  EXPECT_EQ(back.first->only_in, "run");
  // And a sample present on both sides with another value is not "only in" either.
  const auto v = make_trace(tg, {{"leave", {0, 0, 1, 0}}});
  const auto both = tr::diff_column(g, 1, v, 1, {});
  EXPECT_EQ(both.first->only_in, "");
  EXPECT_TRUE(both.first->delta);
}

TEST(DiffDirs, RowOfOneSideIsWordedSoInTheText) {
  const auto root = tr::testing::scratch_dir();
  fs::create_directories(root / "golden");
  fs::create_directories(root / "run");
  tr::write_file_atomic(root / "golden" / "p.csv",
                        "# types: int,int\ntime_ns,hit\n0,0\n1000,0\n2000,0\n");
  tr::write_file_atomic(root / "run" / "p.csv", "# types: int,int\ntime_ns,hit\n0,0\n2000,0\n");
  const std::string text = tr::diff_dirs(root / "golden", root / "run", {}).to_text();
  EXPECT_NE(
      text.find("first: t=1000 ns golden=0: only in golden (nearest run sample t=0 ns run=0)"),
      std::string::npos)
      << text;
  EXPECT_EQ(text.find("delta=0"), std::string::npos) << text;
  const auto j = tr::diff_dirs(root / "golden", root / "run", {}).to_json();
  EXPECT_EQ(j["files"][0]["signals"][0]["first"]["only_in"], "golden");
}

TEST(DiffDirs, MissingColumnIsADifference) {
  const auto g = make_trace({0, 1}, {{"a_m", {1, 2}}, {"b_m", {3, 4}}});
  const auto r = make_trace({0, 1}, {{"a_m", {1, 2}}, {"c_m", {3, 4}}});
  const auto d = tr::diff_signal_traces("x.csv", g, r, {});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].status, tr::DiffStatus::kSame);
  EXPECT_EQ(d[1].status, tr::DiffStatus::kMissingInRun);
  EXPECT_EQ(d[2].status, tr::DiffStatus::kMissingInGolden);
}

TEST(DiffDirs, UnparseableTraceIsBadInputWithPosition) {
  const auto root = tr::testing::scratch_dir();
  write_run(root / "golden", false);
  write_run(root / "run", false);
  tr::write_file_atomic(
      root / "run" / "joints.csv",
      "# skinsim signal trace v1\n# types: int,real\ntime_ns,theta1_rad\n0,1\n1,x\n");
  try {
    tr::diff_dirs(root / "golden", root / "run", {});
    FAIL();
  } catch (const skinsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joints.csv:5:3:"), std::string::npos) << e.what();
  }
}
