// `bdda board --fpga`: the FPGA board variant (sc_models/fpga/) in place of the DSP board.
#pragma once

#include <string>

#include "motion_options.h"

namespace bdda::cli {

// Runs the program on the FPGA board (host -> IDT7024 -> verilated rtl/fpga/bdda_board_top.v
// -> back) with the FPGA clock in MHz, writes the trace (and the summary), compares with the
// golden model and sets the exit code (1: the board did not finish or differs). fst: FST waves
// of the FPGA (empty: none).
void run_fpga_board_command(const MotionOptions& motion, double clock_mhz, const std::string& fst);

}  // namespace bdda::cli
