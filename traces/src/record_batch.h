// Binary records batched on the simulation thread and turned into text on the writer thread
// (the event trace, the signal traces and the VCD with a BackgroundWriter): native layout,
// never stored, so the simulation thread only copies numbers and the formatting runs on
// the second core.
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/background_writer.h"

namespace skinsim::traces::detail {

// About 64 KiB per job: few enough posts, small enough to keep both threads busy.
constexpr std::size_t kRecordBatchBytes = 1 << 16;

template <class T>
void put_raw(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
inline void put_text(std::string& out, std::string_view t) {
  put_raw(out, static_cast<std::uint32_t>(t.size()));
  out.append(t);
}
template <class T>
T get_raw(std::string_view& in) {
  T v;
  std::memcpy(&v, in.data(), sizeof v);
  in.remove_prefix(sizeof v);
  return v;
}
inline std::string_view get_text(std::string_view& in) {
  const auto n = get_raw<std::uint32_t>(in);
  const std::string_view t = in.substr(0, n);
  in.remove_prefix(n);
  return t;
}

// Moves the batch `records` (left empty, its capacity renewed) into a job on `writer` that
// calls format(records) there; the job must write through file.write_on_writer. An
// exception in format (out of memory) fails the file's commit() instead of escaping.
template <class Format>
void post_records(BackgroundWriter& writer, AtomicFile& file, std::string& records, Format format) {
  if (records.empty()) return;
  auto batch = std::make_shared<std::string>(std::move(records));
  records = std::string();
  records.reserve(kRecordBatchBytes + 4096);
  writer.post([batch, file = &file, format = std::move(format)]() mutable {
    try {
      format(std::string_view(*batch));
    } catch (...) {
      file->set_write_failed();
    }
  });
}

}  // namespace skinsim::traces::detail
