#pragma once
/// \file figure_output.hpp
/// Internal helpers of the figures: the four file names of a figure and text output.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace pmloci::plotting::detail {

/// DIR/STEM.{dat,gp,svg,png}; creates DIR.
struct FigurePaths {
  std::string data, script, svg, png;
  /// File names (without the directory), as the script refers to them.
  std::string data_name() const { return std::filesystem::path(data).filename().string(); }
  std::string script_name() const { return std::filesystem::path(script).filename().string(); }
  std::string svg_name() const { return std::filesystem::path(svg).filename().string(); }
  std::string png_name() const { return std::filesystem::path(png).filename().string(); }
};

inline FigurePaths figure_paths(const std::string& dir, const std::string& stem) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path base = std::filesystem::path(dir) / stem;
  return {base.string() + ".dat", base.string() + ".gp", base.string() + ".svg",
          base.string() + ".png"};
}

/// Writes `text` to `path`. @throws std::runtime_error naming the file.
inline void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream os(path, std::ios::binary);
  os << text;
  if (!os) throw std::runtime_error("cannot write " + path);
}

/// Text safe inside a single-quoted gnuplot string (' doubled).
inline std::string gnuplot_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

/// Text inside a double-quoted gnuplot string: backslash and double quote escaped, newlines
/// written as \n (gnuplot breaks the line there).
inline std::string gnuplot_dquoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace pmloci::plotting::detail
