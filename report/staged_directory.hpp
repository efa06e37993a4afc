#pragma once
/// \file staged_directory.hpp
/// A directory replaced in one step: the new content is written into a staging directory next
/// to DIR, ".DIR.pmloci-XXXXXX", which commit() exchanges with DIR atomically (renameat2
/// RENAME_EXCHANGE; where the file system lacks it, DIR is renamed aside and the staging
/// directory renamed into place, the previous content kept until then). At every moment DIR
/// holds either its previous content or the complete new one. The staging directory is locked
/// (flock) while its run is alive, so that leftovers of a killed run are told apart from a
/// concurrent run's work and removed by remove_stale_staging().

#include <string>
#include <vector>

namespace pmloci::report {

class StagedDirectory {
 public:
  /// Removes stale staging directories of `dir` and creates a fresh, locked one.
  /// @throws OutputError naming DIR's parent if it cannot be created.
  explicit StagedDirectory(const std::string& dir);
  /// Removes the staging directory, and the ancestors of DIR the constructor created, unless
  /// commit() succeeded.
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// The staging directory (absolute).
  const std::string& path() const { return path_; }
  /// DIR (absolute, normalised).
  const std::string& target() const { return target_; }

  /// Makes the staged content DIR in one step and removes the previous content.
  /// @throws OutputError naming DIR (DIR then keeps its previous content).
  void commit();

 private:
  void remove_created();

  std::string target_, path_;
  std::vector<std::string> created_;  ///< missing ancestors of DIR, deepest first
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// The prefix ".DIR.pmloci-" of the staging directories of `dir` (in its parent).
std::string staging_prefix(const std::string& dir);

/// Removes the staging directories of `dir` whose run is gone (not locked); returns how many.
int remove_stale_staging(const std::string& dir);

/// True if `dir` is missing, empty, or holds a previous analysis (analysis.json written by
/// pmloci analyze): the directories analyze() may replace.
bool replaceable_output(const std::string& dir);

}  // namespace pmloci::report
