// The event trace: one line per dispatched event, in dispatch order.
//
//   # skinsim event trace v1
//   # time_ns priority owner name sequence scheduled_at_ns [key=value ...]
//   1600000 2 planner step 17 0 mode=free q1_rad=0.25
//
// Fields are separated by one space. time_ns is when the event ran, scheduled_at_ns when
// it was put on the queue, sequence the kernel's insertion counter (its tie-break), all
// integers. owner and name are tokens (no white space, no '='); payload values are tokens
// too, numbers written in shortest round-trip form. Payload keys keep the order given.
//
// The compact form (v2, EventTraceOptions::compact) holds the same records in fewer bytes,
// each line relative to the one before (so gzip finds the repeats):
//
//   # skinsim event trace v2
//   # dt_ns priority owner name dsequence dscheduled_ns [key=value ...]
//   1600000 2 planner .step 17 -1600000 mode=free q1_rad=0.25
//
// dt_ns = time_ns - the previous line's time_ns, dsequence = sequence - the previous
// line's sequence, dscheduled_ns = scheduled_at_ns - the previous line's time_ns (before
// the first line all three are 0); a name that begins with "owner." is written without
// the owner (".step"). The reader takes either form and gives the same records.
//
// The scheduler's observer feeds an EventSink; traces does not depend on the scheduler.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/traces/atomic_file.h"

namespace skinsim::traces {

struct EventRecord {
  std::int64_t time_ns = 0;
  int priority = 0;
  std::string owner;
  std::string name;
  std::uint64_t sequence = 0;
  std::int64_t scheduled_at_ns = 0;
  std::vector<std::pair<std::string, std::string>> payload;

  // Payload helpers (values formatted as the trace stores them).
  EventRecord& add(std::string key, std::string_view value);
  EventRecord& add(std::string key, double value);
  EventRecord& add(std::string key, std::int64_t value);
  EventRecord& add(std::string key, int value) {
    return add(std::move(key), static_cast<std::int64_t>(value));
  }
  bool operator==(const EventRecord&) const = default;
};

// Receives every dispatched event, in dispatch order.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void on_event(const EventRecord& event) = 0;
};

// Keeps the events in memory (tests, and runs that post-process them).
class EventBuffer : public EventSink {
 public:
  void on_event(const EventRecord& event) override { events.push_back(event); }
  std::vector<EventRecord> events;
};

struct EventTraceOptions {
  bool compact = false;  // the v2 lines above
  FileOptions file;      // gzip, writer thread
};

// Streams events to a file, which appears (atomically) at finish(); with a writer thread
// the lines are formatted there from binary records (the same bytes). Throws
// skinsim::InputError for a token with white space or '=' or a time that goes backwards
// (and, compact, a name beginning with '.').
class EventTraceWriter : public EventSink {
 public:
  explicit EventTraceWriter(const std::filesystem::path& file, EventTraceOptions options = {});
  ~EventTraceWriter() override;  // without finish() the file is discarded
  void on_event(const EventRecord& event) override;
  // An event without payload whose owner and name come with ids (small numbers: a
  // kernel's OwnerId and NameId) that always name the same texts: each pair is checked and
  // handed to the writer thread once. The same line as on_event of the same record.
  void on_event(std::int64_t time_ns, int priority, std::uint32_t owner_id, std::string_view owner,
                std::uint32_t name_id, std::string_view name, std::uint64_t sequence,
                std::int64_t scheduled_at_ns);
  void finish();
  std::size_t count() const { return count_; }

 private:
  struct Formatter;
  void post_records();  // the pending records to the writer thread, formatted there
  void check_order(std::int64_t time_ns, std::string_view owner, std::string_view name) const;
  void check_pair(const EventRecord& event);  // throws for a bad token

  std::unique_ptr<AtomicFile> file_;
  bool compact_ = false;
  std::size_t count_ = 0;
  std::int64_t last_time_ns_ = 0;
  std::uint64_t last_sequence_ = 0;
  std::string line_;
  std::string checked_owner_, checked_name_;  // the last tokens found valid
  // By owner id and name id, 1 + the pair's number on the writer thread (0: not seen yet).
  std::vector<std::vector<std::uint32_t>> pair_numbers_;
  std::uint32_t pairs_ = 0;
  EventRecord scratch_;  // on_event by ids without a writer thread
  // With a writer thread (FileOptions::writer): the events as binary records, batched.
  BackgroundWriter* writer_ = nullptr;
  std::string records_;
  std::unique_ptr<Formatter> formatter_;
};

// One event as a line (without '\n').
std::string format_event(const EventRecord& e);
// Parses an event trace (v1 or v2); errors are "ORIGIN:LINE:COL: message"
// (skinsim::InputError). read_event_trace inflates gzip content and reads FILE.gz when only
// that exists (gzip.h).
std::vector<EventRecord> parse_event_trace(std::string_view text, const std::string& origin);
std::vector<EventRecord> read_event_trace(const std::filesystem::path& file);
// The whole file text for a list of events (header + lines).
std::string format_event_trace(const std::vector<EventRecord>& events);

}  // namespace skinsim::traces
