// One board simulation from start to end (one SystemC elaboration: call once per process).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <systemc>

#include "adsp21062/core/core.h"
#include "bdda/sharc/image.h"
#include "board/board_config.h"
#include "host/host.h"

namespace bdda::sc {

struct BoardRun {
  HostReport host;                  // how the host stopped, the DSP's final status words
  std::vector<HostSample> samples;  // the host's trace
  std::string dsp_error;            // the ISS stopped on this (empty: it did not)
  uint64_t cycles = 0;              // DSP cycles simulated (incl. IDLE)
  uint64_t instructions = 0;        // DSP instructions executed
  uint64_t core_cycles = 0;         // the ISS's cycle count, which cycles_by_cause sums to
  sharc::iss::CauseCycles cycles_by_cause{};  // docs/sharc-timing.md §1b
  uint64_t dsp_accesses = 0;                  // external accesses of the DSP
  uint64_t dsp_busy_stalls = 0;               // of them held by BUSY
  uint64_t dsp_busy_unheld = 0;        // of those, ended early by a wait mode that ignores ACK
  uint64_t ordering_violations = 0;    // IDT7024: accesses presented out of time order (0)
  uint64_t timer_ticks = 0;            // expiries of the board timer
  uint64_t lost_timer_interrupts = 0;  // timer pulses the DSP never serviced (Adsp21062)
  unsigned block_slots = 0;            // ring geometry the firmware published in the DPRAM
  unsigned sample_slots = 0;
  bool geometry_as_configured = false;
  uint16_t status_at_end = 0;  // DP_STATUS in the DPRAM when the simulation ended
  uint16_t samples_posted_at_end =
      0;  // DP_SMP_WR then  // equal to BoardConfig::block_slots / sample_slots
  double simulated_seconds = 0;
  double host_seconds = 0;  // wall-clock time of the simulation
};

// The firmware image of config.firmware_image: a text image (docs/sharc-image-format.md), or an
// assembly source (.asm, assembled now with firmware/ as include directory).
sharc::Image load_firmware(const std::string& path, const std::string& include_dir = "");

// Called once the board is built, before the simulation starts: returns the commit hook to
// attach to the DSP core (the timing-budget profiler, a scoreboard), or nullptr. The hook must
// outlive run_board(); the core does not.
using CoreHookFactory = std::function<sharc::iss::CommitHook*(sharc::iss::Core& core)>;

// Elaborates the board, simulates until the host is done, the DSP stops on an error, or `limit`.
BoardRun run_board(const BoardConfig& config, const MotionProgram& program,
                   const sharc::Image& firmware, sc_core::sc_time limit,
                   const CoreHookFactory& hook = {});

}  // namespace bdda::sc
