// The four paths of `bdda regress` (docs/regress.md): each runs a prepared case and returns its
// outcome as text (JSON), so that a path can run in a child process (SystemC elaborates once
// per process; board_job.h's in_child).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bdda/regress/check.h"
#include "bdda/regress/expect.h"
#include "bdda/sharc/image.h"

namespace bdda::cli {

struct RegressSettings {
  // Firmware images by DPRAM wait states and firmware fault switch ("" none; assembled before
  // forking, once per campaign).
  std::map<std::pair<int, std::string>, sharc::Image> firmware;
  // -D switches for the firmware (mutations, docs/regress.md); part of every assembly.
  std::vector<std::pair<std::string, std::string>> firmware_defines;
  bool firmware_coverage = true;  // collect the PM addresses the DSP executes
};

// The image for `wait_states` and the case's `fault` switch (FAULT_..., docs/faults.md; ""
// none); assembles it on first use: call in the parent.
const sharc::Image& regress_firmware(RegressSettings& settings, int wait_states,
                                     const std::string& fault = "");

// What a path run returns: the outcome, the DSP's executed PM addresses (board), and the
// DPRAM protocol items seen ("command:START", "error:DP_E_ABORTED", ...).
struct PathRun {
  regress::Outcome outcome;
  std::vector<std::uint32_t> pcs;
  std::vector<std::string> protocol;
};

// Runs `path` on the case in this process (board and fpga: call only in a child process).
PathRun run_path(const regress::Prepared& p, const std::string& path,
                 const RegressSettings& settings);

std::string to_text(const PathRun& r);
PathRun path_run_from_text(const std::string& text);

// Every protocol item the coverage counts (for the percentage).
std::vector<std::string> protocol_items();

}  // namespace bdda::cli
