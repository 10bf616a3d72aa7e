// JSON files with a fixed byte layout: keys sorted (nlohmann::json's default std::map
// objects), two-space indent, shortest round-trip doubles, a final newline. NaN and
// infinities are not valid JSON and are rejected rather than written as null (a writer
// that means "none" writes null itself); invalid UTF-8 in a string is written as U+FFFD.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace skinsim::traces {

// The canonical text of `j` (throws skinsim::InputError on a non-finite number).
std::string json_text(const nlohmann::json& j);
// The same for an object that keeps its keys in insertion order.
std::string json_text(const nlohmann::ordered_json& j);
// Writes json_text(j) atomically to `file`.
void write_json_file(const std::filesystem::path& file, const nlohmann::json& j);
// Reads a JSON file; throws skinsim::InputError with the parser's message and position.
nlohmann::json read_json_file(const std::filesystem::path& file);

}  // namespace skinsim::traces
