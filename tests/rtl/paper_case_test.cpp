// The paper's case through the RTL (Verilator): the contract's numbers and the golden trace.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/golden/trace.h"
#include "bdda/rtl/harness.h"

namespace {

std::string sha256_of_file(const std::string& path) {
  const std::string command = "sha256sum '" + path + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {};
  char digest[65] = {};
  if (std::fscanf(pipe.get(), "%64s", digest) != 1) return {};
  return digest;
}

class RtlPaperCase : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    program_ = new bdda::Program(bdda::segment_part(bdda::paper_part(), 4e-4));
    bdda::rtl::Options options;  // F = 400, N = 16 (contract §4)
    result_ = new bdda::rtl::Result(bdda::rtl::run_program(*program_, options));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete program_;
  }
  static bdda::Program* program_;
  static bdda::rtl::Result* result_;
};
bdda::Program* RtlPaperCase::program_ = nullptr;
bdda::rtl::Result* RtlPaperCase::result_ = nullptr;

TEST_F(RtlPaperCase, ContractNumbers) {
  const auto& s = result_->trace.samples;
  ASSERT_EQ(s.size(), 3176u);            // T
  EXPECT_EQ(result_->entries, 1264104);  // L
  EXPECT_EQ(s[0], (bdda::Sample{1, {-18, -18, 0}, 25}));
  EXPECT_EQ(s[1], (bdda::Sample{2, {-53, -53, 0}, 50}));
  EXPECT_EQ(s[2], (bdda::Sample{3, {-106, -106, 0}, 75}));
  EXPECT_EQ(s.back(), (bdda::Sample{3176, {0, 0, 0}, 7}));
  EXPECT_EQ(result_->underruns, 0);
  EXPECT_EQ(result_->rejected_blocks, 0);
  EXPECT_EQ(result_->tick_overruns, 0);
  EXPECT_EQ(result_->stream_overflows, 0);
}

TEST_F(RtlPaperCase, TraceFileHasTheContractsSha256) {
  const auto path = (std::filesystem::temp_directory_path() / "bdda_rtl_paper_trace.csv").string();
  bdda::write_trace_csv(path, result_->trace);
  EXPECT_EQ(sha256_of_file(path),
            "0b6302edd0577f262466a53f39fc89e1e73810df547aa676ca61287ce03ff2c8");
  std::filesystem::remove(path);
}

TEST_F(RtlPaperCase, EqualsTheGoldenTrace) {
  const auto golden = bdda::run_buffered_dda(*program_, 400, 16);
  EXPECT_EQ(bdda::first_divergence(golden, result_->trace), "");
}

}  // namespace
