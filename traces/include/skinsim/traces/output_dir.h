// A command's output folder, written completely or not at all, and never over a folder
// skinsim did not make.
//
// The rule (docs/cli.md): a command writes DIR only if DIR does not exist, is empty, or was
// made by skinsim: it holds the marker file `.skinsim-output` ("skinsim COMMAND"), or, for
// folders written before markers existed, holds nothing but the files that command writes
// (OutputRule::legacy_required / legacy_extensions). A folder made by another command is
// replaced only with `--force`. A skinsim folder that has since received files its command
// does not write (notes.txt in a run folder) is not replaced, even with `--force`; anything
// else is refused too (skinsim::InputError naming DIR, exit 2) before anything is written.
// Symbolic links are refused, not followed.
//
// Every file goes into a staging folder `DIR.tmp-XXXXXX` created next to DIR (with the
// marker); commit() checks the rule again and renames the staging folder onto DIR in one
// step (if DIR already exists the two are exchanged atomically with
// renameat2(RENAME_EXCHANGE) and the old contents are then deleted). If the command fails
// or is interrupted before commit(), the destructor deletes the staging folder and DIR is
// untouched.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace skinsim::traces {

// The marker file skinsim writes into every output folder it makes.
inline constexpr const char* kOutputMarker = ".skinsim-output";

// Which folders a command may replace.
struct OutputRule {
  std::string command = "run";  // recorded in the marker: "run", "study", "worlds generate"...
  bool force = false;           // also replace a folder made by another skinsim command
  // A marker-less folder made before markers existed is this command's when it holds every
  // name in legacy_required and nothing but regular files ending in legacy_extensions
  // (anywhere below). Both empty: no marker-less folder is recognised.
  std::vector<std::string> legacy_required;
  std::vector<std::string> legacy_extensions;
};

// The rule of each command that writes a folder (the legacy names are what it writes).
OutputRule run_output_rule(bool force);
OutputRule timing_output_rule(bool force);
OutputRule cspace_output_rule(bool force);
OutputRule response_output_rule(bool force);
OutputRule receiver_output_rule(bool force);
OutputRule study_output_rule(bool force);
OutputRule worlds_output_rule(bool force);

// The rule of `command` as recorded in a marker (an unknown command: no file list).
OutputRule output_rule_of(std::string_view command);

// Throws skinsim::InputError (the message names `dir` and what to do) unless `dir` may be
// written under `rule`; changes nothing on disk.
void check_output_dir(const std::filesystem::path& dir, const OutputRule& rule);
// The command recorded in dir's marker, or "" when there is no valid marker.
std::string output_marker_command(const std::filesystem::path& dir);
// Writes (atomically) the marker of `command` into `dir`.
void write_output_marker(const std::filesystem::path& dir, std::string_view command);

class OutputDir {
 public:
  // Checks the rule, then creates the staging folder next to `final_dir` (and final_dir's
  // parents) holding the marker; throws skinsim::InputError if it may not or cannot.
  explicit OutputDir(std::filesystem::path final_dir, OutputRule rule = {});
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir();

  // Where the files go until commit(): staging()/relative, with parent folders created.
  std::filesystem::path path(std::string_view relative) const;
  // Writes one whole file into the staging folder.
  void write(std::string_view relative, std::string_view content) const;
  // Publishes the staging folder as final_dir(); throws skinsim::InputError on failure
  // (the staging folder is then removed and final_dir() keeps its previous contents).
  void commit();
  // Deletes the staging folder now (what the destructor does if commit() was not called).
  void discard();

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final_dir() const { return final_; }
  bool committed() const { return committed_; }

 private:
  std::filesystem::path final_;
  OutputRule rule_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// Every regular file under `dir` except the top-level marker, as relative paths with '/'
// separators, sorted bytewise.
std::vector<std::string> list_files(const std::filesystem::path& dir);

}  // namespace skinsim::traces
