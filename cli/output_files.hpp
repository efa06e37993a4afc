#pragma once
/// \file output_files.hpp
/// Output files that are never partial, for every subcommand:
///  - OutputFile writes "<target>.tmp-<pid>-XXXXXX" beside the target and renames it into place on
///    commit(); "-" is stdout; a symbolic link is written through to the file it names (created
///    if the link dangles); a FIFO or character device is written directly; other non-regular
///    targets (directories, sockets, block devices) are refused with a message.
///  - CleanupGuard registers a path that SIGINT, SIGTERM and SIGHUP remove before the process
///    dies (async-signal-safe: unlink, and for a directory a walk with getdents64/unlinkat), so
///    Ctrl-C leaves no temporary file or staging directory behind; the process then dies of the
///    signal as it would have (exit status 128 + signal).
///  - remove_stale_temporaries() recognises the temporaries of runs that were killed outright
///    (SIGKILL, power loss): their name carries the writer's pid, which no longer exists.
///  - OutputDirectory creates a directory tree and removes what it created unless committed.

#include <cstddef>
#include <string>

namespace pmloci::cli {

/// A path removed by the signal handlers of install_signal_cleanup() while the guard is active.
/// At most kMaxCleanupPaths guards are active at once (registering more throws CliError, exit 1).
class CleanupGuard {
 public:
  enum class Kind {
    file,       ///< unlink(path)
    directory,  ///< remove the tree rooted at path (only paths this process created)
  };
  CleanupGuard() = default;
  CleanupGuard(const std::string& path, Kind kind);
  ~CleanupGuard();
  CleanupGuard(const CleanupGuard&) = delete;
  CleanupGuard& operator=(const CleanupGuard&) = delete;
  CleanupGuard(CleanupGuard&& other) noexcept;
  CleanupGuard& operator=(CleanupGuard&& other) noexcept;
  /// The path no longer needs removing on a signal (committed, or removed by the caller).
  void release();

 private:
  int slot_ = -1;
};

/// Most paths registered at the same time.
inline constexpr std::size_t kMaxCleanupPaths = 64;

/// Installs the SIGINT, SIGTERM and SIGHUP handlers that remove the registered paths (once per
/// process; run_app() calls it). A command that handles SIGINT itself (sweep's cancellation)
/// may replace the handler for its duration and restore it afterwards.
void install_signal_cleanup();

/// Removes, in the directory of `target`, the temporaries "<name>.tmp-<pid>-XXXXXX" (files) and
/// ".<name>.pmloci-<pid>-XXXXXX" (staging directories) left by processes that no longer exist.
/// Returns how many entries were removed. Never throws.
std::size_t remove_stale_temporaries(const std::string& target);

/// The template "<target>.tmp-<pid>-XXXXXX" for mkstemp().
std::string temporary_template(const std::string& target);

/// An output file written completely or not at all (see the file comment).
class OutputFile {
 public:
  /// Opens the output `path` ("-" = stdout) named by option `option` in messages.
  /// @throws CliError: exit 2 for a target that cannot be an output file (a directory, a
  /// missing directory), exit 1 when the temporary cannot be created (errno named).
  OutputFile(const std::string& path, const std::string& option);
  /// Removes the temporary unless commit() succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends `text` (buffered). @throws CliError (exit 1) naming the destination and errno.
  void write(const std::string& text);
  /// Flushes, syncs and renames the temporary into place (or flushes stdout / the device).
  /// @throws CliError (exit 1) naming the destination and errno.
  void commit();

  /// The file actually written: the target of a symbolic link, "-" for stdout.
  const std::string& destination() const { return destination_; }

 private:
  void flush();
  [[noreturn]] void fail(const std::string& what, int error);

  std::string path_;
  std::string destination_;
  std::string temporary_;
  std::string buffer_;
  int fd_ = -1;
  bool direct_ = false;  ///< stdout, FIFO or device: written in place
  bool committed_ = false;
  CleanupGuard guard_;
};

/// A directory created for the outputs of one run; the directories it created are removed
/// again (if still empty, or entirely on a signal) unless commit() is called.
class OutputDirectory {
 public:
  /// Creates `path` and its missing parents. @throws CliError (exit 1) naming the directory
  /// and errno, (exit 2) if `path` exists and is not a directory.
  OutputDirectory(const std::string& path, const std::string& option);
  /// Removes the directories it created if they are empty and commit() was not called.
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  /// The outputs are complete: keep the directories.
  void commit();

 private:
  std::string created_;  ///< outermost directory this run created ("" if it existed)
  bool committed_ = false;
  CleanupGuard guard_;
};

}  // namespace pmloci::cli
