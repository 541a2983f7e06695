// One regression case (docs/regress.md "Case file"): a G-code program or raw blocks, motion
// parameters, board timing and fault injections; everything a path needs to run it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bdda/golden/types.h"

namespace bdda::regress {

// Board timing knobs (docs/regress.md "Cases"); none may change the trace.
struct BoardTiming {
  double dsp_clock_mhz = 40;
  std::uint64_t quantum_cycles = 1u << 20;  // the DSP model's TLM quantum
  int wait_states = 1;                      // EB0WS of the firmware's WAIT register (0..7)
  double dpram_access_ns = 25;              // IDT7024 access time
  double isa_access_ns = 1000;              // one host ISA cycle
  bool use_interrupt = true;                // host drains on INT_L (else polls only)
  double poll_us = 500;                     // host poll interval
};

struct RawBlocks {
  Point start{};
  std::vector<Point> blocks;  // sent as they are, no host splitting
};

struct Case {
  std::uint64_t seed = 0;
  std::uint64_t index = 0;
  std::string kind;   // docs/regress.md "Cases"
  std::string gcode;  // the program (also for raw-block cases: its text form, for the reader)
  double du = 4e-3;
  std::int32_t feed = 400;  // F, BLU per tick
  int taps = 16;
  double dt_ms = 2;
  BoardTiming board;
  double fpga_clock_mhz = 50;
  bool has_raw_blocks = false;
  RawBlocks raw;
  double abort_after_us = 0;          // host sends DP_CMD_ABORT then (0: never)
  double feed_override_after_us = 0;  // host sends DP_CMD_FEED with feed_override then (0: never)
  std::int32_t feed_override = 0;
  std::int64_t corrupt_after_blocks = -1;  // host publishes a bad DP_BLK_WR then (-1: never)
  std::int64_t stop_draining_after = -1;   // host stops taking samples then (-1: never)
  // A bad command (docs/dpram-protocol.md "When the DSP acts"): the cycle-start word the host
  // sends instead of DP_CMD_START (0: DP_CMD_START), or a word it sends once the trace holds
  // extra_command_after_samples samples (0: none).
  std::int32_t start_command = 0;
  std::int32_t extra_command = 0;
  std::int64_t extra_command_after_samples = 0;
  // A host that stalls feeding: after hold_blocks_after blocks it sends no more until the trace
  // holds hold_blocks_until_samples samples, so the DSP's ring runs dry (-1: never).
  std::int64_t hold_blocks_after = -1;
  std::int64_t hold_blocks_until_samples = 0;
  // A firmware fault switch (`#ifdef FAULT_...` of firmware/bdda.asm, docs/faults.md) the DSP
  // board's firmware is assembled with ("": none).
  std::string firmware_fault;
  std::string fault;  // test seam: the path whose samples are perturbed (docs/regress.md)

  std::string name() const;  // case-SEED-INDEX
};

nlohmann::json to_json(const Case& c);
// Throws bdda::InputError naming `file` for a document that is not a case.
Case case_from_json(const nlohmann::json& j, const std::string& file);
void save_case(const std::string& path, const Case& c);
Case load_case(const std::string& path);

}  // namespace bdda::regress
