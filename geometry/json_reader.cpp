#include "geometry/json_reader.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ios>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

namespace pmloci::geometry {

namespace {

using json = nlohmann::json;

/// Longest excerpt of a file's value quoted in a message [characters].
constexpr std::size_t kQuoteLimit = 60;

std::string error_text(const std::string& file, const std::string& path,
                       const std::string& problem) {
  return path.empty() ? file + ": " + problem : file + ": " + path + ": " + problem;
}

std::string escape_token(const std::string& token) {
  std::string out;
  out.reserve(token.size());
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string shorten(std::string text) {
  if (text.size() > kQuoteLimit) {
    text.resize(kQuoteLimit - 3);
    text += "...";
  }
  return text;
}

/// Compact ASCII JSON text of a scalar (never called on containers of unbounded depth).
std::string dump_scalar(const json& v) {
  return v.dump(-1, ' ', true, json::error_handler_t::replace);
}


/// Follows the parser's events to know the JSON Pointer of the value being read, so that
/// duplicate keys and numbers out of the range of a double are reported with their path, and
/// stops at the nesting limit before the document can grow deeper.
class PathTracker {
 public:
  PathTracker(const std::string& origin, const JsonLimits& limits)
      : origin_(origin), limits_(limits) {}

  bool on_event(json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (frames_.size() >= limits_.max_depth) {
          throw InputFileError(origin_, pending_path(),
                               "arrays and objects are nested more than " +
                                   std::to_string(limits_.max_depth) + " levels deep; a " +
                                   limits_.format + " file needs " +
                                   std::to_string(limits_.needed_depth));
        }
        enter_child();
        frames_.push_back(Frame{event == json::parse_event_t::object_start, {}, 0, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        if (frames_.empty() || !frames_.back().object || !parsed.is_string()) break;
        Frame& top = frames_.back();
        std::string key = parsed.get<std::string>();
        if (!top.keys.insert(key).second) {
          throw InputFileError(origin_, parent_path() + "/" + escape_token(key),
                               "duplicate key " + json_quote(key) +
                                   "; expected each key at most once in an object");
        }
        top.key = std::move(key);
        break;
      }
      case json::parse_event_t::value:
        enter_child();
        break;
    }
    return true;
  }

  /// Path of the value the parser is about to read.
  std::string pending_path() const {
    std::string path = parent_path();
    if (!frames_.empty()) {
      const Frame& top = frames_.back();
      path += "/" + (top.object ? escape_token(top.key) : std::to_string(top.next));
    }
    return path;
  }

 private:
  struct Frame {
    bool object = false;
    std::string key;       // current key (objects)
    std::size_t next = 0;  // number of elements started so far (arrays)
    std::set<std::string> keys;
  };

  void enter_child() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().next;
  }

  /// Path of the innermost open container.
  std::string parent_path() const {
    std::string path;
    for (std::size_t k = 0; k + 1 < frames_.size(); ++k) {
      const Frame& f = frames_[k];
      path += "/" + (f.object ? escape_token(f.key) : std::to_string(f.next - 1));
    }
    return path;
  }

  const std::string& origin_;
  const JsonLimits& limits_;
  std::vector<Frame> frames_;
};

std::string size_problem(std::uintmax_t size, const JsonLimits& limits) {
  return "is " + std::to_string(size) + " bytes, larger than the limit of " +
         std::to_string(limits.max_bytes) + " bytes for a " + limits.format + " file";
}

}  // namespace

InputFileError::InputFileError(const std::string& file, const std::string& path,
                               const std::string& problem)
    : std::invalid_argument(error_text(file, path, problem)),
      file_(file),
      path_(path),
      problem_(problem) {}

std::string json_child(const std::string& path, const std::string& key) {
  return path + "/" + escape_token(key);
}

std::string json_child(const std::string& path, std::size_t index) {
  return path + "/" + std::to_string(index);
}

std::string json_quote(const std::string& text) { return shorten(dump_scalar(json(text))); }

std::string describe_json(const json& v) {
  switch (v.type()) {
    case json::value_t::array: {
      bool flat = v.size() <= 6;
      for (const json& e : v) flat = flat && e.is_primitive();
      if (flat) {
        return shorten(dump_scalar(v)) + " (an array of " + std::to_string(v.size()) +
               (v.size() == 1 ? " element)" : " elements)");
      }
      return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " element" : " elements");
    }
    case json::value_t::object:
      return v.empty() ? "{} (an empty object)"
                       : "an object with " + std::to_string(v.size()) +
                             (v.size() == 1 ? " key" : " keys");
    case json::value_t::string:
      return shorten(dump_scalar(v)) + " (a string)";
    case json::value_t::boolean:
      return dump_scalar(v) + " (a boolean)";
    case json::value_t::null:
      return "null";
    case json::value_t::number_float:
      if (!std::isfinite(v.get<double>())) return "a non-finite number";
      return dump_scalar(v);
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return dump_scalar(v);
    case json::value_t::binary:
    case json::value_t::discarded:
      break;
  }
  return std::string("a value of type ") + v.type_name();
}

json parse_json_strict(const std::string& text, const std::string& origin,
                       const JsonLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw InputFileError(origin, "", size_problem(text.size(), limits));
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputFileError(origin, "", "is empty; expected a JSON object (format " + limits.format +
                                         ")");
  }
  PathTracker tracker(origin, limits);
  try {
    return json::parse(text, [&tracker](int /*depth*/, json::parse_event_t event, json& parsed) {
      return tracker.on_event(event, parsed);
    });
  } catch (const json::out_of_range& e) {
    // nlohmann reports numbers beyond the range of a double (e.g. 1e400) this way.
    std::string what = e.what();
    const std::string marker = "parsing '";
    const std::size_t at = what.find(marker);
    std::string token;
    if (at != std::string::npos) {
      token = what.substr(at + marker.size());
      if (!token.empty() && token.back() == '\'') token.pop_back();
    }
    throw InputFileError(origin, tracker.pending_path(),
                         "must be a finite number; got " +
                             (token.empty() ? std::string("a number") : shorten(token)) +
                             ", which is out of the range of a double");
  } catch (const json::exception& e) {
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    throw InputFileError(origin, "", "is not valid JSON: " + what);
  }
}

json read_json_file(const std::string& path, const JsonLimits& limits) {
  namespace fs = std::filesystem;
  const std::string expected = "; expected a " + limits.format + " file (JSON)";
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    throw InputFileError(path, "", "no such file" + expected);
  }
  if (ec) throw InputFileError(path, "", "cannot be accessed: " + ec.message());
  if (!fs::is_regular_file(status)) {
    throw InputFileError(path, "", "is not a regular file" + expected);
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputFileError(path, "", "cannot be accessed: " + ec.message());
  if (size > limits.max_bytes) throw InputFileError(path, "", size_problem(size, limits));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputFileError(path, "", "cannot be opened for reading");
  // Read one byte beyond the size taken (a file that grew since is then too large or invalid);
  // never a buffer of the whole limit (10 ms per read under ASan for 1 MiB).
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputFileError(path, "", "could not be read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parse_json_strict(text, path, limits);
}

}  // namespace pmloci::geometry
