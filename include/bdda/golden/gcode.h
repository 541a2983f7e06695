// G-code front end (contract §1b): G00/G01 polylines and Fanuc-style G06.2 NURBS blocks.
#pragma once

#include <iosfwd>
#include <string>

#include "bdda/golden/program.h"

namespace bdda {

// Accepts: N (sequence numbers), G00/G0, G01/G1, G06.2, G17, G20/G21, G90/G91, G94, F (mm/min,
// or in/min under G20), X/Y/Z, and in G06.2 blocks P (order), K (knot), R (weight); M02/M30;
// '(...)' and ';' comments; '%' tape marks. Anything else is an InputError naming
// file:line:column and what was expected.
Part parse_gcode(std::istream& in, const std::string& name);
Part parse_gcode_file(const std::string& path);

}  // namespace bdda
