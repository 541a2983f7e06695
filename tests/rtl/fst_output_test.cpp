// FST waves through bdda::io::OutputFile (bdda/rtl/fst_output.h): the writer fills a temporary
// beside the destination, a whole FST is renamed onto it, a cut one is refused and removed.
#include "bdda/rtl/fst_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bdda/golden/types.h"
#include "bdda/io/output_file.h"
#include "bdda/rtl/harness.h"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("bdda_fst_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The one-block program of hand_case_test.cpp, with waves.
void run_with_waves(const std::string& writer_path) {
  bdda::rtl::Options options;
  options.feed = 2;
  options.taps = 2;
  options.fst_path = writer_path;
  bdda::rtl::run_blocks({0, 0, 0}, {bdda::Point{3, 4, 0}}, options);
}

std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(d); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

TEST(FstOutput, WholeFileIsRenamedOntoTheDestination) {
  const fs::path d = fresh_dir("whole");
  const std::string path = (d / "w.fst").string();
  {
    bdda::rtl::FstOutput fst(path);
    EXPECT_NE(fst.writer_path(), path);
    EXPECT_EQ(fs::path(fst.writer_path()).parent_path(), d);
    run_with_waves(fst.writer_path());
    EXPECT_FALSE(fs::exists(path));  // not before commit
    fst.commit();
  }
  EXPECT_TRUE(bdda::rtl::fst_complete(path));
  EXPECT_EQ(entries(d), 1u);  // no temporary, no .hier left
  fs::remove_all(d);
}

TEST(FstOutput, CutFileIsRefusedAndRemoved) {
  const fs::path d = fresh_dir("cut");
  const std::string path = (d / "w.fst").string();
  {
    bdda::rtl::FstOutput fst(path);
    run_with_waves(fst.writer_path());
    // What a full disk leaves: the file ends early.
    fs::resize_file(fst.writer_path(), fs::file_size(fst.writer_path()) / 2);
    EXPECT_FALSE(bdda::rtl::fst_complete(fst.writer_path()));
    try {
      fst.commit();
      FAIL() << "a cut FST was committed";
    } catch (const bdda::io::OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("w.fst: error: the FST writer left an incomplete file"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

TEST(FstOutput, NoPathNoFile) {
  bdda::rtl::FstOutput fst("");
  EXPECT_EQ(fst.writer_path(), "");
  fst.commit();  // nothing to do
}

TEST(FstOutput, NotAnFstIsIncomplete) {
  const fs::path d = fresh_dir("text");
  std::ofstream(d / "x.fst") << "not an FST file\n";
  EXPECT_FALSE(bdda::rtl::fst_complete((d / "x.fst").string()));
  EXPECT_FALSE(bdda::rtl::fst_complete((d / "missing.fst").string()));
  fs::remove_all(d);
}

}  // namespace
