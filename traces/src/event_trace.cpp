// Event trace writer and reader.
#include "skinsim/traces/event_trace.h"

#include <cstring>
#include <deque>
#include <memory>

#include "record_batch.h"
#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/text_lines.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
constexpr std::string_view kMagic = "# skinsim event trace v1";
constexpr std::string_view kColumns =
    "# time_ns priority owner name sequence scheduled_at_ns [key=value ...]";
constexpr std::string_view kMagicV2 = "# skinsim event trace v2";
constexpr std::string_view kColumnsV2 =
    "# dt_ns priority owner name dsequence dscheduled_ns [key=value ...]";

// No white space, no '=', not empty.
bool is_event_token(std::string_view s) {
  if (s.empty()) return false;
  for (unsigned char c : s) {
    if (c <= ' ' || c == '=' || c == 127) return false;
  }
  return true;
}

void check_event(const EventRecord& e) {
  auto bad = [&](const std::string& what) {
    return skinsim::InputError("event " + e.owner + "/" + e.name + " at " +
                               std::to_string(e.time_ns) + " ns: " + what);
  };
  if (!is_event_token(e.owner)) throw bad("bad owner token '" + e.owner + "'");
  if (!is_event_token(e.name)) throw bad("bad name token '" + e.name + "'");
  for (const auto& [k, v] : e.payload) {
    if (!is_event_token(k)) throw bad("bad payload key '" + k + "'");
    if (!is_event_token(v)) throw bad("bad payload value '" + v + "' for " + k);
  }
}

std::string header(bool compact = false) {
  std::string s(compact ? kMagicV2 : kMagic);
  s += '\n';
  s += compact ? kColumnsV2 : kColumns;
  s += '\n';
  return s;
}

bool owner_prefixed(std::string_view owner, std::string_view name) {
  return name.size() > owner.size() + 1 && name.compare(0, owner.size(), owner) == 0 &&
         name[owner.size()] == '.';
}
}  // namespace

EventRecord& EventRecord::add(std::string key, std::string_view value) {
  payload.emplace_back(std::move(key), std::string(value));
  return *this;
}
EventRecord& EventRecord::add(std::string key, double value) {
  payload.emplace_back(std::move(key), format_double(value));
  return *this;
}
EventRecord& EventRecord::add(std::string key, std::int64_t value) {
  payload.emplace_back(std::move(key), format_int(value));
  return *this;
}

std::string format_event(const EventRecord& e) {
  std::string s = format_int(e.time_ns);
  s += ' ' + format_int(e.priority) + ' ' + e.owner + ' ' + e.name + ' ' +
       std::to_string(e.sequence) + ' ' + format_int(e.scheduled_at_ns);
  for (const auto& [k, v] : e.payload) s += ' ' + k + '=' + v;
  return s;
}

namespace {
// One event's line (with '\n') appended to `l`: v2 (compact) relative to the previous
// event's time and sequence, or v1.
void append_line(std::string& l, bool compact, std::int64_t time_ns, int priority,
                 std::string_view owner, std::string_view name, std::uint64_t sequence,
                 std::int64_t scheduled_at_ns, std::int64_t last_time_ns,
                 std::uint64_t last_sequence) {
  if (compact) {
    append_int(l, time_ns - last_time_ns);
    l += ' ';
    append_int(l, priority);
    l += ' ';
    l += owner;
    l += ' ';
    if (owner_prefixed(owner, name))
      l += name.substr(owner.size());
    else
      l += name;
    l += ' ';
    append_int(l, static_cast<std::int64_t>(sequence - last_sequence));
    l += ' ';
    append_int(l, scheduled_at_ns - last_time_ns);
  } else {
    append_int(l, time_ns);
    l += ' ';
    append_int(l, priority);
    l += ' ';
    l += owner;
    l += ' ';
    l += name;
    l += ' ';
    append_int(l, static_cast<std::int64_t>(sequence));
    l += ' ';
    append_int(l, scheduled_at_ns);
  }
}

using detail::get_raw;
using detail::get_text;
using detail::kRecordBatchBytes;
using detail::put_raw;
using detail::put_text;
// A record's pair field: the owner and name texts follow (kInlinePair), the texts follow and
// are the next numbered pair (kNewPair), or the number of a pair said before.
constexpr std::uint32_t kInlinePair = 0xffffffffu;
constexpr std::uint32_t kNewPair = 0xfffffffeu;
}  // namespace

// The lines' state on the writer thread: only its jobs touch it.
struct EventTraceWriter::Formatter {
  std::int64_t last_time_ns = 0;
  std::uint64_t last_sequence = 0;
  std::string line;
  std::deque<std::pair<std::string, std::string>> pairs;  // by number, as kNewPair said
};

