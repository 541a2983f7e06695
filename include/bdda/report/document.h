// A report as a list of blocks (headings, paragraphs, tables, images, lists), rendered both as
// Markdown and as one self-contained HTML page (images embedded as base64 data: URIs, so the
// page can be mailed or opened without its folder). `bdda paper` builds one; any other report
// (e.g. `bdda regress`) can build its own and get both files the same way.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace bdda::report {

// Inline text of every block is Markdown's small subset: `code`, **strong**, *emphasis* and
// [text](href); the HTML renderer translates exactly these and escapes everything else.
struct Block {
  enum class Kind { kHeading, kParagraph, kTable, kImage, kList };
  Kind kind = Kind::kParagraph;
  int level = 1;                               // heading
  std::string text;                            // heading, paragraph, image alt text
  std::string file;                            // image: PNG, relative to the report folder
  std::vector<std::string> header;             // table
  std::vector<std::vector<std::string>> rows;  // table
  int verdict_column = -1;                     // table: cells coloured by verdict_class()
  std::vector<std::string> items;              // list
};

class Document {
 public:
  explicit Document(std::string title) : title_(std::move(title)) {}
  void heading(int level, std::string text);
  void paragraph(std::string text);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows,
             int verdict_column = -1);
  void image(std::string file, std::string alt);
  void list(std::vector<std::string> items);

  const std::string& title() const { return title_; }
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::string title_;
  std::vector<Block> blocks_;
};

// "good", "warn" or "bad" for a verdict cell, by its first word: Identical / Agrees / equal /
// caught (a mutation) are good, "Differs in detail" and other partial words warn, DIFFERS /
// FAILED / MISSING / SURVIVED (a mutation) are bad;
// "" for anything else.
std::string verdict_class(std::string_view text);

std::string to_markdown(const Document& doc);
// Every image is read from base_dir/file and embedded; a missing or non-PNG file throws
// InputError naming it (a page with a broken picture is never written).
std::string to_html(const Document& doc, const std::string& base_dir);
// Writes both (creating or replacing the files).
void write_markdown(const Document& doc, const std::string& path);
void write_html(const Document& doc, const std::string& base_dir, const std::string& path);

// Helpers, exposed for tests and for other writers.
std::string base64(std::string_view bytes);
// The one escape for HTML and XML text and attribute values (the JUnit file uses it too):
// & < > " ' as references, C0 controls other than tab, CR and LF as a space.
std::string markup_escape(std::string_view text);
std::string inline_html(std::string_view markdown);  // the inline subset above, as HTML

}  // namespace bdda::report
