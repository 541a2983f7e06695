#include "board/board_run.h"

#include <chrono>

#include "bdda/sharc/assembler.h"
#include "board/asan_main_stack.h"
#include "board/board.h"
#include "board/vcd_trace.h"
#include "dpram_protocol.h"

namespace bdda::sc {

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

sharc::Image load_firmware(const std::string& path, const std::string& include_dir) {
  if (!ends_with(path, ".asm")) return sharc::load_image(path);
  sharc::AssembleOptions options;
  if (!include_dir.empty()) options.include_dirs.push_back(include_dir);
  return sharc::assemble_file(path, options).image;
}

BoardRun run_board(const BoardConfig& config, const MotionProgram& program,
                   const sharc::Image& firmware, sc_core::sc_time limit,
                   const CoreHookFactory& hook) {
  // The kernel's notes ("simulation stopped by user", the VCD timescale) are not news here.
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  VcdTrace vcd(config.vcd_file);
  Board board("board", config, program, firmware);
  if (vcd) board.trace(vcd.file());
  if (hook) board.dsp.core().set_commit_hook(hook(board.dsp.core()));

  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_start(limit);
  asan_back_on_main_stack();
  const auto t1 = std::chrono::steady_clock::now();
  vcd.close();

  BoardRun r;
  r.host = board.host.report();
  r.samples = board.host.trace();
  r.dsp_error = board.dsp.error();
  r.cycles = board.dsp.cycles();
  r.core_cycles = board.dsp.core().cycle();
  r.cycles_by_cause = board.dsp.core().cycles_by_cause();
  // The cycles the wrapper slept in IDLE (Adsp21062::cycles) are idle too: the causes sum to
  // r.cycles.
  r.cycles_by_cause[int(sharc::iss::Cause::Idle)] += r.cycles - r.core_cycles;
  r.instructions = board.dsp.instructions();
  r.dsp_accesses = board.dsp.external_accesses();
  r.dsp_busy_stalls = board.dsp.busy_stalls();
  r.dsp_busy_unheld = board.dsp.busy_unheld();
  r.ordering_violations = board.dpram.ordering_violations();
  r.timer_ticks = board.timer.expiries();
  r.lost_timer_interrupts = board.dsp.lost_interrupts(config.timer_irq);
  r.block_slots = board.dpram.peek(DP_BLK_SLOTS);
  r.sample_slots = board.dpram.peek(DP_SMP_SLOTS);
  r.status_at_end = board.dpram.peek(DP_STATUS);
  r.samples_posted_at_end = board.dpram.peek(DP_SMP_WR);
  r.geometry_as_configured =
      r.block_slots == config.block_slots && r.sample_slots == config.sample_slots;
  r.simulated_seconds = sc_core::sc_time_stamp().to_seconds();
  r.host_seconds = std::chrono::duration<double>(t1 - t0).count();
  return r;
}

}  // namespace bdda::sc
