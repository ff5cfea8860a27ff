#!/usr/bin/env bash
# The demo: opens the operator's application on the built-in simulated hallway-l35-similar with
# a route ready to replay (taught once by the scripted operator on the first start and kept under
# the application's data folder). Nothing is built here: run the release workflow first.
# Without a display (no DISPLAY or WAYLAND_DISPLAY) it renders each mode offscreen to PNG files
# in build/release/demo/ instead. Extra arguments go to `retrace gui`.
set -euo pipefail
cd "$(dirname "$0")/.."
retrace=build/release/bin/retrace
if [[ ! -x "$retrace" ]]; then
  echo "demo.sh: $retrace is missing; build first: cmake --workflow --preset release" >&2
  exit 2
fi
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  exec "$retrace" gui --world builtin:hallway-l35-similar "$@"
fi
out=build/release/demo
mkdir -p "$out"
echo "demo.sh: no display; rendering the application offscreen into $out/ (the first start"
echo "teaches the hallway's demo route with the scripted operator, which takes a few minutes)"
QT_QPA_PLATFORM=offscreen "$retrace" gui --world builtin:hallway-l35-similar --screenshot "$out" "$@"
