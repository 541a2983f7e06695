// Markdown and self-contained HTML renderings of a report Document (see document.h).
#include "bdda/report/document.h"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "bdda/error.h"

namespace bdda::report {

void Document::heading(int level, std::string text) {
  Block b;
  b.kind = Block::Kind::kHeading;
  b.level = level;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void Document::paragraph(std::string text) {
  Block b;
  b.kind = Block::Kind::kParagraph;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void Document::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows,
                     int verdict_column) {
  for (const auto& row : rows)
    if (row.size() != header.size())
      throw ValidationError(fmt::format("report table: a row has {} cells, the header {}",
                                        row.size(), header.size()));
  Block b;
  b.kind = Block::Kind::kTable;
  b.header = std::move(header);
  b.rows = std::move(rows);
  b.verdict_column = verdict_column;
  blocks_.push_back(std::move(b));
}

void Document::image(std::string file, std::string alt) {
  Block b;
  b.kind = Block::Kind::kImage;
  b.file = std::move(file);
  b.text = std::move(alt);
  blocks_.push_back(std::move(b));
}

void Document::list(std::vector<std::string> items) {
  Block b;
  b.kind = Block::Kind::kList;
  b.items = std::move(items);
  blocks_.push_back(std::move(b));
}

std::string verdict_class(std::string_view text) {
  auto starts = [&](std::string_view word) { return text.substr(0, word.size()) == word; };
  if (starts("DIFFERS") || starts("FAILED") || starts("MISSING") || starts("SURVIVED"))
    return "bad";
  if (starts("Identical") || starts("Agrees") || starts("equal") || starts("caught")) return "good";
  if (starts("Differs") || starts("Partly")) return "warn";
  return "";
}

namespace {

std::string md_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out.push_back(c);
  }
  return out;
}

std::string md_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += " " + md_cell(c) + " |";
  return out + "\n";
}

}  // namespace

std::string to_markdown(const Document& doc) {
  std::ostringstream md;
  md << "# " << doc.title() << "\n\n";
  for (const Block& b : doc.blocks()) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        md << std::string(static_cast<std::size_t>(b.level), '#') << " " << b.text << "\n\n";
        break;
      case Block::Kind::kParagraph:
        md << b.text << "\n\n";
        break;
      case Block::Kind::kTable: {
        md << md_row(b.header) << "|";
        for (std::size_t i = 0; i < b.header.size(); ++i) md << "---|";
        md << "\n";
        for (const auto& row : b.rows) md << md_row(row);
        md << "\n";
        break;
      }
      case Block::Kind::kImage:
        md << "![" << b.text << "](" << b.file << ")\n\n";
        break;
      case Block::Kind::kList:
        for (const auto& item : b.items) md << "- " << item << "\n";
        md << "\n";
        break;
    }
  }
  return md.str();
}

std::string base64(std::string_view bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {digits[n >> 18], digits[(n >> 12) & 63], digits[(n >> 6) & 63], digits[n & 63]};
  }
  if (i + 1 == bytes.size()) {  // one byte left: two digits and "=="
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    out += {digits[n >> 18], digits[(n >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {  // two bytes left: three digits and "="
    const unsigned n =
        static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += {digits[n >> 18], digits[(n >> 12) & 63], digits[(n >> 6) & 63], '='};
  }
  return out;
}

std::string markup_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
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
        out += "&#39;";  // &apos; is XML's and HTML5's, not HTML 4's; &#39; is all three's
        break;
      default:
        // XML 1.0 forbids the other C0 controls even as references; HTML calls them errors.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r')
          out += ' ';
        else
          out.push_back(c);
    }
  }
  return out;
}

