// The study runner (see runner.h): output folder and resume, local threads, MPI ranks,
// final outputs.
#include "skinsim/sweep/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "case_store.h"
#include "outputs.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/sweep/cases.h"
#include "skinsim/sweep/mpi.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/json_io.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::sweep {
namespace {

namespace fs = std::filesystem;
using detail::CaseRecord;

// Messages between the ranks: records and errors of finished cases, a worker's request for
// a case and rank 0's answer (an index, or empty: no more), a rank's last message, rank 0's
// failure to prepare DIR, and the record of a case a rank computed before it could ask.
constexpr int kTagRecord = 1, kTagError = 2, kTagRequest = 3, kTagAssign = 4, kTagDone = 5,
              kTagSetupFailed = 6, kTagEarlyRecord = 7;
// Written into DIR when a signal stopped the study: where it stopped (docs/studies.md).
constexpr const char* kIncompleteFile = "incomplete.json";

// After SIGINT/SIGTERM: records where the study stopped, then throws Interrupted.
[[noreturn]] void stop_interrupted(const Study& s, const RunnerOptions& o, std::size_t finished,
                                   std::size_t total) {
  const int sig = interrupt_signal();
  nlohmann::json j;
  j["format"] = "skinsim-study-incomplete-v1";
  j["study"] = s.name;
  j["stopped_by"] = signal_name(sig);
  j["cases"] = total;
  j["finished_cases"] = finished;
  j["resume"] = "run the same skinsim study command again; finished cases are kept in cases/";
  try {
    traces::write_json_file(o.out_dir / kIncompleteFile, j);
  } catch (const std::exception&) {
    // the finished cases are kept whether or not the note could be written
  }
  throw Interrupted(sig, std::to_string(finished) + " of " + std::to_string(total) +
                             " cases finished and kept in " + (o.out_dir / "cases").string() +
                             " (" + kIncompleteFile + " says so); run the same command to resume");
}

// Progress on stderr: cases done of the total, the rate and the ETA from case counts.
class Progress {
 public:
  Progress(bool quiet, std::size_t total, std::size_t resumed)
      : quiet_(quiet),
        total_(total),
        done_(resumed),
        resumed_(resumed),
        start_(std::chrono::steady_clock::now()) {
    print(true);
  }
  // One more case finished (thread-safe).
  void tick() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    print(done_ == total_);
  }
  void finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!quiet_) std::fprintf(stderr, "\n");
  }

 private:
  void print(bool force) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed_s = std::chrono::duration<double>(now - start_).count();
    const std::size_t fresh = done_ - resumed_;
    const double rate = elapsed_s > 0 && fresh > 0 ? static_cast<double>(fresh) / elapsed_s : 0;
    std::fprintf(stderr, "\rskinsim study: %zu/%zu cases", done_, total_);
    if (resumed_) std::fprintf(stderr, " (%zu resumed)", resumed_);
    if (rate > 0)
      std::fprintf(stderr, ", %.3g cases/s, ETA %.0f s   ", rate,
                   static_cast<double>(total_ - done_) / rate);
    std::fflush(stderr);
  }
  std::mutex mutex_;
  bool quiet_;
  std::size_t total_, done_, resumed_;
  std::chrono::steady_clock::time_point start_, last_;
};

// Why a case that loads is refused by the guards of RunnerOptions, or "".
std::string case_over_limits(const Study& s, const scenario::Scenario& sc, const RunnerOptions& o) {
  if (s.kind != "run" && s.kind != "worlds" && s.kind != "timing" && s.kind != "faults") return "";
  // Kinds timing and faults write each run's traces for the timing monitors.
  const bool traced = s.kind == "timing" || s.kind == "faults";
  scheduler::CosimOptions co;
  co.held_reference = traced;
  const scheduler::RunEstimate e = scheduler::estimate_run(sc, co, traced);
  auto text = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return std::string(buf);
  };
  if (o.max_case_events > 0 && e.events > o.max_case_events)
    return "would dispatch about " + text(e.events) + " events (" + e.detail +
           "), more than the limit of " + text(o.max_case_events) + " (--max-events)";
  if (o.max_case_output_bytes > 0 && e.output_bytes > o.max_case_output_bytes)
    return "would write about " + text(e.output_bytes / 1e9) + " GB of traces (" + e.detail +
           "), more than the limit of " + text(o.max_case_output_bytes / 1e9) +
           " GB (--max-output-gb)";
  return "";
}

