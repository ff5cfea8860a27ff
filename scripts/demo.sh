#!/usr/bin/env bash
# The demo until the GUI lands: on the built-in simulated worlds, draw a map, render a camera
# frame, teach the homing arena's route with the scripted operator and replay it by MVH from an
# offset start. Outputs go to build/release/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
retrace=build/release/bin/retrace
out=build/release/demo
mkdir -p "$out"
rm -rf "$out/arena.retrace"

"$retrace" world map --world builtin:hallway-l35-similar --out "$out/hallway-l35-map.png"
"$retrace" render --world builtin:hallway-l35-similar --pose 1.2,1.2,90 --out "$out/hallway-l35-frame.png"
echo "== teaching builtin:homing-arena"
"$retrace" --quiet teach --world builtin:homing-arena --out "$out/arena.retrace"
echo "== replaying it by MVH from 1.5 m behind, 0.3 m to the left, turned 10 degrees"
start=$(awk -F'[(,)]' '/final/ && /truth/ {for (i=1;i<=NF;i++) if ($i ~ /truth/) {x=$(i+1); z=$(i+2); h=$(i+3)}} END {
  pi=3.14159265358979; r=h*pi/180; lat=-0.3; back=1.5;
  printf "%.3f,%.3f,%.1f", x+lat*cos(r)-back*sin(r), z-lat*sin(r)-back*cos(r), h+10}' \
  <("$retrace" route info "$out/arena.retrace"))
"$retrace" --quiet replay --route "$out/arena.retrace" --start "$start" --out "$out/arena-replay"
echo "== outputs in $out: hallway-l35-map.png, hallway-l35-frame.png, arena.retrace/, arena-replay/"
