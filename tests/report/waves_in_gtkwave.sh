#!/bin/bash
# waves_in_gtkwave.sh WAVES SAVE WORKDIR SHOT [--present NAME]... [--varies NAME]...
#                     [--values NAME REGEX]...
# Opens WAVES with the save file SAVE in GTKWave, as a person would, on the X display of the
# caller (run it under xvfb-run), from WORKDIR (GTKWave opens translate filters relative to it):
# 1. a Tcl probe (gtkwave -S) reads the window GTKWave opened on, every displayed trace's name,
#    and each named signal's value (as shown, i.e. translated) at 41 points across the window;
#    --present NAME: a displayed trace (the last part of NAME) and has a value;
#    --varies NAME: takes at least two different values inside the window (not a flat line);
#    --values NAME REGEX: every value shown matches REGEX (e.g. MAIN|ISR|IDLE|HALTED);
#    --at-marker NAME VALUE: the value at the save file's marker (the values column GTKWave
#    shows on opening) is VALUE (e.g. rst 0: the column shows no value from before reset);
# 2. a screenshot of the window once GTKWave has drawn it (scripts/gtkwave-shot), into SHOT; a
#    uniform picture (standard deviation below 5 % of full scale) fails.
set -u
waves=$1 save=$2 work=$3 shot=$4
shift 4
fail() { echo "waves_in_gtkwave: $*" >&2; exit 1; }
[ -f "$waves" ] || fail "no waves file $waves"
[ -f "$save" ] || fail "no save file $save"
mkdir -p "$work" && cd "$work" || fail "cannot enter $work"
rm -f probe.txt "$shot"
mkdir -p "$(dirname "$shot")" || fail "cannot make the folder of $shot"

present=() varies=() value_names=() value_res=() marker_names=() marker_values=()
add_present() {
  local p
  for p in "${present[@]}"; do [ "$p" = "$1" ] && return; done
  present+=("$1")
}
while [ $# -gt 0 ]; do
  case $1 in
    --present) add_present "$2"; shift 2 ;;
    --varies) varies+=("$2"); add_present "$2"; shift 2 ;;
    --values) value_names+=("$2"); value_res+=("$3"); add_present "$2"; shift 3 ;;
    --at-marker) marker_names+=("$2"); marker_values+=("$3"); add_present "$2"; shift 3 ;;
    *) fail "unknown argument $1" ;;
  esac
done

{
  echo 'set out [open probe.txt w]'
  echo 'set s [gtkwave::getWindowStartTime]'
  echo 'set e [gtkwave::getWindowEndTime]'
  echo 'puts $out "window $s $e"'
  echo 'for {set i 0} {$i < [gtkwave::getTotalNumTraces]} {incr i} {'
  echo '  puts $out "trace [gtkwave::getTraceNameFromIndex $i]"'
  echo '}'
  echo 'puts $out "marker [gtkwave::getMarker]"'
  for name in "${marker_names[@]}"; do
    tcl_name=${name//\[/\\[}
    tcl_name=${tcl_name//\]/\\]}
    echo "puts \$out \"at-marker $tcl_name=[gtkwave::getTraceValueAtMarkerFromName $tcl_name]\""
  done
  echo 'for {set k 0} {$k <= 40} {incr k} {'
  echo '  gtkwave::setMarker [expr {$s + ($e - $s) * $k / 40}]'
  for name in "${present[@]}"; do
    tcl_name=${name//\[/\\[}
    tcl_name=${tcl_name//\]/\\]}
    echo "  puts \$out \"value $tcl_name=[gtkwave::getTraceValueAtMarkerFromName $tcl_name]\""
  done
  echo '}'
  echo 'close $out'
  echo 'gtkwave::/File/Quit'
} > probe.tcl
timeout 240 gtkwave "$waves" "$save" -S probe.tcl > probe.log 2>&1 || fail "gtkwave -S failed (probe.log):
$(tail -5 probe.log)"
[ -s probe.txt ] || fail "the Tcl probe wrote nothing (probe.log): $(tail -5 probe.log)"
if grep -q "Could not open filter file" probe.log; then
  fail "GTKWave could not open a translate filter named in $save (from $work)"
fi
read -r _ start end < <(grep '^window ' probe.txt)
[ "$end" -gt "$start" ] || fail "empty window $start..$end"
echo "window: $start .. $end"

for name in "${present[@]}"; do
  short=${name##*.}
  grep -qxF "trace $short" probe.txt || fail "$name is not displayed by $save"
  n=$(grep -F "value $name=" probe.txt | grep -cv "=$")
  [ "$n" -eq 41 ] || fail "$name has no value at $((41 - n)) of 41 points"
done
for name in "${varies[@]}"; do
  n=$(grep -F "value $name=" probe.txt | sort -u | wc -l)
  [ "$n" -ge 2 ] || fail "$name is a flat line in the window $start..$end"
  echo "$name: $n different values in the window"
done
for i in "${!value_names[@]}"; do
  name=${value_names[$i]} re=${value_res[$i]}
  bad=$(grep -F "value $name=" probe.txt | sed "s/^value [^=]*=//" | grep -Ev "^($re)\$" | head -3)
  [ -z "$bad" ] || fail "$name shows '$(echo $bad)', not ($re)"
done
read -r _ marker < <(grep '^marker ' probe.txt)
for i in "${!marker_names[@]}"; do
  name=${marker_names[$i]} want=${marker_values[$i]}
  got=$(grep -F -m1 "at-marker $name=" probe.txt | sed "s/^at-marker [^=]*=//")
  [ "$got" = "$want" ] || fail "$name is '$got' at the marker ($marker), expected '$want'"
done

# The screenshot: GTKWave drawn on the display, taken the way `bdda paper` takes its own
# (scripts/gtkwave-shot polls until the picture is far from uniform, and fails if it stays so).
sd=$("$(dirname "$0")/../../scripts/gtkwave-shot" "$waves" "$save" "$PWD" "$shot") ||
  fail "no screenshot of $waves with $save"
echo "screenshot: $shot (standard deviation $sd)"