// Every case's scenario loads and is within the guards (checked before anything runs, on
// every rank alike).
void check_case_scenarios(const Study& s, const std::vector<Case>& cases, const RunnerOptions& o) {
  std::string problems;
  std::size_t bad = 0;
  for (const Case& c : cases) {
    const auto r = scenario::load_scenario_from_string(
        s.base_scenario_text, s.base_scenario.string(), set_strings(c.sets));
    const std::string why = r.ok() ? case_over_limits(s, r.scenario, o) : "";
    if (r.ok() && why.empty()) continue;
    if (++bad > 10) continue;
    std::string sets;
    for (const auto& [k, v] : c.sets) sets += (sets.empty() ? "" : ", ") + k + "=" + v;
    problems += "\n  case " + std::to_string(c.index) + " (" + sets +
                "): " + (r.ok() ? why : scenario::format(r.diagnostics));
  }
  if (bad)
    throw InputError(s.file + ": " + std::to_string(bad) +
                     " case(s) give a scenario that does not load or is over a limit:" + problems);
}

// Prepares DIR (see runner.h) and returns the finished cases found there.
std::vector<std::optional<CaseRecord>> prepare_dir(const Study& s, const std::string& hash,
                                                   const std::vector<Case>& cases,
                                                   const RunnerOptions& o, std::size_t& stale) {
  const fs::path dir = o.out_dir, marker = dir / "study.json";
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec))) {
    // The output folder rule (traces/output_dir.h): empty, this study's, or skinsim's.
    traces::check_output_dir(dir, traces::study_output_rule(o.force));
    const std::string made_by = traces::output_marker_command(dir);
    if (fs::exists(marker, ec) && (made_by.empty() || made_by == "study")) {
      const nlohmann::json m = traces::read_json_file(marker);
      const std::string old = m.value("study_hash", "");
      if (old != hash) {
        if (!o.force)
          throw InputError(dir.string() + " holds the results of a different study ('" +
                           m.value("study", "?") + "', hash " + old.substr(0, 12) +
                           "; this study's is " + hash.substr(0, 12) +
                           "): use --force to discard them, or another -o");
        fs::remove_all(dir / "cases");
      }
    } else if (o.resume) {
      throw InputError("--resume: " + dir.string() + " holds no study to resume");
    }
  } else if (o.resume) {
    throw InputError("--resume: " + dir.string() + " does not exist (nothing to resume)");
  }
  fs::create_directories(dir / "cases");
  traces::write_output_marker(dir, "study");
  fs::remove(dir / kIncompleteFile, ec);  // running again: no longer stopped
  nlohmann::json m;
  m["format"] = "skinsim-study-dir-v1";
  m["study"] = s.name;
  m["study_hash"] = hash;
  m["kind"] = s.kind;
  m["case_count"] = cases.size();
  traces::write_json_file(marker, m);
  std::vector<std::optional<CaseRecord>> done(cases.size());
  for (const Case& c : cases) {
    const fs::path f = detail::case_file(dir, c.index);
    if (!fs::exists(f, ec)) continue;
    std::string text;
    try {
      text = traces::read_file(f);
    } catch (const InputError&) {
    }
    auto r = detail::parse_record(text);
    if (r && r->c.index == c.index && r->c.id == c.id) {
      r->c = c;
      done[c.index] = std::move(r);
    } else {
      ++stale;
    }
  }
  return done;
}

