# Writes the Verilog header of the DPRAM protocol constants from the ONE C header
# (firmware/dpram_protocol.h): every "#define DP_NAME literal" line becomes "`define DP_NAME
# 16'dN" (32'dN for values above 16 bits), so the RTL and the firmware cannot drift.
# Run at configure time (include with BDDA_DPRAM_H and BDDA_DPRAM_VH set) or as a script:
#   cmake -DBDDA_DPRAM_H=<dpram_protocol.h> -DBDDA_DPRAM_VH=<out.vh> -P dpram_protocol_vh.cmake
file(STRINGS ${BDDA_DPRAM_H} define_lines REGEX "^#define DP_[A-Z0-9_]+ ")
set(vh "// Generated from firmware/dpram_protocol.h by rtl/fpga/dpram_protocol_vh.cmake. Do not edit.\n")
string(APPEND vh "`ifndef BDDA_DPRAM_PROTOCOL_VH\n`define BDDA_DPRAM_PROTOCOL_VH\n")
foreach(line IN LISTS define_lines)
  if(NOT line MATCHES "^#define (DP_[A-Z0-9_]+) +(0x[0-9A-Fa-f]+|[0-9]+)( |/|$)")
    message(FATAL_ERROR "dpram_protocol.h: not a plain literal define: ${line}")
  endif()
  set(name ${CMAKE_MATCH_1})
  math(EXPR value "${CMAKE_MATCH_2}")
  if(value GREATER 65535)
    string(APPEND vh "`define ${name} 32'd${value}\n")
  else()
    string(APPEND vh "`define ${name} 16'd${value}\n")
  endif()
endforeach()
string(APPEND vh "`endif\n")
file(WRITE ${BDDA_DPRAM_VH}.tmp "${vh}")
configure_file(${BDDA_DPRAM_VH}.tmp ${BDDA_DPRAM_VH} COPYONLY)
file(REMOVE ${BDDA_DPRAM_VH}.tmp)
