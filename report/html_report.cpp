#include "report/html_report.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace pmloci::report {

Report::Report(std::string title, std::string version)
    : title_(std::move(title)), version_(std::move(version)) {}

void Report::add_input(const std::string& name, const std::string& value) {
  inputs_.emplace_back(name, value);
}

std::size_t Report::add_section(const std::string& heading, const std::string& text) {
  sections_.push_back(Section{heading, {}, {}, {}, {}});
  if (!text.empty()) sections_.back().paragraphs.push_back(text);
  return sections_.size() - 1;
}

Report::Section& Report::current() {
  if (sections_.empty()) add_section("Outputs");
  return sections_.back();
}

void Report::add_text(const std::string& text) { current().paragraphs.push_back(text); }

void Report::add_html(const std::string& html) { current().html.push_back(html); }

void Report::add_figure(const std::string& caption, const std::string& svg,
                        const std::string& png, const std::string& script,
                        const std::string& data) {
  current().figures.push_back(Figure{caption, svg, png, script, data});
}

void Report::add_file(const std::string& path, const std::string& description) {
  current().files.emplace_back(path, description);
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

std::string link(const std::string& path, const std::string& text) {
  return "<a href=\"" + html_escape(path) + "\">" + html_escape(text) + "</a>";
}

std::string unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '&') {
      out += text[i];
      continue;
    }
    const std::size_t end = text.find(';', i);
    if (end == std::string::npos) {
      out += text[i];
      continue;
    }
    const std::string entity = text.substr(i, end - i + 1);
    if (entity == "&amp;") out += '&';
    else if (entity == "&lt;") out += '<';
    else if (entity == "&gt;") out += '>';
    else if (entity == "&quot;") out += '"';
    else if (entity == "&#39;") out += '\'';
    else out += entity;
    i = end;
  }
  return out;
}

}  // namespace

std::string Report::html() const {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>"
    << html_escape(title_) << "</title>\n<style>\n"
    << "body{font-family:sans-serif;max-width:1250px;margin:1em auto;padding:0 1em;color:#222}\n"
    << "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 8px;"
       "text-align:left;vertical-align:top}\n"
    << "figure{margin:1em 0;border-top:1px solid #ddd;padding-top:.5em}"
       "figure img{max-width:100%;height:auto}\n"
    << "figcaption{font-size:90%}\n</style>\n</head>\n<body>\n"
    << "<h1>" << html_escape(title_) << "</h1>\n"
    << "<p>Written by pmloci " << html_escape(version_) << ".</p>\n";
  h << "<h2 id=\"inputs\">Inputs</h2>\n<table>\n";
  for (const auto& [name, value] : inputs_) {
    h << "<tr><th>" << html_escape(name) << "</th><td>" << html_escape(value) << "</td></tr>\n";
  }
  h << "<tr><th>pmloci version</th><td>" << html_escape(version_) << "</td></tr>\n</table>\n";
  if (!sections_.empty()) {
    h << "<p>Contents:";
    for (std::size_t s = 0; s < sections_.size(); ++s) {
      h << (s ? " &middot; " : " ") << "<a href=\"#section-" << s + 1 << "\">"
        << html_escape(sections_[s].heading) << "</a>";
    }
    h << "</p>\n";
  }
  for (std::size_t s = 0; s < sections_.size(); ++s) {
    const Section& section = sections_[s];
    h << "<h2 id=\"section-" << s + 1 << "\">" << html_escape(section.heading) << "</h2>\n";
    for (const std::string& p : section.paragraphs) h << "<p>" << html_escape(p) << "</p>\n";
    for (const std::string& fragment : section.html) h << fragment;
    for (const Figure& f : section.figures) {
      const std::string shown = !f.svg.empty() ? f.svg : f.png;
      h << "<figure>\n";
      if (!shown.empty()) {
        h << "<img src=\"" << html_escape(shown) << "\" alt=\"" << html_escape(f.caption)
          << "\"/>\n";
      }
      h << "<figcaption>" << html_escape(f.caption);
      std::string links;
      for (const auto& [path, text] :
           {std::pair{f.png, std::string("PNG")}, {f.svg, "SVG"}, {f.script, "gnuplot script"},
            {f.data, "data"}}) {
        if (path.empty()) continue;
        links += (links.empty() ? "" : ", ") + link(path, text);
      }
      if (!links.empty()) h << " (" << links << ")";
      h << "</figcaption>\n</figure>\n";
    }
    if (!section.files.empty()) {
      h << "<ul>\n";
      for (const auto& [path, description] : section.files) {
        h << "<li>" << link(path, path) << " &mdash; " << html_escape(description) << "</li>\n";
      }
      h << "</ul>\n";
    }
  }
  h << "</body>\n</html>\n";
  return h.str();
}

std::vector<std::string> Report::linked_paths() const {
  std::vector<std::string> out;
  for (const Section& s : sections_) {
    for (const Figure& f : s.figures) {
      for (const std::string* p : {&f.svg, &f.png, &f.script, &f.data}) {
        if (!p->empty()) out.push_back(*p);
      }
    }
    for (const auto& file : s.files) out.push_back(file.first);
  }
  return out;
}

std::vector<std::string> html_links(const std::string& html) {
  std::vector<std::string> out;
  for (const std::string attribute : {"href=\"", "src=\""}) {
    for (std::size_t p = html.find(attribute); p != std::string::npos;
         p = html.find(attribute, p + 1)) {
      // Only whole attribute names (preceded by a blank).
      if (p == 0 || (html[p - 1] != ' ' && html[p - 1] != '\n' && html[p - 1] != '\t')) continue;
      const std::size_t start = p + attribute.size();
      const std::size_t end = html.find('"', start);
      if (end == std::string::npos) break;
      out.push_back(unescape(html.substr(start, end - start)));
    }
  }
  return out;
}

std::vector<std::string> broken_links(const std::string& index_path) {
  namespace fs = std::filesystem;
  std::ifstream in(index_path, std::ios::binary);
  if (!in) return {index_path};
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  const fs::path dir = fs::path(index_path).parent_path();
  std::vector<std::string> broken;
  for (const std::string& target : html_links(html)) {
    if (!target.empty() && target[0] == '#') continue;
    const std::string path = target.substr(0, target.find('#'));
    const bool has_scheme = path.find(':') != std::string::npos;
    std::error_code ec;
    bool escapes = false;  // a ".." component leaves DIR
    for (const fs::path& part : fs::path(path)) escapes = escapes || part == "..";
    if (path.empty() || has_scheme || escapes || fs::path(path).is_absolute() ||
        !fs::is_regular_file(dir / path, ec)) {
      broken.push_back(target);
    }
  }
  return broken;
}

}  // namespace pmloci::report
