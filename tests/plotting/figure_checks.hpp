#pragma once
// Checks shared by the figure tests: SVG well-formedness (balanced tags), element counts, PNG
// header size and a not-blank test.

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace pmloci::plotting::test {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

/// Empty when `xml` is well formed as far as the nesting of its elements goes (every start tag
/// closed in order; comments, CDATA, processing instructions and the DOCTYPE skipped, quoted
/// attribute values may contain '>'); otherwise a description of the first problem.
inline std::string xml_nesting_error(const std::string& xml) {
  std::vector<std::string> open;
  std::size_t p = 0;
  int roots = 0;
  while ((p = xml.find('<', p)) != std::string::npos) {
    const auto skip_to = [&](const std::string& end) {
      const std::size_t q = xml.find(end, p);
      if (q == std::string::npos) return false;
      p = q + end.size();
      return true;
    };
    if (xml.compare(p, 4, "<!--") == 0) {
      if (!skip_to("-->")) return "unterminated comment";
      continue;
    }
    if (xml.compare(p, 9, "<![CDATA[") == 0) {
      if (!skip_to("]]>")) return "unterminated CDATA";
      continue;
    }
    if (xml.compare(p, 2, "<?") == 0) {
      if (!skip_to("?>")) return "unterminated processing instruction";
      continue;
    }
    if (xml.compare(p, 2, "<!") == 0) {
      if (!skip_to(">")) return "unterminated declaration";
      continue;
    }
    // A tag: find its end outside quotes.
    std::size_t q = p + 1;
    char quote = 0;
    for (; q < xml.size(); ++q) {
      if (quote) {
        if (xml[q] == quote) quote = 0;
      } else if (xml[q] == '"' || xml[q] == '\'') {
        quote = xml[q];
      } else if (xml[q] == '>') {
        break;
      }
    }
    if (q >= xml.size()) return "unterminated tag at " + std::to_string(p);
    const std::string tag = xml.substr(p + 1, q - p - 1);
    p = q + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\r\n", 1) - 1);
      if (open.empty()) return "closing </" + name + "> without an open element";
      if (open.back() != name) return "</" + name + "> closes <" + open.back() + ">";
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\r\n/"));
    if (open.empty()) ++roots;
    if (tag.back() != '/') open.push_back(name);
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  if (roots != 1) return "expected one root element, got " + std::to_string(roots);
  return "";
}

inline std::uint32_t big_endian_u32(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

/// PNG signature and IHDR size; a blank (single colour) image of this size compresses to a few
/// hundred bytes, so a drawn figure is well above `min_bytes`.
struct PngInfo {
  bool is_png = false;
  std::uint32_t width = 0, height = 0;
  std::size_t bytes = 0;
};
inline PngInfo png_info(const std::string& path) {
  const std::string png = read_file(path);
  PngInfo info;
  info.bytes = png.size();
  if (png.size() < 24 || png.compare(1, 3, "PNG") != 0) return info;
  info.is_png = true;
  info.width = big_endian_u32(png, 16);
  info.height = big_endian_u32(png, 20);
  return info;
}

}  // namespace pmloci::plotting::test
