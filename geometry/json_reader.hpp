#pragma once
/// \file json_reader.hpp
/// The one strict JSON reading layer of every pmloci input format (mechanism files, stiffness
/// leg/model files, locus tables): a size limit before parsing, a nesting limit while parsing,
/// duplicate keys rejected and numbers beyond the range of a double (e.g. 1e400) reported with
/// their JSON Pointer (RFC 6901) and the text as written. Every error names the file.
/// Used inside the loaders only (the public headers do not expose nlohmann::json).

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "geometry/input_file_error.hpp"

namespace pmloci::geometry {

/// Limits of one file format.
struct JsonLimits {
  std::size_t max_bytes = std::size_t{1} << 20;  ///< largest file accepted [bytes]
  std::size_t max_depth = 32;                    ///< deepest nesting of arrays and objects
  std::string format;  ///< the format's name for messages, e.g. "pmloci-mechanism/1"
  std::size_t needed_depth = 4;                  ///< nesting a valid file of the format needs
};

/// Parses `text` strictly; `origin` names the source (file path) in messages.
/// @throws InputFileError for an empty or oversized text, invalid JSON, nesting deeper than
/// limits.max_depth, a key written twice in one object, a number out of the range of a double.
nlohmann::json parse_json_strict(const std::string& text, const std::string& origin,
                                 const JsonLimits& limits);

/// Reads the regular file `path` (at most limits.max_bytes) and parses it with
/// parse_json_strict(). @throws InputFileError (missing, not a regular file, unreadable, too
/// large, or any error of parse_json_strict()).
nlohmann::json read_json_file(const std::string& path, const JsonLimits& limits);

/// JSON Pointer of member `key` of the value at `path` ('~' and '/' escaped per RFC 6901).
std::string json_child(const std::string& path, const std::string& key);
/// JSON Pointer of element `index` of the array at `path`.
std::string json_child(const std::string& path, std::size_t index);

/// Short text of a value for "got ..." in messages (bounded length, no deep recursion): numbers
/// in their shortest round-trip form (the value as written, for every double-exact decimal).
std::string describe_json(const nlohmann::json& value);

/// `text` as a JSON string literal for messages (ASCII, at most 60 characters).
std::string json_quote(const std::string& text);

}  // namespace pmloci::geometry
