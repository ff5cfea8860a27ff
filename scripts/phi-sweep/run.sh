#!/bin/bash
# Single-frame accuracy of φ and yaw: renders the arena's waypoint (3.0, 4.5, −10°) and 24 random
# poses 0.2–1.5 m behind it (±0.3 m sideways, ±8° turned; fixed seed), matches each against the
# waypoint with `retrace match --camera` (the true intrinsics, lens and mount), and prints the
# mean and median errors of the valid answers.
# usage: scripts/phi-sweep/run.sh CAMERA [RETRACE] [-- extra retrace-match options]
#   CAMERA: level, lens (k1 −0.15), tilt (pitch 10°, roll 3°) or both; RETRACE: the binary
#   (default build/release/bin/retrace).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
name=$1
retrace=${2:-build/release/bin/retrace}
shift $(( $# >= 2 ? 2 : 1 ))
[ "${1:-}" = "--" ] && shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$retrace" render --world "$here/$name.json" --pose 3.0,4.5,-10 --out "$work/ref.png" >/dev/null
python3 - > "$work/poses.txt" <<'PY'
import math, random
random.seed(7)
for i in range(24):
    d = random.uniform(0.2, 1.5); lat = random.uniform(-0.3, 0.3); dh = random.uniform(-8, 8)
    h = math.radians(-10)
    x = 3.0 - d * math.sin(h) + lat * math.cos(h); z = 4.5 - d * math.cos(h) - lat * math.sin(h)
    print(f"{x:.4f},{z:.4f},{-10 + dh:.3f}")
PY
i=0
while read -r pose; do
  i=$((i + 1))
  "$retrace" render --world "$here/$name.json" --pose "$pose" --time "$i" --out "$work/cur.png" >/dev/null
  "$retrace" match "$work/cur.png" "$work/ref.png" --camera "$here/$name.yml" --json "$@" \
    > "$work/m.json" 2>/dev/null || true
  python3 - "$pose" "$work/m.json" >> "$work/results.txt" <<'PY'
import json, math, sys
x, z, h = map(float, sys.argv[1].split(','))
m = json.load(open(sys.argv[2]))
true_phi = math.degrees(math.atan2(3.0 - x, 4.5 - z)) - h
true_yaw = -10 - h
phi, yaw = m.get('phi_deg'), m.get('yaw_deg')
ok = m['geometry'] == 'valid' and phi is not None and yaw is not None
print(f"{math.hypot(3 - x, 4.5 - z):.2f} {true_phi:.2f} {true_yaw:.2f} "
      f"{phi - true_phi if ok else float('nan'):.2f} {yaw - true_yaw if ok else float('nan'):.2f} "
      f"{m['inliers']} {m['geometry'].replace(' ', '_')}")
PY
done < "$work/poses.txt"
python3 - "$work/results.txt" "$name" <<'PY'
import math, statistics as s, sys
rows = [l.split() for l in open(sys.argv[1])]
pe = [float(r[3]) for r in rows if r[3] != 'nan']
ye = [float(r[4]) for r in rows if r[4] != 'nan']
inl = [int(r[5]) for r in rows]
print(f"{sys.argv[2]}: {len(pe)} of {len(rows)} valid; inliers median {s.median(inl)}; "
      f"phi error mean {s.mean(pe):.2f}, median {s.median(pe):.2f}, mean |.| "
      f"{s.mean(map(abs, pe)):.2f} deg; yaw error mean {s.mean(ye):.3f}, median {s.median(ye):.3f} deg")
PY
