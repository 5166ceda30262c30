// The report page: blocks of HTML and figures, put together into one
// self-contained file (inline CSS, figures as data URIs, no scripts, no
// external links).

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "hydrofit/report.h"

namespace hydrofit {
namespace report {
namespace {

const char kCss[] = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Helvetica, Arial,
       sans-serif; margin: 0 auto; max-width: 1000px; padding: 0 1.2em 3em;
       color: #1a1a1a; line-height: 1.45; }
h1 { font-size: 1.6em; margin-top: 1em; }
h2 { font-size: 1.3em; margin-top: 2em; border-bottom: 1px solid #ccc;
     padding-bottom: 0.2em; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 0.9em; }
caption { text-align: left; font-weight: 600; padding-bottom: 0.3em; }
th, td { border: 1px solid #d0d0d0; padding: 0.2em 0.6em; text-align: left;
         vertical-align: top; }
th { background: #f0f0f0; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
figure { margin: 1em 0 1.6em; }
figure img { max-width: 100%; height: auto; border: 1px solid #e0e0e0; }
figcaption { font-size: 0.9em; color: #333; margin-top: 0.3em; }
.note { background: #fff6d6; border-left: 4px solid #e6b800;
        padding: 0.4em 0.8em; margin: 0.8em 0; }
.missing { background: #f4f4f4; border: 1px dashed #aaa; padding: 1em; }
pre { background: #f7f7f7; border: 1px solid #e0e0e0; padding: 0.6em;
      overflow-x: auto; font-size: 0.85em; }
details { margin: 0.6em 0; }
summary { cursor: pointer; font-weight: 600; }
footer { margin-top: 3em; font-size: 0.85em; color: #555; }
code { font-size: 0.95em; }
)";

bool LooksNumeric(const std::string& s) {
  if (s.empty()) return false;
  size_t digits = 0;
  for (char c : s) {
    if (c >= '0' && c <= '9') {
      ++digits;
    } else if (c != '-' && c != '+' && c != '.' && c != 'e' && c != 'E') {
      return false;
    }
  }
  return digits > 0;
}

}  // namespace

std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Base64(const std::string& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

void ReportPage::Section(const std::string& id, const std::string& title) {
  contents_.emplace_back(id, title);
  blocks_.push_back(
      {Block::Kind::kHtml,
       "<h2 id=\"" + HtmlEscape(id) + "\">" + HtmlEscape(title) + "</h2>\n",
       0});
}

void ReportPage::Subheading(const std::string& text) {
  blocks_.push_back(
      {Block::Kind::kHtml, "<h3>" + HtmlEscape(text) + "</h3>\n", 0});
}

void ReportPage::Paragraph(const std::string& text) {
  blocks_.push_back(
      {Block::Kind::kHtml, "<p>" + HtmlEscape(text) + "</p>\n", 0});
}

void ReportPage::Note(const std::string& text) {
  notes_.push_back(text);
  blocks_.push_back({Block::Kind::kHtml,
                     "<p class=\"note\">" + HtmlEscape(text) + "</p>\n", 0});
}

void ReportPage::List(const std::vector<std::string>& items,
                      const std::string& empty_text) {
  std::string h;
  if (items.empty()) {
    h = "<p>" + HtmlEscape(empty_text) + "</p>\n";
  } else {
    h = "<ul>\n";
    for (const std::string& item : items) {
      h += "<li>" + HtmlEscape(item) + "</li>\n";
    }
    h += "</ul>\n";
  }
  blocks_.push_back({Block::Kind::kHtml, h, 0});
}

void ReportPage::Table(const std::string& caption,
                       const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string h = "<table>\n";
  if (!caption.empty()) h += "<caption>" + HtmlEscape(caption) + "</caption>\n";
  h += "<tr>";
  for (const std::string& c : header) h += "<th>" + HtmlEscape(c) + "</th>";
  h += "</tr>\n";
  for (const std::vector<std::string>& row : rows) {
    h += "<tr>";
    for (size_t j = 0; j < std::max(row.size(), header.size()); ++j) {
      const std::string cell = j < row.size() ? row[j] : "";
      h += LooksNumeric(cell) ? "<td class=\"n\">" : "<td>";
      h += HtmlEscape(cell) + "</td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n";
  blocks_.push_back({Block::Kind::kHtml, h, 0});
}

void ReportPage::Preformatted(const std::string& summary,
                              const std::string& text, bool open) {
  blocks_.push_back({Block::Kind::kHtml,
                     std::string("<details") + (open ? " open" : "") +
                         "><summary>" + HtmlEscape(summary) +
                         "</summary>\n<pre>" + HtmlEscape(text) +
                         "</pre>\n</details>\n",
                     0});
}

void ReportPage::AddFigure(Figure figure) {
  blocks_.push_back({Block::Kind::kFigure, "", figures_.size()});
  figures_.push_back(std::move(figure));
}

std::string ReportPage::Html(const std::string& title,
                             const std::vector<std::string>& png,
                             const std::string& missing,
                             const std::string& plots_folder,
                             const std::string& top_note,
                             const std::string& footer) const {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, "
      "initial-scale=1\">\n<title>" +
      HtmlEscape(title) + "</title>\n<style>" + kCss +
      "</style>\n</head>\n<body>\n<h1>" + HtmlEscape(title) + "</h1>\n";
  if (!top_note.empty()) {
    h += "<p class=\"note\">" + HtmlEscape(top_note) + "</p>\n";
  }
  h += "<nav>\n<p><strong>Contents</strong></p>\n<ul>\n";
  for (const auto& c : contents_) {
    h += "<li><a href=\"#" + HtmlEscape(c.first) + "\">" +
         HtmlEscape(c.second) + "</a></li>\n";
  }
  h += "</ul>\n";
  if (!figures_.empty()) {
    h += "<p><strong>Figures</strong></p>\n<ol>\n";
    for (size_t k = 0; k < figures_.size(); ++k) {
      const bool drawn = k < png.size() && !png[k].empty();
      h += "<li>" +
           (drawn ? "<a href=\"#figure-" + std::to_string(k + 1) + "\">"
                  : std::string()) +
           "<code>" + HtmlEscape(plots_folder + "/" + figures_[k].file) +
           "</code>" + (drawn ? "</a>" : " (not drawn)") + "</li>\n";
    }
    h += "</ol>\n";
  }
  h += "</nav>\n";
  for (const Block& b : blocks_) {
    if (b.kind == Block::Kind::kHtml) {
      h += b.html;
      continue;
    }
    const Figure& f = figures_[b.figure];
    const std::string label = "Figure " + std::to_string(b.figure + 1);
    const std::string name = plots_folder + "/" + f.file;
    h += "<figure id=\"figure-" + std::to_string(b.figure + 1) + "\">\n";
    if (b.figure < png.size() && !png[b.figure].empty()) {
      h += "<img src=\"data:image/png;base64," + Base64(png[b.figure]) +
           "\" alt=\"" + HtmlEscape(label + ": " + f.caption) + "\">\n";
    } else {
      h += "<div class=\"missing\">" + HtmlEscape(missing) + "</div>\n";
    }
    h += "<figcaption><strong>" + HtmlEscape(label) + "</strong> (<code>" +
         HtmlEscape(name) + "</code>). " + HtmlEscape(f.caption) +
         "</figcaption>\n</figure>\n";
  }
  h += "<footer>" + HtmlEscape(footer) + "</footer>\n</body>\n</html>\n";
  return h;
}

}  // namespace report
}  // namespace hydrofit
