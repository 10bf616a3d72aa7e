// SHA-256 (OpenSSL EVP) of strings and files, and the hash of a run's traces.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace skinsim::traces {

// Lower-case hex SHA-256 of `bytes`.
std::string sha256_hex(std::string_view bytes);
// Lower-case hex SHA-256 of a file's bytes; throws skinsim::InputError if unreadable.
std::string sha256_file(const std::filesystem::path& file);

// The trace files of a run folder: every regular file (recursively) whose name ends in
// .csv, .events or .vcd, or one of those with .gz (compressed, gzip.h), as '/'-separated
// relative paths sorted bytewise. Plots, the summary and other files are not traces. A
// compressed file is hashed as stored (its bytes are fixed: gzip.h).
std::vector<std::string> trace_files(const std::filesystem::path& dir);
// True if a relative path names a trace file by the rule above.
bool is_trace_file(std::string_view relative_path);

// The digest of `file` as an AtomicFile with FileOptions::hash wrote it, noted at its
// commit with the file's size and modification time: trace_sha256 takes it (once) instead
// of reading the file back while both are unchanged, and reads the file otherwise.
void note_written_sha256(const std::filesystem::path& file, std::string hex);

// SHA-256 over the trace files of `dir` in trace_files() order: the hash of the text
// "<sha256 of file>  <relative path>\n" for each file, i.e. what
//   cd DIR && sha256sum $(LC_ALL=C sorted trace files) | sha256sum
// prints. Throws skinsim::InputError if a file cannot be read.
std::string trace_sha256(const std::filesystem::path& dir);
// The same over an explicit list of relative paths (taken in the order given).
std::string trace_sha256(const std::filesystem::path& dir, const std::vector<std::string>& files);

}  // namespace skinsim::traces
