// One finished case as JSON (private to sweep/src): DIR/cases/<index>.json, written
// atomically, read back exactly (doubles round-trip; non-finite values are stored as the
// strings "nan", "inf", "-inf"). Each record carries "sha256", the SHA-256 of its canonical
// text without that field: a record edited by hand, cut short or made by another program
// does not parse, so --resume recomputes it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "skinsim/sweep/case_evaluator.h"
#include "skinsim/sweep/cases.h"

namespace skinsim::sweep::detail {

struct CaseRecord {
  Case c;
  CaseMetrics metrics;
};

// The canonical JSON text of a record.
std::string record_text(const CaseRecord& r);
// The record of `text`, or nullopt if it is not a well-formed case record.
std::optional<CaseRecord> parse_record(const std::string& text);
// DIR/cases/<index>.json
std::filesystem::path case_file(const std::filesystem::path& dir, std::size_t index);
// Writes the record atomically into DIR/cases/.
void write_record(const std::filesystem::path& dir, const CaseRecord& r);

}  // namespace skinsim::sweep::detail
