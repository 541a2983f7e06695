// The report writer (document.h): Markdown and self-contained HTML.
#include "bdda/report/document.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bdda/error.h"

namespace bdda::report {
namespace {

// RFC 4648 §10 test vectors.
TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

// Bytes above 0x7f must not sign-extend: 0xff 0xfe 0xfd = 111111 111111 111011 111101.
TEST(Base64, HighBytes) {
  EXPECT_EQ(base64("\xff\xfe\xfd"), "//79");
}

TEST(Html, EscapesAndInlineMarkup) {
  EXPECT_EQ(markup_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  // The apostrophe (XML attribute quotes) and C0 controls, which XML 1.0 forbids: a space.
  EXPECT_EQ(markup_escape("it's"), "it&#39;s");
  EXPECT_EQ(markup_escape(std::string("a\x01"
                                      "b\tc\n")),
            "a b\tc\n");
  EXPECT_EQ(inline_html("run `gtkwave <f>` now"), "run <code>gtkwave &lt;f&gt;</code> now");
  EXPECT_EQ(inline_html("**PASSED**: *all*"), "<strong>PASSED</strong>: <em>all</em>");
  EXPECT_EQ(inline_html("[`w.vcd`](waves/w.vcd)"),
            "<a href=\"waves/w.vcd\"><code>w.vcd</code></a>");
  // A lone '*' (as in "3 * 4") stays a character.
  EXPECT_EQ(inline_html("3 * 4"), "3 * 4");
}

TEST(Html, VerdictClasses) {
  EXPECT_EQ(verdict_class("Identical"), "good");
  EXPECT_EQ(verdict_class("Agrees"), "good");
  EXPECT_EQ(verdict_class("equal, 3176 samples"), "good");
  EXPECT_EQ(verdict_class("Differs in detail: the mean agrees"), "warn");
  EXPECT_EQ(verdict_class("DIFFERS: tick 3"), "bad");
  EXPECT_EQ(verdict_class("FAILED: no image"), "bad");
  EXPECT_EQ(verdict_class("42"), "");
}

TEST(Markdown, TablesEscapePipes) {
  Document doc("T");
  doc.table({"a", "b"}, {{"x|y", "z"}});
  EXPECT_EQ(to_markdown(doc), "# T\n\n| a | b |\n|---|---|\n| x\\|y | z |\n\n");
}

TEST(Document, RowOfWrongWidthIsRefused) {
  Document doc("T");
  EXPECT_THROW(doc.table({"a", "b"}, {{"only one"}}), ValidationError);
}

class HtmlImages : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("bdda_html_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
  }
  std::filesystem::path dir_;
};

// The PNG signature (PNG spec §5.2) and three bytes: the data URI carries exactly their base64.
TEST_F(HtmlImages, EmbedsThePngAsDataUri) {
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + "abc";
  write("p.png", png);
  Document doc("Page");
  doc.image("p.png", "a plot");
  const std::string html = to_html(doc, dir_.string());
  EXPECT_NE(html.find("src=\"data:image/png;base64," + base64(png) + "\""), std::string::npos);
  EXPECT_NE(html.find("<figcaption>a plot</figcaption>"), std::string::npos);
  EXPECT_EQ(html.find("p.png\">"), std::string::npos) << "the page must not link the file";
}

TEST_F(HtmlImages, MissingImageNamesTheFile) {
  Document doc("Page");
  doc.image("gone.png", "lost");
  try {
    to_html(doc, dir_.string());
    FAIL() << "no error for a missing image";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gone.png"), std::string::npos) << e.what();
  }
}

TEST_F(HtmlImages, NonPngIsRefused) {
  write("fake.png", "GIF89a....");
  Document doc("Page");
  doc.image("fake.png", "fake");
  EXPECT_THROW(to_html(doc, dir_.string()), InputError);
}

TEST_F(HtmlImages, VerdictColumnIsColoured) {
  Document doc("Page");
  doc.table({"what", "verdict"}, {{"Identical", "Agrees"}, {"DIFFERS", "DIFFERS: x"}}, 1);
  const std::string html = to_html(doc, dir_.string());
  EXPECT_NE(html.find("<td>Identical</td><td class=\"good\">Agrees</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>DIFFERS</td><td class=\"bad\">DIFFERS: x</td>"), std::string::npos);
}

}  // namespace
}  // namespace bdda::report
