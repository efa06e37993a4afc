#pragma once
/// \file input_file_error.hpp
/// The error of every pmloci input file format (json_reader.hpp reads them).

#include <stdexcept>
#include <string>

namespace pmloci::geometry {

/// Error in an input file. what() reads "<file>: <json path>: <problem>" (no path for the whole
/// document). Derives from std::invalid_argument (bad input, exit code 2 in the tool).
class InputFileError : public std::invalid_argument {
 public:
  InputFileError(const std::string& file, const std::string& path, const std::string& problem);
  const std::string& file() const { return file_; }
  /// JSON Pointer of the offending value, e.g. "/legs/2/l5" ("" for the whole document).
  const std::string& json_path() const { return path_; }
  /// The problem without the file and path.
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string path_;
  std::string problem_;
};

}  // namespace pmloci::geometry
