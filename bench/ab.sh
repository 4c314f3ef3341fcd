#!/usr/bin/env bash
# Two builds of bench_settle side by side: runs A and B alternately, REPS
# times each, and prints the best and the median throughput of each phase.
#   bench/ab.sh A B REPS [bench_settle arguments ...]
#   T=2 bench/ab.sh build-old/bench_settle build/bench_settle 4 20 20 25 2000
# T is the thread count (default 1). On a shared machine the runs of the
# two builds meet the same load, so their ratio means more than either figure.
set -euo pipefail
if [ $# -lt 3 ]; then sed -n '2,7p' "$0"; exit 2; fi
a=$1 b=$2 reps=$3
shift 3
case "$reps" in ''|*[!0-9]*) echo "ab.sh: REPS must be a positive integer, got '$reps'" >&2; exit 2 ;; esac
for exe in "$a" "$b"; do [ -x "$exe" ] || { echo "ab.sh: $exe is not an executable" >&2; exit 2; }; done
for ((r = 0; r < reps; ++r)); do
  for v in A B; do
    exe=$a; [ "$v" = B ] && exe=$b
    OMP_NUM_THREADS=${T:-1} "$exe" "$@" |
      awk -v v="$v" '{ for (k = 1; k < NF; ++k) { if ($k == "settle") s = $(k + 1); if ($k == "bed") b = $(k + 1) } print v, s, b }'
  done
done | sort -k1,1 -k2,2g | awk '
  { s[$1, ++n[$1]] = $2; b[$1, n[$1]] = $3 }
  function median(a, v, m,   t, k, j, x) {
    for (k = 1; k <= m; ++k) t[k] = a[v, k]
    for (k = 2; k <= m; ++k) { x = t[k]; for (j = k - 1; j >= 1 && t[j] > x; --j) t[j + 1] = t[j]; t[j + 1] = x }
    return m % 2 ? t[(m + 1) / 2] : (t[m / 2] + t[m / 2 + 1]) / 2
  }
  function best(a, v, m,   k, x) { x = a[v, 1]; for (k = 2; k <= m; ++k) if (a[v, k] > x) x = a[v, k]; return x }
  END { for (v = 0; v < 2; ++v) { c = v ? "B" : "A"; m = n[c]
          printf "%s settle best %.2f median %.2f | bed best %.2f median %.2f\n", c, best(s, c, m), median(s, c, m), best(b, c, m), median(b, c, m) } }'
