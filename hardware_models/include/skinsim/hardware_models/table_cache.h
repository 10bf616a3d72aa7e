// The disk cache of the envelope tables (envelope_tables.h): where it lives, what names a
// table in it, the file format, and the process-wide switch behind `--no-cache`.
//
// Folder: $SKINSIM_CACHE_DIR when set (set but empty: no cache), else
// $XDG_CACHE_HOME/skinsim (an absolute XDG_CACHE_HOME only, as the XDG spec says), else
// $HOME/.cache/skinsim; no cache without any of them.
// Key: the table code's version (kTablesCodeVersion), the SUNDIALS version that integrates
// the circuit, and every receiver parameter bit for bit; the file is named by its hash and
// holds the whole key, so a table written by another build or for other parameters is
// never read. A file whose checksum, shape or numbers are wrong is ignored and rebuilt.
#pragma once

#include <filesystem>
#include <string>

#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/hardware_params.h"

namespace skinsim::hardware_models::envelope {

// The cache folder for these environment values (nullptr = unset); empty = no cache.
std::filesystem::path table_cache_dir(const char* skinsim_cache_dir, const char* xdg_cache_home,
                                      const char* home);
// The same from the process environment.
std::filesystem::path table_cache_dir();

// The exact key of a table and the file name it is cached under.
std::string table_cache_key(const ReceiverParams& p, const ModuleParams& m,
                            int code_version = kTablesCodeVersion);
std::string table_cache_file_name(const std::string& key);

// The file format of every cache entry: the key line, the body, a checksum line. Written
// atomically (temporary file, then rename); false when it could not be written.
bool write_checksummed_file(const std::filesystem::path& file, const std::string& key,
                            const std::string& body);
// The body of a file written by write_checksummed_file under exactly `key`; false when the
// file is absent, too large, holds another key or fails its checksum.
bool read_checksummed_file(const std::filesystem::path& file, const std::string& key,
                           std::string& body);

// Writes the table with its key and a checksum, atomically (temporary file, then rename);
// false when it could not be written (a cache is optional: callers go on).
bool write_table_file(const std::filesystem::path& file, const std::string& key,
                      const EnvelopeTables& t);
// Reads a table written by write_table_file; false (t unspecified) when the file is absent,
// holds another key, fails its checksum or holds a table of an impossible shape.
bool read_table_file(const std::filesystem::path& file, const std::string& key, EnvelopeTables& t);

// The process-wide switch (`--no-cache`): while off, tables are built from circuit runs and
// neither read from nor written to the cache. On by default.
bool table_cache_enabled();
// Sets the switch for its lifetime and restores the previous value after (commands run
// in-process by tests and the fuzz harness one after another).
class TableCacheScope {
 public:
  explicit TableCacheScope(bool enabled);
  ~TableCacheScope();
  TableCacheScope(const TableCacheScope&) = delete;
  TableCacheScope& operator=(const TableCacheScope&) = delete;

 private:
  bool saved_;
};

}  // namespace skinsim::hardware_models::envelope
