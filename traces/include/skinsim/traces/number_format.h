// Locale-independent, round-trippable number text for every trace file: the shortest
// decimal string that parses back to the identical double (std::to_chars), so the same
// values always give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace skinsim::traces {

// Shortest round-trip text of `v` ("0.1", "1e-07", "-0", "nan", "inf", "-inf").
std::string format_double(double v);
// Appends format_double(v) to `out` without a temporary string.
void append_double(std::string& out, double v);
// Decimal text of an integer.
std::string format_int(std::int64_t v);
// Appends format_int(v) to `out` (no temporary string).
void append_int(std::string& out, std::int64_t v);
// Parses a whole field as a double (accepts what format_double writes); false if invalid.
bool parse_double(std::string_view text, double& out);
// Parses a whole field as a signed 64-bit integer; false if invalid or out of range.
bool parse_int(std::string_view text, std::int64_t& out);

}  // namespace skinsim::traces
