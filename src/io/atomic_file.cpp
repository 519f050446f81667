#include "hexcomb/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <fstream>
#include <vector>

namespace hexcomb::io {

Output_error::Output_error(std::string path, std::string detail)
    : std::runtime_error(path + ": cannot write: " + detail), path_(std::move(path)), detail_(std::move(detail)) {}

namespace {

constexpr std::array<int, 3> cleanup_signals{SIGINT, SIGTERM, SIGHUP};

// The temporary file being written, for the signal handler, which may neither
// allocate nor take locks: a static buffer and a flag, and the handlers that
// were installed before (one output at a time).
char temp_path[PATH_MAX + 16];
volatile std::sig_atomic_t temp_exists = 0;
std::array<struct sigaction, cleanup_signals.size()> previous_actions{};

// Removes the temporary file, then does what the signal did before: the
// program's own handler runs (a library must not take Ctrl-C from its
// caller), and a default action is taken by re-raising the signal.
extern "C" void remove_temporary_and_pass_on(int sig, siginfo_t* info, void* context) {
  if (temp_exists) unlink(temp_path);
  temp_exists = 0;
  for (std::size_t i = 0; i < cleanup_signals.size(); ++i) {
    if (cleanup_signals[i] != sig) continue;
    const struct sigaction& before = previous_actions[i];
    if (before.sa_flags & SA_SIGINFO) {
      before.sa_sigaction(sig, info, context);
    } else if (before.sa_handler != SIG_DFL && before.sa_handler != SIG_IGN) {
      before.sa_handler(sig);
    } else {
      sigaction(sig, &before, nullptr);
      std::raise(sig);
    }
    return;
  }
}

// Holds the cleanup signals back for its lifetime, so that the handler never
// sees temp_path and temp_exists half updated, nor a renamed file as temporary.
class Signals_held {
 public:
  Signals_held() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : cleanup_signals) sigaddset(&set, s);
    sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~Signals_held() { sigprocmask(SIG_SETMASK, &old_, nullptr); }
  Signals_held(const Signals_held&) = delete;
  Signals_held& operator=(const Signals_held&) = delete;

 private:
  sigset_t old_;
};

std::string error_text(int error) { return std::strerror(error); }

// May this user write the file, by its owner, group and mode bits alone?
bool writable_by_user(const struct stat& st) {
  if (st.st_uid == geteuid()) return (st.st_mode & S_IWUSR) != 0;
  std::vector<gid_t> groups(static_cast<std::size_t>(std::max(getgroups(0, nullptr), 0)));
  groups.resize(static_cast<std::size_t>(std::max(getgroups(static_cast<int>(groups.size()), groups.data()), 0)));
  groups.push_back(getegid());
  for (gid_t g : groups)
    if (st.st_gid == g) return (st.st_mode & S_IWGRP) != 0;
  return (st.st_mode & S_IWOTH) != 0;
}

// The existing target's mode bits (to keep them), or those of a new file.
mode_t replaceable_mode(const std::string& path, const std::filesystem::path& target) {
  struct stat st {};
  if (stat(target.c_str(), &st) != 0) {
    if (errno != ENOENT && errno != ENOTDIR) throw Output_error(path, error_text(errno));
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
    struct stat d {};
    if (stat(dir.c_str(), &d) != 0) throw Output_error(path, "directory " + dir.string() + ": " + error_text(errno));
    if (!S_ISDIR(d.st_mode)) throw Output_error(path, dir.string() + " is not a directory");
    const mode_t mask = umask(0);
    umask(mask);
    return 0666 & ~mask;
  }
  if (!S_ISREG(st.st_mode)) throw Output_error(path, "it exists and is not a regular file; not replaced");
  if (!writable_by_user(st))
    throw Output_error(path, st.st_uid == geteuid()
                                 ? "the existing file is read-only; not replaced"
                                 : "the existing file belongs to another user and is not writable by this one; not replaced");
  return st.st_mode & 07777;
}

// A temporary file beside the target: removed when destroyed unless renamed
// onto the target by commit(), and on the cleanup signals meanwhile.
class Temporary_file {
 public:
  // kind names the file: ".tmp" for the output being written, ".probe" for
  // check_writable's, so that the one is never taken for the other.
  Temporary_file(const std::string& path, const std::filesystem::path& target, const char* kind = ".tmp") : path_(path) {
    const std::string pattern = target.string() + kind + "XXXXXX";
    if (pattern.size() >= sizeof temp_path) throw Output_error(path, "the path is too long");
    Signals_held held;
    if (temp_exists) throw std::logic_error("write_atomically: one output at a time");
    std::memcpy(temp_path, pattern.c_str(), pattern.size() + 1);
    fd_ = mkstemp(temp_path);
    if (fd_ < 0) throw Output_error(path, error_text(errno));
    temp_exists = 1;
    // A signal someone chose to ignore (nohup) stays ignored.
    for (std::size_t i = 0; i < cleanup_signals.size(); ++i) {
      struct sigaction cleanup {};
      cleanup.sa_sigaction = remove_temporary_and_pass_on;
      cleanup.sa_flags = SA_SIGINFO;
      sigemptyset(&cleanup.sa_mask);
      sigaction(cleanup_signals[i], nullptr, &previous_actions[i]);
      const bool ignored = !(previous_actions[i].sa_flags & SA_SIGINFO) && previous_actions[i].sa_handler == SIG_IGN;
      if (!ignored) sigaction(cleanup_signals[i], &cleanup, nullptr);
    }
  }
  ~Temporary_file() {
    Signals_held held;
    if (fd_ >= 0) close(fd_);
    if (temp_exists) unlink(temp_path);
    temp_exists = 0;
    for (std::size_t i = 0; i < cleanup_signals.size(); ++i) sigaction(cleanup_signals[i], &previous_actions[i], nullptr);
  }
  Temporary_file(const Temporary_file&) = delete;
  Temporary_file& operator=(const Temporary_file&) = delete;

  const char* name() const { return temp_path; }

  void commit(const std::filesystem::path& target, mode_t mode) {
    if (fchmod(fd_, mode) != 0 || fsync(fd_) != 0) throw Output_error(path_, error_text(errno));
    Signals_held held;
    if (std::rename(temp_path, target.c_str()) != 0) throw Output_error(path_, error_text(errno));
    temp_exists = 0;
    // The rename itself lasts only once the directory entry is on disk.
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
    if (const int d = open(dir.c_str(), O_RDONLY | O_DIRECTORY); d >= 0) {
      fsync(d);
      close(d);
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace

std::filesystem::path output_target(const std::string& path) {
  std::filesystem::path p = path;
  std::error_code ec;
  for (int hops = 0; std::filesystem::is_symlink(p, ec); ++hops) {
    if (hops == 40) throw Output_error(path, "too many levels of symbolic links");
    const std::filesystem::path link = std::filesystem::read_symlink(p, ec);
    if (ec) throw Output_error(path, ec.message());
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  return p;
}

void check_writable(const std::string& path) {
  const std::filesystem::path target = output_target(path);
  replaceable_mode(path, target);
  Temporary_file probe(path, target, ".probe");
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path target = output_target(path);
  const mode_t mode = replaceable_mode(path, target);
  Temporary_file temp(path, target);
  {
    std::ofstream out(temp.name(), std::ios::binary | std::ios::trunc);
    if (!out) throw Output_error(path, error_text(errno));
    write(out);
    out.close();
    if (!out) throw Output_error(path, "write failed");
  }
  temp.commit(target, mode);
}

}  // namespace hexcomb::io
