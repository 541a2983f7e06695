# Writes the Verilog headers of the C headers that hold the numbers, so the RTL, the firmware and
# the C++ code cannot drift:
#   firmware/bdda_limits.h    -> bdda_limits.vh: "`define BDDA_NAME N" (plain integers, for
#                                parameter defaults: RING_LOG2, MAX_TAPS_LOG2), from the values
#                                the top CMakeLists.txt read (BDDA_LIMIT_NAMES)
#   firmware/dpram_protocol.h -> bdda_dpram_protocol.vh: "`define DP_NAME 16'dN" (32'dN for values
#                                above 16 bits); a DP_ define naming a BDDA_ limit takes its value.
# Included at configure time by rtl/CMakeLists.txt, with BDDA_LIMITS_VH, BDDA_DPRAM_H and
# BDDA_DPRAM_VH set.
function(bdda_write_if_changed path text)
  file(WRITE ${path}.tmp "${text}")
  configure_file(${path}.tmp ${path} COPYONLY)
  file(REMOVE ${path}.tmp)
endfunction()

set(vh "// Generated from firmware/bdda_limits.h by rtl/fpga/dpram_protocol_vh.cmake. Do not edit.\n")
string(APPEND vh "`ifndef BDDA_LIMITS_VH\n`define BDDA_LIMITS_VH\n")
foreach(limit IN LISTS BDDA_LIMIT_NAMES)
  string(APPEND vh "`define ${limit} ${${limit}}\n")
endforeach()
string(APPEND vh "`endif\n")
bdda_write_if_changed(${BDDA_LIMITS_VH} "${vh}")

file(STRINGS ${BDDA_DPRAM_H} define_lines REGEX "^#define DP_[A-Z0-9_]+ ")
set(vh "// Generated from firmware/dpram_protocol.h by rtl/fpga/dpram_protocol_vh.cmake. Do not edit.\n")
string(APPEND vh "`ifndef BDDA_DPRAM_PROTOCOL_VH\n`define BDDA_DPRAM_PROTOCOL_VH\n")
foreach(line IN LISTS define_lines)
  if(line MATCHES "^#define (DP_[A-Z0-9_]+) +(BDDA_[A-Z0-9_]+)( |/|$)")
    set(name ${CMAKE_MATCH_1})
    set(limit ${CMAKE_MATCH_2})
    if(NOT limit IN_LIST BDDA_LIMIT_NAMES)
      message(FATAL_ERROR "dpram_protocol.h: ${limit} is not in bdda_limits.h: ${line}")
    endif()
    set(value ${${limit}})
  elseif(line MATCHES "^#define (DP_[A-Z0-9_]+) +(0x[0-9A-Fa-f]+|[0-9]+)( |/|$)")
    set(name ${CMAKE_MATCH_1})
    math(EXPR value "${CMAKE_MATCH_2}")
  else()
    message(FATAL_ERROR "dpram_protocol.h: not a plain literal define: ${line}")
  endif()
  if(value GREATER 65535)
    string(APPEND vh "`define ${name} 32'd${value}\n")
  else()
    string(APPEND vh "`define ${name} 16'd${value}\n")
  endif()
endforeach()
string(APPEND vh "`endif\n")
bdda_write_if_changed(${BDDA_DPRAM_VH} "${vh}")
