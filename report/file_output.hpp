#pragma once
/// \file file_output.hpp
/// Writing the report's files: whole files written atomically (a temporary file in the same
/// directory, then a rename), errors naming the destination and the system's reason (errno).

#include <stdexcept>
#include <string>

namespace pmloci::report {

/// An output could not be written (disk full, permissions, ...); what() names the file and the
/// system's reason, e.g. "DIR/index.html: write failed: No space left on device".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `text` to `path` atomically: "<path>.tmp-XXXXXX" in the same directory, then a rename;
/// on failure nothing is left behind. @throws OutputError naming `path`.
void write_file_atomically(const std::string& path, const std::string& text);

/// Copies the regular file `source` to `destination` (written atomically).
/// @throws OutputError naming `source` if it cannot be read, else `destination`.
void copy_file(const std::string& source, const std::string& destination);

}  // namespace pmloci::report