// Hard-links (or copies) `from` to `to`.
void carry(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path());
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// Stages DIR's marker and case files plus the results, summary and plots; publishes them.
std::string write_outputs(const Study& s, const std::string& hash,
                          const std::vector<CaseRecord>& records, const RunnerOptions& o) {
  traces::OutputDir out(o.out_dir, traces::study_output_rule(o.force));
  carry(o.out_dir / "study.json", out.path("study.json"));
  for (const auto& r : records)
    carry(detail::case_file(o.out_dir, r.c.index), detail::case_file(out.staging(), r.c.index));
  out.write("study.yaml", s.source_text);
  const std::string csv = detail::results_csv(s, records);
  out.write("results.csv", csv);
  nlohmann::json summary = detail::summary_json(s, hash, records, csv, o.software_version);
  if (s.kind == "faults") out.write("campaign.md", detail::campaign_markdown(s, records));
  if (s.worlds) {
    std::vector<std::string> gallery;
    if (o.plots && traces::gnuplot_available()) {
      gallery = detail::write_gallery(s, records, out.path("gallery"), o.jobs, o.quiet);
    } else if (o.plots && !o.quiet) {
      std::fprintf(stderr, "skinsim study: gnuplot not found; gallery skipped\n");
    }
    summary["gallery"] = gallery;
  }
  summary["plots"] = nlohmann::json::array();
  if (o.plots && !s.plots.empty()) {
    if (traces::gnuplot_available()) {
      summary["plots"] = detail::write_plots(s, records, out.path("plots"));
    } else if (!o.quiet) {
      std::fprintf(stderr, "skinsim study: gnuplot not found; plots skipped\n");
    }
  }
  out.write("summary.json", traces::json_text(summary));
  out.commit();
  return summary["results_sha256"].get<std::string>();
}

// A queue of messages for rank 0 (other ranks: workers push, the MPI thread sends).
struct Outbox {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<std::pair<int, std::string>> items;  // (tag, text)
  void push(int tag, std::string text) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      items.emplace_back(tag, std::move(text));
    }
    ready.notify_one();
  }
  // The next item, waiting at most `timeout` for one.
  bool pop_for(std::pair<int, std::string>& item, std::chrono::microseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex);
    if (!ready.wait_for(lock, timeout, [&] { return !items.empty(); })) return false;
    item = std::move(items.front());
    items.pop_front();
    return true;
  }
};

// The cases rank 0 hands to this rank (other ranks: the MPI thread pushes, workers pop).
struct Inbox {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<std::optional<std::size_t>> items;  // a case index, or none: no more
  bool closed = false;
  void push(std::optional<std::size_t> index) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      items.push_back(index);
    }
    ready.notify_one();
  }
  // No more cases for anyone (rank 0 failed to prepare DIR).
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      closed = true;
    }
    ready.notify_all();
  }
  std::optional<std::size_t> pop() {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return !items.empty() || closed; });
    if (items.empty()) return std::nullopt;
    auto index = items.front();
    items.pop_front();
    return index;
  }
};

// An error as text for rank 0, its kind first ('I'nput, 'N'umerical, 'O'ther) so that
// rank 0 exits alike, and back.
std::string error_text(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return std::string("I") + e.what();
  } catch (const NumericalError& e) {
    return std::string("N") + e.what();
  } catch (const std::exception& e) {
    return std::string("O") + e.what();
  } catch (...) {
  }
  return "Oerror";
}
std::exception_ptr error_from_text(int source, const std::string& text) {
  const char kind = text.empty() ? 'O' : text[0];
  const std::string what =
      "rank " + std::to_string(source) + ": " + (text.empty() ? "" : text.substr(1));
  if (kind == 'I') return std::make_exception_ptr(InputError(what));
  if (kind == 'N') return std::make_exception_ptr(NumericalError("study case", 0.0, what));
  return std::make_exception_ptr(std::runtime_error(what));
}

}  // namespace

