#pragma once
/// \file html_report.hpp
/// The HTML report of `pmloci analyze`: DIR/index.html with the recorded inputs and pmloci
/// version, sections of figures (SVG shown, PNG, gnuplot script and data linked) and links to
/// every other output file. Links are relative to DIR, so the directory can be moved or
/// published as it is. Other outputs join the report with a few lines: a section, then
/// add_figure() / add_file() with paths inside DIR.

#include <string>
#include <utility>
#include <vector>


namespace pmloci::report {

class Report {
 public:
  /// @param title page title; @param version the pmloci version recorded in the page.
  Report(std::string title, std::string version);

  /// Records one input (shown in the "Inputs" table in insertion order).
  void add_input(const std::string& name, const std::string& value);

  /// Starts a section; later add_text/add_figure/add_file go into it. Returns its index.
  std::size_t add_section(const std::string& heading, const std::string& text = "");
  /// A paragraph in the current section.
  void add_text(const std::string& text);
  /// An HTML fragment in the current section, after its paragraphs, written as given (the
  /// caller escapes its text; links in it are checked by broken_links()).
  void add_html(const std::string& html);
  /// A figure in the current section: the SVG shown as an image (or the PNG when `svg` is
  /// empty), with links to the PNG, the SVG, the script and the data. Paths relative to DIR;
  /// empty paths are skipped.
  void add_figure(const std::string& caption, const std::string& svg, const std::string& png,
                  const std::string& script, const std::string& data);
  /// A link to an output file (path relative to DIR) with a description, in the current
  /// section's file list.
  void add_file(const std::string& path, const std::string& description);

  /// The page (HTML5, UTF-8, no external resources).
  std::string html() const;

  /// Every relative path the page links to (figures, files), in order of appearance.
  std::vector<std::string> linked_paths() const;

 private:
  struct Figure {
    std::string caption, svg, png, script, data;
  };
  struct Section {
    std::string heading;
    std::vector<std::string> paragraphs;
    std::vector<std::string> html;
    std::vector<Figure> figures;
    std::vector<std::pair<std::string, std::string>> files;
  };
  Section& current();

  std::string title_, version_;
  std::vector<std::pair<std::string, std::string>> inputs_;
  std::vector<Section> sections_;
};

/// Text escaped for HTML (& < > " ').
std::string html_escape(const std::string& text);

/// The values of every href="..." and src="..." attribute of an HTML page, unescaped.
std::vector<std::string> html_links(const std::string& html);

/// The links of the page `index_path` that do not resolve to an existing file: absolute URLs
/// (with a scheme such as http:), absolute paths and paths through ".." count as broken too, as the report must be
/// self-contained; fragments (#...) are ignored. Empty when every link resolves.
std::vector<std::string> broken_links(const std::string& index_path);

}  // namespace pmloci::report
