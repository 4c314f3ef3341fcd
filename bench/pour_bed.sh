#!/usr/bin/env bash
# A poured bed for the benchmarks: runs bench/scenes/pour_KIND.toml (10,000
# spheres poured into the benchmark's closed box; KIND mono or poly) with
# `tinydem run --no-render` and copies its frame FRAME (by default the first
# with every sphere in and the bed formed, still moving: mono frame 3 at
# 0.45 s, kinetic energy 7e-4 J; poly frame 4 at 0.6 s, 9e-4 J) to OUT/bed-KIND.csv,
# the start state of bench_settle --from (and through it of the LIGGGHTS twin).
# Prints the path of the CSV and the box: "CSV LX LY LZ DT".
#   bench/pour_bed.sh KIND OUT [FRAME]
# TINYDEM: the executable (default $BUILD/tinydem, BUILD default build/).
set -euo pipefail
kind="${1:-}" out="${2:-}" frame="${3:-}"
case "$kind" in
  mono) box="0.24 0.24 0.315" dt=1.5e-4 frame="${frame:-3}" ;;
  poly) box="0.42 0.42 0.55125" dt=6e-5 frame="${frame:-4}" ;;
  *) sed -n '2,11p' "$0" >&2; exit 2 ;;
esac
[ -n "$out" ] || { sed -n '2,11p' "$0" >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
exe="${TINYDEM:-${BUILD:-$root/build}/tinydem}"
[ -x "$exe" ] || { echo "pour_bed.sh: $exe is not an executable" >&2; exit 2; }
mkdir -p "$out"
csv="$out/bed-$kind.csv"
if [ ! -s "$csv" ]; then
  "$exe" run "$root/bench/scenes/pour_$kind.toml" --no-render --out "$out/pour-$kind" >"$out/pour-$kind.log" 2>&1 ||
    { cat "$out/pour-$kind.log" >&2; echo "pour_bed.sh: the pour failed" >&2; exit 1; }
  src="$(printf '%s/pour-%s/particles%06d.csv' "$out" "$kind" "$frame")"
  [ -s "$src" ] || { echo "pour_bed.sh: no frame $frame in $out/pour-$kind" >&2; exit 1; }
  cp "$src" "$csv"
fi
echo "$csv $box $dt"