StudyRunResult run_study(const Study& s, const RunnerOptions& o) {
  const bool mpi = o.mpi && o.mpi->active() && o.mpi->size() > 1;
  const int rank = mpi ? o.mpi->rank() : 0, size = mpi ? o.mpi->size() : 1;
  StudyRunResult result;
  result.rank0 = rank == 0;
  const std::vector<Case> cases = enumerate_cases(s);
  result.cases = cases.size();
  result.study_hash = study_hash(s);
  const CaseEvaluator evaluate = o.evaluator ? o.evaluator : evaluator_for(s.kind);
  check_case_scenarios(s, cases, o);

  // Rank 0 prepares DIR and decides what is left; the other ranks ask it for cases one at a
  // time as their workers become free (dynamic assignment: a rank that starts late or is
  // slower takes fewer cases, and rank 0 computes from the start). Which rank computes a
  // case does not change its record, and the outputs are assembled in case order.
  std::vector<std::optional<CaseRecord>> done;
  std::vector<std::size_t> todo;
  if (rank == 0) {
    try {
      done = prepare_dir(s, result.study_hash, cases, o, result.recomputed_stale);
      for (std::size_t i = 0; i < cases.size(); ++i)
        if (!done[i]) todo.push_back(i);
    } catch (const std::exception& e) {
      if (mpi)
        for (int r = 1; r < size; ++r) o.mpi->send(r, kTagSetupFailed, e.what());
      throw InputError(e.what());
    }
    result.resumed = cases.size() - todo.size();
    if (!o.quiet && result.recomputed_stale)
      std::fprintf(stderr, "skinsim study: %zu case file(s) in %s do not match; recomputing them\n",
                   result.recomputed_stale, o.out_dir.string().c_str());
  }

  std::unique_ptr<Progress> progress;
  if (rank == 0)
    progress = std::make_unique<Progress>(o.quiet || !o.progress, cases.size(), result.resumed);
  std::mutex mutex;  // guards done, first_error
  std::exception_ptr first_error;
  std::atomic<bool> stop{false};
  std::size_t next = 0;  // rank 0: the next position in todo (guarded by queue_mutex)
  std::atomic<std::size_t> computed{0};
  Outbox outbox;
  Inbox inbox;

  // Kind faults: every case is compared with the base scenario's own run.
  std::optional<scenario::Scenario> baseline;
  if (s.kind == "faults") {
    baseline = scenario::load_scenario_from_string(s.base_scenario_text, s.base_scenario.string(),
                                                   set_strings(cases.front().sets))
                   .scenario;
    if (s.fidelity) baseline->sim.fidelity = *s.fidelity;
  }
  // Evaluates one case into its record.
  auto evaluate_case = [&](std::size_t index) {
    const Case& c = cases[index];
    CaseInput in;
    in.index = c.index;
    in.seed = c.seed;
    in.sets = c.sets;
    in.shuffle = s.shuffle;
    in.stall_timeout_s = o.stall_timeout_s;
    if (c.world) in.world = WorldCase{s.worlds->params, s.worlds->seed, *c.world};
    in.scenario = scenario::load_scenario_from_string(s.base_scenario_text,
                                                      s.base_scenario.string(), set_strings(c.sets))
                      .scenario;
    if (s.fidelity) in.scenario.sim.fidelity = *s.fidelity;
    in.baseline = baseline;
    if (baseline && c.index > 0)
      in.change = CampaignChange{s.campaign[c.index - 1].name, s.campaign[c.index - 1].fault};
    return CaseRecord{c, evaluate(in)};
  };
  // Rank 0: saves a finished record (from any thread).
  auto save = [&](CaseRecord r) {
    detail::write_record(o.out_dir, r);
    const std::size_t index = r.c.index;
    {
      std::lock_guard<std::mutex> lock(mutex);
      done[index] = std::move(r);
    }
    progress->tick();
  };
  // Rank 0: which cases are finished or handed out (guarded by queue_mutex with `next`).
  std::mutex queue_mutex;
  std::vector<char> claimed(cases.size(), 0);
  for (std::size_t i = 0; i < done.size(); ++i) claimed[i] = done[i].has_value();
  // Rank 0: the next case left, in case order, to whichever worker (a thread of its own or
  // of another rank) asks first; none once stopped or when all are handed out.
  auto take_next = [&]() -> std::optional<std::size_t> {
    if (stop || interrupt_signal()) return std::nullopt;
    std::lock_guard<std::mutex> lock(queue_mutex);
    while (next < todo.size() && claimed[todo[next]]) ++next;
    if (next >= todo.size()) return std::nullopt;
    claimed[todo[next]] = 1;
    return todo[next++];
  };
  // Rank 0: claims a case another rank computed before it could ask; false when it is
  // finished or handed out already (the record is then dropped: the same bytes either way).
  auto claim = [&](std::size_t index) {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (claimed[index]) return false;
    claimed[index] = 1;
    return true;
  };
  // A worker's next case: from the queue on rank 0, by asking rank 0 elsewhere.
  auto next_case = [&]() -> std::optional<std::size_t> {
    if (rank == 0) return take_next();
    outbox.push(kTagRequest, "");
    return inbox.pop();
  };
  // Computes one case and saves it (rank 0) or sends it with `tag`; false after an error.
  auto compute = [&](std::size_t index, int tag) {
    try {
      CaseRecord r = evaluate_case(index);
      if (rank == 0)
        save(std::move(r));
      else
        outbox.push(tag, detail::record_text(r));
      const std::size_t n = ++computed;
      if (o.stop_after && n >= *o.stop_after) stop = true;
      return true;
    } catch (...) {
      const std::exception_ptr error = std::current_exception();
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!first_error) first_error = error;
      }
      stop = true;
      // Rank 0 stops handing out cases at once.
      if (rank != 0) outbox.push(kTagError, error_text(error));
      return false;
    }
  };
  // `early`: a case to compute before asking (another rank's first thread, while MPI_Init
  // runs: rank 0 hands cases out from the front, so the early ones are taken from the back).
  auto worker = [&](std::optional<std::size_t> early) {
    if (early && !stop && !interrupt_signal() && !compute(*early, kTagEarlyRecord)) return;
    while (!stop && !interrupt_signal()) {
      const std::optional<std::size_t> index = next_case();
      if (!index || stop || interrupt_signal()) break;
      if (!compute(*index, kTagRecord)) break;
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  // Other ranks do not know how many cases are left: at most all of them.
  const std::size_t work = rank == 0 ? todo.size() : cases.size();
  const std::size_t threads =
      std::max<std::size_t>(1, std::min<std::size_t>(o.jobs ? o.jobs : hw, work));
  std::vector<std::thread> pool;
  // Rank r > 0 computes case n - r first, unasked, when the study has at least two cases
  // per rank (a case rank 0 reaches first, or finished before a resume, is computed twice).
  const bool early = mpi && rank != 0 && cases.size() >= 2 * static_cast<std::size_t>(size);
  if (!mpi && threads == 1) {
    worker(std::nullopt);  // no thread needed
  } else {
    for (std::size_t t = 0; t < threads; ++t)
      pool.emplace_back(
          worker, t == 0 && early ? std::optional<std::size_t>(cases.size() - rank) : std::nullopt);
  }
  // MPI_Init (about 0.35 s of wall time) only now: rank 0's workers are computing already.
  if (mpi) o.mpi->start();

  if (mpi && rank != 0) {
    // This thread alone talks to rank 0: it forwards the workers' requests, records and
    // errors, and hands rank 0's answers to the workers; the last message says this rank's
    // workers have all ended.
    std::thread closer([&] {
      for (auto& t : pool) t.join();
      outbox.push(kTagDone, "");
    });
    std::size_t sent = 0, awaited = 0;  // records sent, answers still to come
    bool setup_failed = false;
    for (;;) {
      std::pair<int, std::string> item;
      // Poll rank 0 often while a worker waits for its answer, rarely otherwise.
      const auto wait = std::chrono::microseconds(awaited > 0 ? 200 : 10000);
      if (outbox.pop_for(item, wait)) {
        const auto [tag, text] = item;
        if (tag == kTagDone) {
          if (!setup_failed) o.mpi->send(0, kTagDone, "");
          break;
        }
        if (setup_failed) continue;  // rank 0 has given up: nothing more to tell it
        o.mpi->send(0, tag, text);
        if (tag == kTagRecord || tag == kTagEarlyRecord) ++sent;
        if (tag == kTagRequest) ++awaited;
        continue;
      }
      int source = 0, tag = 0;
      std::string text;
      while (o.mpi->try_receive(0, source, tag, text)) {
        if (tag == kTagAssign) {
          if (awaited > 0) --awaited;
          inbox.push(text.empty() ? std::nullopt : std::optional<std::size_t>(std::stoull(text)));
        } else if (tag == kTagSetupFailed) {
          setup_failed = true;
          inbox.close();
        }
      }
    }
    closer.join();
    result.computed = sent;
    if (setup_failed) throw InputError("rank 0 could not prepare the output folder");
    if (first_error) std::rethrow_exception(first_error);
    return result;
  }

  if (mpi) {
    // Rank 0's main thread answers the other ranks' requests and saves their records while
    // its own threads compute, until every rank has said it is done.
    int ranks_left = size - 1;
    std::exception_ptr remote_error;
    result.computed_per_rank.assign(static_cast<std::size_t>(size), 0);
    while (ranks_left > 0) {
      int source = 0, tag = 0;
      std::string text;
      o.mpi->receive_any(source, tag, text);
      if (tag == kTagRequest) {
        const std::optional<std::size_t> index = take_next();
        o.mpi->send(source, kTagAssign, index ? std::to_string(*index) : "");
      } else if (tag == kTagRecord || tag == kTagEarlyRecord) {
        auto r = detail::parse_record(text);
        if (!r || r->c.index >= cases.size() || r->c.id != cases[r->c.index].id) {
          if (!remote_error)
            remote_error = std::make_exception_ptr(std::runtime_error(
                "rank " + std::to_string(source) + " sent a malformed case record"));
          stop = true;
          continue;
        }
        if (tag == kTagEarlyRecord && !claim(r->c.index)) continue;
        r->c = cases[r->c.index];
        save(std::move(*r));
        ++result.computed_per_rank[static_cast<std::size_t>(source)];
        const std::size_t n = ++computed;
        if (o.stop_after && n >= *o.stop_after) stop = true;
      } else if (tag == kTagError) {
        if (!remote_error) remote_error = error_from_text(source, text);
        stop = true;
      } else if (tag == kTagDone) {
        --ranks_left;
      }
    }
    for (auto& t : pool) t.join();
    std::size_t remote = 0;
    for (std::size_t n : result.computed_per_rank) remote += n;
    result.computed_per_rank[0] = computed - remote;  // the rest by rank 0's own threads
    if (remote_error && !first_error) first_error = remote_error;
  } else {
    for (auto& t : pool) t.join();
  }
  progress->finish();
  result.computed = computed;
  if (interrupt_signal()) {
    std::size_t finished = 0;
    for (const auto& d : done) finished += d.has_value();
    stop_interrupted(s, o, finished, cases.size());
  }
  if (first_error) std::rethrow_exception(first_error);
  if (o.stop_after && result.resumed + result.computed < cases.size()) {
    result.interrupted = true;
    return result;
  }
  std::vector<CaseRecord> records;
  for (auto& d : done) {
    if (!d) throw std::logic_error("study runner: a case is missing at the end");
    records.push_back(std::move(*d));
  }
  result.results_sha256 = write_outputs(s, result.study_hash, records, o);
  return result;
}

}  // namespace skinsim::sweep
