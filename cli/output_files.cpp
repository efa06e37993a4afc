#include "cli/output_files.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <vector>

#include "cli/common.hpp"

namespace pmloci::cli {

namespace fs = std::filesystem;

namespace {

// ---- The registry read by the signal handlers ------------------------------------------------

/// Slot states: free, being written by a registering thread, active (read by the handler).
enum SlotState : int { kFree = 0, kWriting = 1, kActive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  int kind = 0;
  char path[PATH_MAX];
};

std::array<Slot, kMaxCleanupPaths> g_slots;

/// Removes the tree at `dir_fd`/`name` with async-signal-safe calls only (openat, getdents64,
/// unlinkat, close); `depth` bounds the recursion.
void remove_tree_at(int dir_fd, const char* name, int depth) {
  if (::unlinkat(dir_fd, name, 0) == 0 || errno == ENOENT) return;
  if (depth > 64) return;
  const int fd = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buffer[4096];
  for (;;) {
    const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
    if (n <= 0) break;
    bool removed = false;
    for (long at = 0; at < n;) {
      struct Entry {
        unsigned long long ino;
        long long off;
        unsigned short reclen;
        unsigned char type;
        char name[1];
      };
      const Entry* e = reinterpret_cast<const Entry*>(buffer + at);
      at += e->reclen;
      if (std::strcmp(e->name, ".") == 0 || std::strcmp(e->name, "..") == 0) continue;
      remove_tree_at(fd, e->name, depth + 1);
      removed = true;
    }
    // Entries were removed while reading: restart from the beginning of the directory.
    if (removed) ::lseek(fd, 0, SEEK_SET);
  }
  ::close(fd);
  ::unlinkat(dir_fd, name, AT_REMOVEDIR);
}

void remove_registered() {
  for (Slot& slot : g_slots) {
    if (slot.state.load() != kActive) continue;
    if (slot.kind == static_cast<int>(CleanupGuard::Kind::file)) {
      ::unlink(slot.path);
    } else {
      remove_tree_at(AT_FDCWD, slot.path, 0);
    }
  }
}

extern "C" void on_fatal_signal(int sig) {
  remove_registered();
  // Die of the signal as without the handler (exit status 128 + sig for the shell).
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

std::string in_quotes(const std::string& text) { return "\"" + text + "\""; }

/// Whether a process of id `pid` exists (EPERM: it exists but belongs to another user).
bool process_exists(long pid) {
  if (pid <= 0 || pid > INT_MAX) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

/// The pid in "<prefix><pid>-XXXXXX" (6 characters after the dash), or -1.
long pid_after(const std::string& name, const std::string& prefix) {
  if (name.size() < prefix.size() + 8 || name.compare(0, prefix.size(), prefix) != 0) return -1;
  const std::string rest = name.substr(prefix.size());
  const auto dash = rest.find('-');
  if (dash == std::string::npos || dash == 0 || rest.size() - dash - 1 != 6) return -1;
  long pid = 0;
  for (std::size_t k = 0; k < dash; ++k) {
    if (rest[k] < '0' || rest[k] > '9' || pid > INT_MAX) return -1;
    pid = pid * 10 + (rest[k] - '0');
  }
  return pid;
}

/// Follows the chain of symbolic links from `path` to the name it finally designates (which may
/// not exist: a dangling link). @throws CliError (exit 2) for a loop.
fs::path final_target(const fs::path& path, const std::string& option) {
  fs::path current = path;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    const fs::file_status s = fs::symlink_status(current, ec);
    if (ec || s.type() != fs::file_type::symlink) return current;
    const fs::path next = fs::read_symlink(current, ec);
    if (ec) return current;
    current = next.is_absolute() ? next : current.parent_path() / next;
  }
  throw usage_error(option + ": " + in_quotes(path.string()) +
                    " is a chain of more than 40 symbolic links; expected a file");
}

}  // namespace

// ---- CleanupGuard ------------------------------------------------------------------------------

CleanupGuard::CleanupGuard(const std::string& path, Kind kind) {
  if (path.size() >= PATH_MAX) throw runtime_failure(path + ": path too long");
  // Register an absolute path: the handler must not depend on the working directory.
  std::error_code ec;
  const std::string absolute = fs::absolute(path, ec).string();
  const std::string& name = ec ? path : absolute;
  if (name.size() >= PATH_MAX) throw runtime_failure(path + ": path too long");
  for (std::size_t k = 0; k < g_slots.size(); ++k) {
    int expected = kFree;
    if (!g_slots[k].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_slots[k].path, name.c_str(), name.size() + 1);
    g_slots[k].kind = static_cast<int>(kind);
    g_slots[k].state.store(kActive);
    slot_ = static_cast<int>(k);
    return;
  }
  throw runtime_failure(path + ": more than " + std::to_string(kMaxCleanupPaths) +
                        " temporary outputs open at once");
}

CleanupGuard::~CleanupGuard() { release(); }

CleanupGuard::CleanupGuard(CleanupGuard&& other) noexcept : slot_(other.slot_) {
  other.slot_ = -1;
}

CleanupGuard& CleanupGuard::operator=(CleanupGuard&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void CleanupGuard::release() {
  if (slot_ >= 0) g_slots[static_cast<std::size_t>(slot_)].state.store(kFree);
  slot_ = -1;
}

void install_signal_cleanup() {
  static const bool installed = [] {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction action {};
      action.sa_handler = on_fatal_signal;
      sigemptyset(&action.sa_mask);
      ::sigaction(sig, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

std::string temporary_template(const std::string& target) {
  return target + ".tmp-" + std::to_string(::getpid()) + "-XXXXXX";
}

std::size_t remove_stale_temporaries(const std::string& target) {
  const fs::path t(target);
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  const std::string name = t.filename().string();
  if (name.empty()) return 0;
  const std::string file_prefix = name + ".tmp-";
  const std::string dir_prefix = "." + name + ".pmloci-";
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    long pid = pid_after(entry, file_prefix);
    if (pid < 0) pid = pid_after(entry, dir_prefix);
    if (pid < 0 || pid == ::getpid() || process_exists(pid)) continue;
    std::error_code remove_error;
    if (fs::remove_all(it->path(), remove_error) > 0 && !remove_error) ++removed;
  }
  return removed;
}

// ---- OutputFile --------------------------------------------------------------------------------

OutputFile::OutputFile(const std::string& path, const std::string& option) : path_(path) {
  if (path == "-") {
    std::cout.flush();  // what the command printed before comes first
    destination_ = "-";
    fd_ = STDOUT_FILENO;
    direct_ = true;
    return;
  }
  if (path.empty()) throw usage_error(option + ": empty path; expected a file path or -");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      throw usage_error(option + ": " + in_quotes(path) + " is a directory; expected a file path");
    }
    if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
      // Written in place: a rename would replace the FIFO or device by a regular file.
      fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd_ < 0) {
        const int error = errno;
        throw runtime_failure(path + ": cannot open for writing: " + std::strerror(error));
      }
      destination_ = path;
      direct_ = true;
      return;
    }
    if (!S_ISREG(st.st_mode)) {
      throw usage_error(option + ": " + in_quotes(path) +
                        " is neither a regular file, a FIFO nor a character device; expected a "
                        "file path");
    }
  }
  // A regular file, a new name, or a (possibly dangling) link to one: write its final target.
  const fs::path target = final_target(path, option);
  destination_ = target.string();
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw usage_error(option + ": directory " + in_quotes(dir.string()) + " of " +
                      in_quotes(destination_) +
                      (destination_ == path ? "" : " (the target of the link " + in_quotes(path) + ")") +
                      " does not exist; expected a file in an existing directory");
  }
  remove_stale_temporaries(destination_);
  std::string name = temporary_template(destination_);
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  // Block the cleanup signals between the creation of the file and its registration.
  sigset_t block, previous;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGHUP);
  ::pthread_sigmask(SIG_BLOCK, &block, &previous);
  fd_ = ::mkostemp(buffer.data(), O_CLOEXEC);
  const int error = errno;
  if (fd_ >= 0) {
    temporary_ = buffer.data();
    try {
      guard_ = CleanupGuard(temporary_, CleanupGuard::Kind::file);
    } catch (...) {
      ::close(fd_);
      ::unlink(temporary_.c_str());
      ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
      throw;
    }
  }
  ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (fd_ < 0) {
    throw runtime_failure(destination_ + ": cannot create a temporary file in " +
                          in_quotes(dir.string()) + ": " + std::strerror(error));
  }
  // mkstemp creates the file with mode 0600: give it the permissions of an ordinary new file,
  // or those of the file it replaces.
  mode_t mode = 0;
  struct stat existing {};
  if (::stat(destination_.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) {
    mode = existing.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = static_cast<mode_t>(0666 & ~mask);
  }
  if (::fchmod(fd_, mode) != 0) fail("cannot set permissions", errno);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0 && fd_ != STDOUT_FILENO) ::close(fd_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void OutputFile::fail(const std::string& what, int error) {
  if (fd_ >= 0 && fd_ != STDOUT_FILENO) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  guard_.release();
  throw runtime_failure((destination_ == "-" ? std::string("stdout") : destination_) + ": " +
                        what + ": " + std::strerror(error));
}

void OutputFile::flush() {
  const char* data = buffer_.data();
  std::size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed", errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void OutputFile::write(const std::string& text) {
  if (fd_ < 0 || committed_) throw runtime_failure(path_ + ": write after the file was closed");
  buffer_ += text;
  if (buffer_.size() >= (std::size_t{1} << 16)) flush();
}

void OutputFile::commit() {
  if (fd_ < 0 || committed_) throw runtime_failure(path_ + ": committed twice");
  if (direct_) {
    flush();
    committed_ = true;
    if (fd_ != STDOUT_FILENO) ::close(fd_);
    fd_ = -1;
    return;
  }
  flush();
  if (::fsync(fd_) != 0) fail("write failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("write failed", errno);
  if (::rename(temporary_.c_str(), destination_.c_str()) != 0) {
    fail("cannot rename the temporary file " + in_quotes(temporary_) + " into place", errno);
  }
  committed_ = true;
  guard_.release();
}

// ---- OutputDirectory ---------------------------------------------------------------------------

OutputDirectory::OutputDirectory(const std::string& path, const std::string& option) {
  if (path.empty()) throw usage_error(option + ": empty path; expected a directory");
  std::error_code ec;
  const fs::path dir(path);
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw usage_error(option + ": " + in_quotes(path) + " exists and is not a directory");
    }
    return;
  }
  // The outermost missing ancestor is the directory this run creates.
  fs::path outermost = dir;
  for (fs::path p = dir.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    outermost = p;
  }
  created_ = outermost.string();
  guard_ = CleanupGuard(created_, CleanupGuard::Kind::directory);
  fs::create_directories(dir, ec);
  if (ec) {
    const int error = ec.value();
    std::error_code ignored;
    fs::remove_all(created_, ignored);
    guard_.release();
    created_.clear();
    throw runtime_failure(option + ": cannot create directory " + in_quotes(path) + ": " +
                          std::strerror(error));
  }
}

OutputDirectory::~OutputDirectory() {
  if (committed_ || created_.empty()) return;
  std::error_code ignored;
  fs::remove_all(created_, ignored);
}

void OutputDirectory::commit() {
  committed_ = true;
  guard_.release();
}

}  // namespace pmloci::cli
