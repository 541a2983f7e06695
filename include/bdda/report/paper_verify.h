// Step 2 of `bdda paper`: every other implementation (DSP board, FPGA board, RTL) run on the
// paper's programs and compared with the golden trace sample by sample, and the waves of a short
// program written by each path that can.
#pragma once

#include <string>
#include <vector>

#include "bdda/report/paper.h"
#include "bdda/report/paper_compute.h"

namespace bdda::report {

struct PathCheck {
  enum class Status { kEqual, kDiffers, kFailed };
  std::string path;  // VerificationPath::name
  double du = 0;
  Status status = Status::kFailed;
  std::size_t samples = 0;      // in the path's trace
  std::string detail;           // first divergence, or why it failed to run
  std::string notes;            // what the path reported (cycles, underruns, ...)
  std::string verdict() const;  // "equal, N samples" / "DIFFERS: ..." / "FAILED: ..."
};

std::vector<PathCheck> verify_paths(const PaperResults& results,
                                    const std::vector<VerificationPath>& paths);

struct WaveFile {
  std::string path;   // VerificationPath::name
  std::string file;   // relative to the report folder; empty when writing failed
  std::string hint;   // how to open it
  std::string save;   // the GTKWave save file copied next to it (in waves/), or ""
  std::string error;  // why there are no waves
};

// "RTL (Verilator)" -> "rtl_verilator".
std::string file_stem(const std::string& path_name);

// Writes OUT/waves/<stem>.<ext> for every path with a waves writer.
std::vector<WaveFile> write_waves(const PaperOptions& options, std::int32_t feed);

// The sha256 the contract (§4) gives for the golden trace of the paper case at du = 4e-4.
extern const char* const kContractDigest;

}  // namespace bdda::report
