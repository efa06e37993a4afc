#include "report/staged_directory.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/file_output.hpp"

namespace pmloci::report {

namespace fs = std::filesystem;

namespace {

fs::path normalised(const std::string& dir) {
  fs::path p = fs::absolute(fs::path(dir)).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

std::string reason(int error) { return std::strerror(error); }

/// Locks the directory `path` (an exclusive flock held by the returned descriptor), or -1.
int lock_directory(const std::string& path, bool wait) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return -1;
  if (::flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

std::string staging_prefix(const std::string& dir) {
  return "." + normalised(dir).filename().string() + ".pmloci-";
}

int remove_stale_staging(const std::string& dir) {
  const fs::path target = normalised(dir);
  const std::string prefix = staging_prefix(dir);
  std::error_code ec;
  int removed = 0;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    // Exactly the names mkdtemp gives: the prefix, "old-" for a backup, and six characters.
    const bool staging = name.size() == prefix.size() + 6;
    const bool backup = name.size() == prefix.size() + 10 &&
                        name.compare(prefix.size(), 4, "old-") == 0;
    if (!(staging || backup) || name.compare(0, prefix.size(), prefix) != 0) continue;
    std::error_code kind;
    if (it->is_symlink(kind) || !it->is_directory(kind)) continue;
    found.push_back(it->path());
  }
  for (const fs::path& p : found) {
    const int fd = lock_directory(p.string(), false);
    if (fd < 0) continue;  // a live run's staging directory (or not ours to open)
    std::error_code rm;
    // A backup whose run was killed before the new content moved in is the previous content.
    const bool backup = p.filename().string().size() == prefix.size() + 10;
    if (!(backup && !fs::exists(target, rm) && ::rename(p.c_str(), target.c_str()) == 0)) {
      fs::remove_all(p, rm);
    }
    ::close(fd);
    if (!rm) ++removed;
  }
  return removed;
}

bool replaceable_output(const std::string& dir) {
  std::error_code ec;
  const fs::path p = normalised(dir);
  if (!fs::exists(p, ec)) return true;
  if (!fs::is_directory(p, ec)) return false;
  if (fs::is_empty(p, ec)) return true;
  std::ifstream in(p / "analysis.json");
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.value("command", "") == "analyze";
  } catch (const std::exception&) {
    return false;
  }
}

StagedDirectory::StagedDirectory(const std::string& dir) : target_(normalised(dir).string()) {
  const fs::path parent = fs::path(target_).parent_path();
  std::error_code ec;
  // The missing ancestors of DIR, created now and removed again if nothing is committed.
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  fs::create_directories(parent, ec);
  if (ec) {
    remove_created();
    throw OutputError(parent.string() + ": cannot create directory: " + ec.message());
  }
  remove_stale_staging(target_);
  std::string pattern = (parent / staging_prefix(target_)).string() + "XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    const int error = errno;
    remove_created();
    throw OutputError(parent.string() + ": cannot create a staging directory for " + target_ +
                      ": " + reason(error));
  }
  path_ = buffer.data();
  // mkdtemp creates the directory with mode 0700; DIR gets the permissions of a new directory.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(path_.c_str(), static_cast<mode_t>(0777 & ~mask));
  lock_fd_ = lock_directory(path_, true);
  if (lock_fd_ < 0) {
    const int error = errno;
    ::rmdir(path_.c_str());
    remove_created();
    throw OutputError(path_ + ": cannot lock the staging directory: " + reason(error));
  }
}

void StagedDirectory::remove_created() {
  for (const std::string& p : created_) {
    if (::rmdir(p.c_str()) != 0) break;  // deepest first; stops at the first non-empty one
  }
  created_.clear();
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(path_, ec);
    remove_created();
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void StagedDirectory::commit() {
  // DIR missing: one rename (RENAME_NOREPLACE: a concurrent run may have created DIR since).
  // DIR present: one exchange. Retried while a concurrent run creates or replaces DIR.
  for (int attempt = 0; attempt < 16; ++attempt) {
    if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0) {
      committed_ = true;
      return;
    }
    int error = errno;
    if (error == EINVAL || error == ENOSYS) {
      // No renameat2 flags on this file system: rename onto a missing DIR is atomic too.
      if (::rename(path_.c_str(), target_.c_str()) == 0) {
        committed_ = true;
        return;
      }
      error = errno;
    }
    if (error != EEXIST && error != ENOTEMPTY) {
      throw OutputError(target_ + ": cannot move the new content into place: " + reason(error));
    }
    if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      // The previous content is now at path_: remove it (a kill here leaves it to the next run).
      committed_ = true;
      std::error_code ec;
      fs::remove_all(path_, ec);
      return;
    }
    error = errno;
    if (error == ENOENT) continue;  // DIR vanished meanwhile: rename again
    if (error != EINVAL && error != ENOSYS) {
      throw OutputError(target_ + ": cannot exchange it with the new content: " + reason(error));
    }
    // No RENAME_EXCHANGE: DIR aside as a backup (another staging name), then the new one in.
    std::string pattern = staging_prefix(target_) + "old-XXXXXX";
    pattern = (fs::path(target_).parent_path() / pattern).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) == nullptr) {
      throw OutputError(target_ + ": cannot create a backup directory: " + reason(errno));
    }
    const std::string backup = buffer.data();
    if (::rename(target_.c_str(), backup.c_str()) != 0) {
      error = errno;
      ::rmdir(backup.c_str());
      if (error == ENOENT) continue;
      throw OutputError(target_ + ": cannot move the previous content aside: " + reason(error));
    }
    if (::rename(path_.c_str(), target_.c_str()) != 0) {
      error = errno;
      ::rename(backup.c_str(), target_.c_str());
      throw OutputError(target_ + ": cannot move the new content into place: " + reason(error));
    }
    committed_ = true;
    std::error_code ec;
    fs::remove_all(backup, ec);
    return;
  }
  throw OutputError(target_ + ": replaced by other runs 16 times in a row; not committed");
}

}  // namespace pmloci::report