std::string inline_html(std::string_view s) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '`') {
      const auto end = s.find('`', i + 1);
      if (end != std::string_view::npos) {
        out += "<code>" + markup_escape(s.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    } else if (c == '*') {
      const bool strong = s.substr(i, 2) == "**";
      const std::string_view mark = strong ? "**" : "*";
      const auto end = s.find(mark, i + mark.size());
      if (end != std::string_view::npos && end > i + mark.size()) {
        const char* tag = strong ? "strong" : "em";
        out += fmt::format("<{}>{}</{}>", tag,
                           inline_html(s.substr(i + mark.size(), end - i - mark.size())), tag);
        i = end + mark.size();
        continue;
      }
    } else if (c == '[') {
      const auto mid = s.find("](", i);
      const auto end = mid == std::string_view::npos ? mid : s.find(')', mid);
      if (end != std::string_view::npos) {
        out += "<a href=\"" + markup_escape(s.substr(mid + 2, end - mid - 2)) + "\">" +
               inline_html(s.substr(i + 1, mid - i - 1)) + "</a>";
        i = end + 1;
        continue;
      }
    }
    out += markup_escape(std::string_view(&c, 1));
    ++i;
  }
  return out;
}

namespace {

const char* kStyle = R"(
body { font-family: sans-serif; max-width: 1100px; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 90%; }
th, td { border: 1px solid #bbb; padding: 0.3em 0.5em; vertical-align: top; text-align: left; }
th { background: #eee; }
td.good { background: #d9f2d9; } td.warn { background: #fff2cc; } td.bad { background: #f8d0d0; }
img { max-width: 100%; border: 1px solid #ddd; margin: 0.5em 0; }
code { background: #f4f4f4; padding: 0 0.2em; }
)";

std::string read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot read the image for the HTML report");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) != 0)
    throw InputError(path, 0, 0, "not a PNG file (no PNG signature)");
  return bytes;
}

}  // namespace

std::string to_html(const Document& doc, const std::string& base_dir) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << markup_escape(doc.title()) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
    << "<h1>" << inline_html(doc.title()) << "</h1>\n";
  for (const Block& b : doc.blocks()) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        h << fmt::format("<h{0}>{1}</h{0}>\n", b.level, inline_html(b.text));
        break;
      case Block::Kind::kParagraph:
        h << "<p>" << inline_html(b.text) << "</p>\n";
        break;
      case Block::Kind::kTable: {
        h << "<table>\n<tr>";
        for (const auto& c : b.header) h << "<th>" << inline_html(c) << "</th>";
        h << "</tr>\n";
        for (const auto& row : b.rows) {
          h << "<tr>";
          for (std::size_t i = 0; i < row.size(); ++i) {
            const std::string cls =
                static_cast<int>(i) == b.verdict_column ? verdict_class(row[i]) : "";
            h << (cls.empty() ? "<td>" : "<td class=\"" + cls + "\">") << inline_html(row[i])
              << "</td>";
          }
          h << "</tr>\n";
        }
        h << "</table>\n";
        break;
      }
      case Block::Kind::kImage:
        h << "<figure><img alt=\"" << markup_escape(b.text) << "\" title=\""
          << markup_escape(b.file) << "\" src=\"data:image/png;base64,"
          << base64(read_png(base_dir + "/" + b.file)) << "\"><figcaption>" << inline_html(b.text)
          << "</figcaption></figure>\n";
        break;
      case Block::Kind::kList:
        h << "<ul>\n";
        for (const auto& item : b.items) h << "<li>" << inline_html(item) << "</li>\n";
        h << "</ul>\n";
        break;
    }
  }
  h << "</body>\n</html>\n";
  return h.str();
}

namespace {
void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, 0, 0, "cannot open for writing");
  out << text;
  if (!out) throw InputError(path, 0, 0, "write failed");
}
}  // namespace

void write_markdown(const Document& doc, const std::string& path) {
  write_text(path, to_markdown(doc));
}

void write_html(const Document& doc, const std::string& base_dir, const std::string& path) {
  write_text(path, to_html(doc, base_dir));
}

}  // namespace bdda::report
