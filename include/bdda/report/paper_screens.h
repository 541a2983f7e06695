// Step 4 of `bdda paper`: each path's waves as a person sees them in GTKWave, opened with their
// save file under Xvfb (Debian's xvfb) and photographed (scripts/gtkwave-shot), for the report.
#pragma once

#include <string>
#include <vector>

#include "bdda/report/paper.h"
#include "bdda/report/paper_verify.h"

namespace bdda::report {

struct Screenshot {
  std::string path;   // VerificationPath::name
  std::string png;    // relative to the report folder; empty when none was taken
  std::string error;  // why there is none
};

struct Screenshots {
  // Why none at all was attempted (a tool is missing, or --no-screenshots); empty otherwise.
  std::string not_taken;
  std::vector<Screenshot> shots;  // one per waves file that has a save file
};

// The first of xvfb-run, gtkwave, import and identify (ImageMagick) not found on PATH, or "".
std::string missing_screenshot_tool();

// OUT/screens/<stem>.png of each waves file written with a save file.
Screenshots take_screenshots(const PaperOptions& options, const std::vector<WaveFile>& waves);

}  // namespace bdda::report
