#!/usr/bin/env bash
# Synthesis of the FPGA variant for an iCE40 HX8K (ct256): Yosys synth_ice40, then nextpnr-ice40
# place and route at a 50 MHz target, for a ring of 8192 entries (RING_LOG2 = 13, the target)
# and of 16384 (RING_LOG2 = 14, the headroom). Writes LUTs, BRAMs, logic cells and Fmax into
# docs/fpga.md between the "synth:begin" and "synth:end" markers.
#   usage: rtl/fpga/synth.sh [OUT_DIR]     (default: build/fpga)
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/build/fpga}
mkdir -p "$out"
doc=$root/docs/fpga.md
sources=(bdda_sdp_ram.v bdda_isqrt.v bdda_segment.v bdda_dda.v bdda_reader.v bdda_isr.v bdda_top.v)
files=()
for f in "${sources[@]}"; do files+=("$root/rtl/$f"); done
files+=("$root/rtl/fpga/bdda_fpga_top.v")
freq=50
seed=1

rows=""
for ring_log2 in 13 14; do
  name=bdda_ring$ring_log2
  start=$(date +%s)
  yosys -q -l "$out/$name.yosys.log" -p "read_verilog ${files[*]};
    chparam -set RING_LOG2 $ring_log2 bdda_fpga_top;
    synth_ice40 -top bdda_fpga_top -json $out/$name.json;
    tee -q -o $out/$name.stat.txt stat"
  nextpnr-ice40 --hx8k --package ct256 --json "$out/$name.json" --asc "$out/$name.asc" \
    --freq $freq --seed $seed --report "$out/$name.report.json" -l "$out/$name.nextpnr.log" \
    >/dev/null 2>&1
  end=$(date +%s)
  luts=$(awk '$1 == "SB_LUT4" { n = $2 } END { print n + 0 }' "$out/$name.stat.txt")
  brams=$(awk '$1 == "SB_RAM40_4K" { n = $2 } END { print n + 0 }' "$out/$name.stat.txt")
  carries=$(awk '$1 == "SB_CARRY" { n = $2 } END { print n + 0 }' "$out/$name.stat.txt")
  ffs=$(awk '$1 ~ /^SB_DFF/ { n += $2 } END { print n + 0 }' "$out/$name.stat.txt")
  lcs=$(grep -E "ICESTORM_LC:" "$out/$name.nextpnr.log" | tail -1 | sed -E 's/.*ICESTORM_LC: *([0-9]+)\/ *([0-9]+).*/\1 of \2/')
  rams=$(grep -E "ICESTORM_RAM:" "$out/$name.nextpnr.log" | tail -1 | sed -E 's/.*ICESTORM_RAM: *([0-9]+)\/ *([0-9]+).*/\1 of \2/')
  ios=$(grep -E "SB_IO:" "$out/$name.nextpnr.log" | tail -1 | sed -E 's/.*SB_IO: *([0-9]+)\/ *([0-9]+).*/\1 of \2/')
  fmax=$(grep -E "Max frequency for clock" "$out/$name.nextpnr.log" | tail -1 | sed -E 's/.*: ([0-9.]+) MHz.*/\1/')
  verdict=$(grep -E "Max frequency for clock" "$out/$name.nextpnr.log" | tail -1 | sed -E 's/.*\((PASS|FAIL) at.*/\1/')
  echo "ring 2^$ring_log2: $luts LUT4, $brams BRAM, $lcs LCs, Fmax $fmax MHz ($verdict at $freq MHz), $((end - start)) s"
  rows+="| $((1 << ring_log2)) | $luts | $carries | $ffs | $brams ($rams) | $lcs | $ios | $fmax ($verdict at $freq) |"$'\n'
done

versions="$(yosys -V | head -1); nextpnr-ice40 $(nextpnr-ice40 --version 2>&1 | head -1 | sed -E 's/.*\((.*)\).*/\1/')"
section="<!-- synth:begin (written by rtl/fpga/synth.sh; do not edit by hand) -->
Target iCE40 HX8K, package ct256, top \`bdda_fpga_top\` (MAX_TAPS_LOG2 = 8, CLOCKS_PER_TICK =
100000), nextpnr \`--freq $freq --seed $seed\`, no pin constraints. Tools: $versions.
Measured $(date -u +%Y-%m-%d).

| ring entries | SB_LUT4 | SB_CARRY | flip-flops | BRAM (placed of 32) | logic cells (of 7680) | IO | Fmax MHz |
|---|---|---|---|---|---|---|---|
${rows}<!-- synth:end -->"

if [ -f "$doc" ] && grep -q "synth:begin" "$doc"; then
  awk -v section="$section" '
    /<!-- synth:begin/ { print section; skip = 1; next }
    /<!-- synth:end -->/ { skip = 0; next }
    !skip { print }' "$doc" >"$out/fpga.md.new"
  mv "$out/fpga.md.new" "$doc"
else
  printf '# FPGA variant\n\n## Synthesis\n\n%s\n' "$section" >>"$doc"
fi
echo "wrote $doc"
