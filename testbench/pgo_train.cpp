// The training run of the RTL models' profile-guided optimization (testbench/CMakeLists.txt,
// docs/fpga.md "Speed"): the instrumented checked and fast models, driven by the instrumented
// harness, on a program that is not the benchmark's (bench_rtl runs the paper case): the G-code
// program given as argv[1] (examples/mixed.nc), at two feeds and filter lengths. Each run must
// equal the golden model sample by sample, so that a profile is never taken from a broken model.
#include <cstdio>
#include <exception>
#include <string>

#include "bdda/golden/gcode.h"
#include "bdda/golden/methods.h"
#include "bdda/golden/program.h"
#include "bdda/rtl/harness.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PROGRAM.nc\n", argv[0]);
    return 2;
  }
  try {
    const bdda::Program program = bdda::segment_part(bdda::parse_gcode_file(argv[1]), 1e-3);
    struct Setting {
      std::int32_t feed;
      int taps;
    };
    for (const Setting s : {Setting{200, 64}, Setting{700, 8}}) {
      const bdda::Trace golden = bdda::run_buffered_dda(program, s.feed, s.taps);
      for (const bdda::rtl::Model model : {bdda::rtl::Model::checked, bdda::rtl::Model::fast}) {
        bdda::rtl::Options options;
        options.model = model;
        options.feed = s.feed;
        options.taps = s.taps;
        const bdda::rtl::Result result = bdda::rtl::run_program(program, options);
        if (result.trace.samples != golden.samples) {
          std::fprintf(stderr, "%s: the RTL differs from golden at F = %d, N = %d\n", argv[1],
                       static_cast<int>(s.feed), s.taps);
          return 1;
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[1], e.what());
    return 1;
  }
  return 0;
}
