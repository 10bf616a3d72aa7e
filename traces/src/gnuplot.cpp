// gnuplot in batch through posix_spawnp, with stderr captured to a file in the plot folder.
#include "skinsim/traces/gnuplot.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/spawn.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

bool gnuplot_available() {
  const fs::path err =
      fs::temp_directory_path() / unique_temp_sibling("skinsim-gnuplot-probe").filename();
  const SpawnResult r = spawn_and_wait({"gnuplot", "--version"}, err);
  return r.spawn_error.empty() && r.exit_status == 0;
}

std::string run_gnuplot(const fs::path& dir, const std::string& script_name,
                        const std::string& script) {
  const fs::path script_path = dir / script_name;
  write_file_atomic(script_path, script);
  const fs::path abs_dir = fs::absolute(dir);
  const fs::path err = abs_dir / (script_name + ".stderr");
  // `cd` runs before the script, so the script's relative paths refer to `dir`.
  const SpawnResult r = spawn_and_wait(
      {"gnuplot", "-e", "cd " + gnuplot_quote(abs_dir.string()), (abs_dir / script_name).string()},
      err);
  if (!r.spawn_error.empty()) {
    throw GnuplotError("cannot run gnuplot for " + script_path.string() + ": " + r.spawn_error, "");
  }
  if (r.exit_status != 0) {
    std::string msg = "gnuplot failed on " + script_path.string();
    msg += r.exit_status < 0 ? " (killed)" : " (exit " + std::to_string(r.exit_status) + ")";
    if (!r.stderr_text.empty()) msg += ":\n" + r.stderr_text;
    throw GnuplotError(msg, r.stderr_text);
  }
  return r.stderr_text;
}

namespace {
// Draws nothing visible but loads what the first real plot would: cairo, pango, fontconfig.
constexpr const char* kWarmUp =
    "set terminal pngcairo size 320,240 enhanced font 'sans,10'; set output '/dev/null'; "
    "plot x notitle; unset output; reset";

// write(2) of all of `text` with SIGPIPE blocked on this thread (a reader that has gone
// gives EPIPE, not a signal); a SIGPIPE it raised is taken back.
bool write_all_no_sigpipe(int fd, std::string_view text) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  bool ok = true;
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}
}  // namespace

GnuplotProcess::GnuplotProcess(const fs::path& dir, std::string script_name)
    : dir_(dir), abs_dir_(fs::absolute(dir)), name_(std::move(script_name)) {
  const fs::path fifo = abs_dir_ / name_;
  if (::mkfifo(fifo.c_str(), 0600) != 0) return;  // run() is then run_gnuplot
  fifo_made_ = true;
  std::string error;
  pid_ = spawn_child(
      {"gnuplot", "-e", "cd " + gnuplot_quote(abs_dir_.string()) + "; " + kWarmUp, fifo.string()},
      abs_dir_ / (name_ + ".stderr"), error);
  if (pid_ < 0) end();
}

GnuplotProcess::~GnuplotProcess() { end(); }

int GnuplotProcess::open_fifo() {
  const fs::path fifo = abs_dir_ / name_;
  for (;;) {
    // Non-blocking: no reader yet is ENXIO, and a gnuplot that ended is seen below.
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd >= 0) {
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
      return fd;
    }
    if (errno != ENXIO && errno != EINTR) return -1;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;  // reaped here: no wait_child
      return -1;
    }
    const timespec ms{0, 1'000'000};
    ::nanosleep(&ms, nullptr);
  }
}

void GnuplotProcess::end() {
  if (pid_ >= 0) {
    const int fd = open_fifo();
    if (fd >= 0) ::close(fd);  // an empty script: gnuplot ends
  }
  if (fifo_made_) ::unlink((abs_dir_ / name_).c_str());
  fifo_made_ = false;
  const fs::path err = abs_dir_ / (name_ + ".stderr");
  if (pid_ >= 0) wait_child(pid_, err);
  pid_ = -1;
  std::error_code ec;
  fs::remove(err, ec);
}

std::string GnuplotProcess::run(const std::string& script) {
  const int fd = pid_ < 0 ? -1 : open_fifo();
  if (fd < 0) {  // not started, or gone: as without a process started ahead
    end();
    return run_gnuplot(dir_, name_, script);
  }
  const bool sent = write_all_no_sigpipe(fd, script);
  ::close(fd);
  const fs::path script_path = dir_ / name_;  // as run_gnuplot names it
  ::unlink((abs_dir_ / name_).c_str());
  fifo_made_ = false;
  write_file_atomic(script_path, script);
  const fs::path err = abs_dir_ / (name_ + ".stderr");
  const SpawnResult r = wait_child(pid_, err);
  pid_ = -1;
  if (!sent && r.exit_status == 0) return run_gnuplot(dir_, name_, script);  // not all read
  if (r.exit_status != 0) {
    std::string msg = "gnuplot failed on " + script_path.string();
    msg += r.exit_status < 0 ? " (killed)" : " (exit " + std::to_string(r.exit_status) + ")";
    if (!r.stderr_text.empty()) msg += ":\n" + r.stderr_text;
    throw GnuplotError(msg, r.stderr_text);
  }
  return r.stderr_text;
}

std::string gnuplot_terminal(PlotFormat format, int width_px, int height_px,
                             std::string_view output_file) {
  std::string s = "set terminal ";
  s += format == PlotFormat::kPng ? "pngcairo" : "svg";
  s += " size " + std::to_string(width_px) + "," + std::to_string(height_px);
  s += format == PlotFormat::kPng ? " enhanced font 'sans,10'\n"
                                  : " enhanced font 'sans,10' background '#ffffff'\n";
  s += "set output " + gnuplot_quote(output_file) + "\n";
  return s;
}

std::string gnuplot_quote(std::string_view text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\'') s += '\'';
    s += c;
  }
  s += '\'';
  return s;
}

namespace {
// Appends "# a b c\n" then the rows, numbers separated by one space.
void append_rows(std::string& out, const std::vector<std::string>& columns,
                 const std::vector<std::vector<double>>& rows) {
  out += '#';
  for (const auto& c : columns) out += ' ' + c;
  out += '\n';
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ' ';
      append_double(out, row[i]);
    }
    out += '\n';
  }
}
}  // namespace

std::string gnuplot_datablock(std::string_view name, const std::vector<std::string>& columns,
                              const std::vector<std::vector<double>>& rows) {
  std::string s = "$";
  s += name;
  s += " << EOD\n";
  append_rows(s, columns, rows);
  s += "EOD\n";
  return s;
}

void write_gnuplot_data(const fs::path& file, const std::vector<std::string>& columns,
                        const std::vector<std::vector<double>>& rows) {
  std::string s;
  append_rows(s, columns, rows);
  write_file_atomic(file, s);
}

}  // namespace skinsim::traces