EventTraceWriter::EventTraceWriter(const fs::path& file, EventTraceOptions options)
    : file_(std::make_unique<AtomicFile>(file, options.file)), compact_(options.compact) {
  file_->write(header(compact_));
  // With a writer thread the lines are formatted there, from binary records.
  if (options.file.writer) {
    writer_ = options.file.writer;
    formatter_ = std::make_unique<Formatter>();
    records_.reserve(kRecordBatchBytes + 4096);
  }
}

EventTraceWriter::~EventTraceWriter() {
  if (writer_) writer_->drain();  // its jobs use formatter_ and file_
}

void EventTraceWriter::check_pair(const EventRecord& event) {
  check_event(event);
  if (compact_ && event.name[0] == '.')
    throw skinsim::InputError("event " + event.owner + "/" + event.name +
                              ": a name beginning with '.' has no compact form");
}

void EventTraceWriter::check_order(std::int64_t time_ns, std::string_view owner,
                                   std::string_view name) const {
  if (count_ > 0 && time_ns < last_time_ns_) {
    throw skinsim::InputError(file_->target().string() + ": event " + std::string(owner) + "/" +
                              std::string(name) + " at " + std::to_string(time_ns) +
                              " ns is earlier than the previous one");
  }
}

void EventTraceWriter::on_event(const EventRecord& event) {
  if (!file_) throw skinsim::InputError("event trace already finished");
  // The kernel's tokens repeat: check a pair once until it changes.
  if (!event.payload.empty() || event.owner != checked_owner_ || event.name != checked_name_) {
    check_pair(event);
    checked_owner_ = event.owner;
    checked_name_ = event.name;
  }
  check_order(event.time_ns, event.owner, event.name);
  if (writer_) {
    std::string& r = records_;
    put_raw(r, event.time_ns);
    put_raw(r, event.priority);
    put_raw(r, event.sequence);
    put_raw(r, event.scheduled_at_ns);
    put_raw(r, kInlinePair);
    put_text(r, event.owner);
    put_text(r, event.name);
    put_raw(r, static_cast<std::uint32_t>(event.payload.size()));
    for (const auto& [k, v] : event.payload) {
      put_text(r, k);
      put_text(r, v);
    }
    if (records_.size() >= kRecordBatchBytes) post_records();
  } else {
    std::string& l = line_;
    l.clear();
    append_line(l, compact_, event.time_ns, event.priority, event.owner, event.name, event.sequence,
                event.scheduled_at_ns, last_time_ns_, last_sequence_);
    for (const auto& [k, v] : event.payload) {
      l += ' ';
      l += k;
      l += '=';
      l += v;
    }
    l += '\n';
    file_->write(l);
  }
  last_time_ns_ = event.time_ns;
  last_sequence_ = event.sequence;
  ++count_;
}

void EventTraceWriter::on_event(std::int64_t time_ns, int priority, std::uint32_t owner_id,
                                std::string_view owner, std::uint32_t name_id,
                                std::string_view name, std::uint64_t sequence,
                                std::int64_t scheduled_at_ns) {
  if (!writer_) {  // lines made here: as a record
    scratch_.time_ns = time_ns;
    scratch_.priority = priority;
    scratch_.owner.assign(owner);
    scratch_.name.assign(name);
    scratch_.sequence = sequence;
    scratch_.scheduled_at_ns = scheduled_at_ns;
    on_event(scratch_);
    return;
  }
  if (!file_) throw skinsim::InputError("event trace already finished");
  if (owner_id >= pair_numbers_.size()) pair_numbers_.resize(owner_id + 1);
  std::vector<std::uint32_t>& by_name = pair_numbers_[owner_id];
  if (name_id >= by_name.size()) by_name.resize(name_id + 1, 0);
  const bool new_pair = by_name[name_id] == 0;
  if (new_pair) {  // checked once, before it is numbered
    scratch_.owner.assign(owner);
    scratch_.name.assign(name);
    check_pair(scratch_);
  }
  check_order(time_ns, owner, name);
  if (new_pair) by_name[name_id] = ++pairs_;
  std::string& r = records_;
  put_raw(r, time_ns);
  put_raw(r, priority);
  put_raw(r, sequence);
  put_raw(r, scheduled_at_ns);
  if (new_pair) {
    put_raw(r, kNewPair);
    put_text(r, owner);
    put_text(r, name);
  } else {
    put_raw(r, by_name[name_id] - 1);
  }
  put_raw(r, std::uint32_t{0});  // no payload
  if (records_.size() >= kRecordBatchBytes) post_records();
  last_time_ns_ = time_ns;
  last_sequence_ = sequence;
  ++count_;
}

void EventTraceWriter::post_records() {
  detail::post_records(
      *writer_, *file_, records_,
      [f = formatter_.get(), file = file_.get(), compact = compact_](std::string_view in) {
        std::string& l = f->line;
        while (!in.empty()) {
          const auto time_ns = get_raw<std::int64_t>(in);
          const auto priority = get_raw<int>(in);
          const auto sequence = get_raw<std::uint64_t>(in);
          const auto scheduled_at_ns = get_raw<std::int64_t>(in);
          const auto pair = get_raw<std::uint32_t>(in);
          std::string_view owner, name;
          if (pair == kInlinePair || pair == kNewPair) {
            owner = get_text(in);
            name = get_text(in);
            if (pair == kNewPair) f->pairs.emplace_back(owner, name);
          } else {
            owner = f->pairs[pair].first;
            name = f->pairs[pair].second;
          }
          l.clear();
          append_line(l, compact, time_ns, priority, owner, name, sequence, scheduled_at_ns,
                      f->last_time_ns, f->last_sequence);
          for (auto n = get_raw<std::uint32_t>(in); n > 0; --n) {
            l += ' ';
            l += get_text(in);
            l += '=';
            l += get_text(in);
          }
          l += '\n';
          file->write_on_writer(l);  // the same chunks as write() of the same lines
          f->last_time_ns = time_ns;
          f->last_sequence = sequence;
        }
      });
}

void EventTraceWriter::finish() {
  if (!file_) return;
  if (writer_) {
    post_records();
    writer_->drain();  // every line in the file's buffer before commit() reads it
  }
  file_->commit();
  file_.reset();
}

std::vector<EventRecord> parse_event_trace(std::string_view text, const std::string& origin) {
  LineReader lines(text, origin);
  std::vector<EventRecord> events;
  std::string_view line;
  bool first = true, compact = false;
  std::int64_t last_time = 0, last_sequence = 0;
  while (lines.next(line)) {
    if (first) {
      compact = line == kMagicV2;
      first = false;
    }
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line, ' ');
    std::vector<std::size_t> col(f.size());
    for (std::size_t i = 0, c = 1; i < f.size(); ++i) {
      col[i] = c;
      c += f[i].size() + 1;
    }
    if (f.size() < 6)
      throw lines.error(1, "an event needs 6 fields, found " + std::to_string(f.size()));
    EventRecord e;
    std::int64_t v = 0;
    if (!compact && !parse_int(f[0], e.time_ns))
      throw lines.error(col[0], "time_ns is not an integer");
    if (!parse_int(f[1], v) || v < INT32_MIN || v > INT32_MAX)
      throw lines.error(col[1], "bad priority");
    e.priority = static_cast<int>(v);
    if (!is_event_token(f[2])) throw lines.error(col[2], "bad owner");
    e.owner = f[2];
    if (!is_event_token(f[3])) throw lines.error(col[3], "bad name");
    if (compact && f[3][0] == '.') {
      if (f[3].size() < 2) throw lines.error(col[3], "bad name");
      e.name = e.owner;
      e.name += f[3];
    } else {
      e.name = f[3];
    }
    if (compact) {
      std::int64_t dt = 0, dseq = 0, dsched = 0;
      if (!parse_int(f[0], dt) || dt < 0)
        throw lines.error(col[0], "dt_ns is not a non-negative integer");
      e.time_ns = last_time + dt;
      if (!parse_int(f[4], dseq) || last_sequence + dseq < 0)
        throw lines.error(col[4], "bad dsequence");
      v = last_sequence + dseq;
      if (!parse_int(f[5], dsched)) throw lines.error(col[5], "dscheduled_ns is not an integer");
      e.scheduled_at_ns = last_time + dsched;
      last_time = e.time_ns;
      last_sequence = v;
    } else {
      if (!parse_int(f[4], v) || v < 0) throw lines.error(col[4], "bad sequence");
      if (!parse_int(f[5], e.scheduled_at_ns))
        throw lines.error(col[5], "scheduled_at_ns is not an integer");
    }
    e.sequence = static_cast<std::uint64_t>(v);
    for (std::size_t i = 6; i < f.size(); ++i) {
      const std::size_t eq = f[i].find('=');
      if (eq == std::string_view::npos || eq == 0 || eq + 1 == f[i].size()) {
        throw lines.error(col[i], "payload field must be key=value");
      }
      const auto value = f[i].substr(eq + 1);
      if (value.find('=') != std::string_view::npos)
        throw lines.error(col[i] + eq + 1, "'=' in a payload value");
      e.payload.emplace_back(std::string(f[i].substr(0, eq)), std::string(value));
    }
    if (!events.empty() && e.time_ns < events.back().time_ns)
      throw lines.error(col[0], "time goes backwards");
    events.push_back(std::move(e));
  }
  return events;
}

std::vector<EventRecord> read_event_trace(const fs::path& file) {
  return parse_event_trace(read_trace_text(file), file.string());
}

std::string format_event_trace(const std::vector<EventRecord>& events) {
  std::string s = header();
  for (const auto& e : events) {
    check_event(e);
    s += format_event(e);
    s += '\n';
  }
  return s;
}

}  // namespace skinsim::traces
