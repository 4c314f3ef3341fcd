#!/usr/bin/env bash
# tinydem against LIGGGHTS, side by side (docs/performance.md explains the tables).
#
#   bench/compare.sh [--repeats N] [--steps N] [--quick] [--no-liggghts] [--no-100k] [--effects-only] [--out DIR]
#   bench/compare.sh --report DIR    the tables of an earlier run's results in DIR (one cut short, say)
#
# Runs the settling benchmark (bench/bench_settle.cpp and its LIGGGHTS twin
# bench/liggghts/settle.in: the same lattice, radii, walls, material, time
# step and neighbour skin) in both codes, alternating them run by run:
#   - 10,000 (20x20x25) and 100,000 (50x50x40) spheres, tinydem on 1 and 2
#     threads against LIGGGHTS on 1 and 2 MPI ranks, its walls as six planes
#     and as an STL mesh, settling phase and bed phase;
#   - a polydisperse bed (radii 2 to 10 mm, time step 6e-5 s), the same way;
#   - tinydem at equal physics does not track orientations (--no-orientation:
#     LIGGGHTS' fix nve/sphere has none); the runs that do are shown beside;
#   - tinydem alone: the cost of each effect (all on, then rolling,
#     twisting, rotation, drag, sliding, orientation off in turn), time per particle-step
#     from 1,000 to 100,000 spheres, the 2-thread speed-up and the peak
#     resident set per particle at 100,000;
#   - once per repeat, tinydem's 2-thread speed-up at 100,000 spheres from
#     three runs back to back (1,000 + 1,000 steps; one thread, two, one
#     again: the two-thread run against the geometric mean of the others),
#     and right after them the machine's own ceiling (bench/bench_bandwidth.cpp):
#     the same register arithmetic on one thread and on two, and the
#     memory stream of 32 MB per thread, as 2-thread / 1-thread throughput.
#     On a shared machine two vCPUs need not give twice one, and its speed
#     changes between the table's runs, minutes apart.
# Throughputs are million particle-steps per second, min-max over repeats;
# ratio = tinydem / LIGGGHTS, per repeat, min-max. Each LIGGGHTS run is
# bracketed by tinydem runs (tinydem, LIGGGHTS planes, tinydem, LIGGGHTS
# mesh, tinydem): its ratio takes the geometric mean of the tinydem runs
# just before and just after it, so that a machine whose speed drifts during
# the minutes of a LIGGGHTS run tilts neither code.
# Options: --repeats N (default 3), --steps N per phase (default 5000),
# --quick (= --repeats 1 --steps 1000), --no-liggghts (tinydem only),
# --no-100k (skip the 100,000-sphere runs), --effects-only (only the effect
# and size runs of tinydem), --out DIR (raw results and the
# LIGGGHTS working files; default a temporary directory).
# Installs liggghts and openmpi-bin with apt-get when they are missing
# (Debian; as root or through sudo). Builds bench_settle in $BUILD (default build/).
set -euo pipefail

repeats=3 steps=5000 liggghts=1 big=1 cases_on=1 out="" report=0
while [ $# -gt 0 ]; do
  case "$1" in
    --repeats) repeats="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --quick) repeats=1 steps=1000; shift ;;
    --no-liggghts) liggghts=0; shift ;;
    --no-100k) big=0; shift ;;
    --effects-only) cases_on=0 liggghts=0; shift ;;
    --out) out="$2"; shift 2 ;;
    --report) out="$2" report=1; shift 2 ;;
    -h|--help) sed -n '2,40p' "$0"; exit 0 ;;
    *) echo "compare.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$repeats$steps" in *[!0-9]*) echo "compare.sh: --repeats and --steps take positive integers" >&2; exit 2 ;; esac

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD:-$root/build}"
if [ "$report" = 1 ] && [ ! -s "$out/results.tsv" ]; then
  echo "compare.sh: --report $out: no results.tsv there" >&2; exit 2
fi
if [ -z "$out" ]; then out="$(mktemp -d -t tinydem-compare.XXXXXX)"; fi
mkdir -p "$out"
out="$(cd "$out" && pwd)"
results="$out/results.tsv"
# The 100,000-sphere lattice, for its case, for speedup_pair and its line in the report.
big_lattice="50 50 40"
host="$out/host.tsv"
# The runs, unless --report: the tables below are then made from DIR's files.
if [ "$report" = 1 ]; then
  { read -r steps repeats < "$out/params"; } 2>/dev/null || steps="?" repeats="?"
else
  : > "$results"
  : > "$host"
  echo "$steps $repeats" > "$out/params"

  if [ "$liggghts" = 1 ] && { ! command -v liggghts >/dev/null || ! command -v mpirun >/dev/null; }; then
    echo "installing liggghts and openmpi-bin ..." >&2
    sudo_=""; [ "$(id -u)" = 0 ] || sudo_=sudo
    $sudo_ apt-get install -y liggghts openmpi-bin >&2
  fi
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  make -C "$build" -j2 bench_settle bench_bandwidth >/dev/null
  bench="$build/bench_settle"
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  # OpenMP threads that spin at a barrier take the core from the thread they
  # wait for when the machine has other work: with libgomp's default spin on a
  # shared 2-core machine a 2-thread run drops ten-fold, and threads that sleep
  # at once pay a wake-up per loop. Waiting threads spin briefly, then sleep,
  # as the tinydem executable does; set OMP_WAIT_POLICY=passive or
  # GOMP_SPINCOUNT to compare.
  if [ -z "${OMP_WAIT_POLICY:-}" ]; then export GOMP_SPINCOUNT="${GOMP_SPINCOUNT:-10000}"; fi

  # tinydem CASE THREADS NX NY NZ [bench_settle options]: one run, appended to results.tsv as
  #   CASE code threads particles settle bed rss contacts rebuilds repeat
  # (code: tinydem, or $CODE when set; repeat: $r, the loop's).
  tinydem() {
    local case_="$1" threads="$2"; shift 2
    local line
    line="$(OMP_NUM_THREADS="$threads" "$bench" "$1" "$2" "$3" "$steps" "${@:4}")"
    echo "$line" | awk -v c="$case_" -v t="$threads" -v code="${CODE:-tinydem}" -v r="$r" '{
      for (k = 1; k < NF; k += 2) v[$k] = $(k + 1)
      printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", c, code, t, v["particles"], v["settle"], v["bed"], v["rss"], v["contacts"], v["rebuilds"], r }' >> "$results"
  }

  # host_ceiling: one run of bench_bandwidth, appended to host.tsv as
  #   arithmetic <2-thread/1-thread throughput>   and   memory <the same>
  host_ceiling() {
    "$build/bench_bandwidth" 32 | awk '
      /^arithmetic, 1 thread/ { a1 = $(NF - 1) }
      /^arithmetic, 2 thread/ { a2 = $(NF - 1) }
      $1 == 32 && $2 == 1 { m1 = $3 }
      $1 == 32 && $2 == 2 { m2 = $3 }
      END { printf "arithmetic\t%.3f\nmemory\t%.3f\n", 2 * a1 / a2, m2 / m1 }' >> "$host"
  }

  # speedup_pair: bench_settle $big_lattice 1000 on one thread, on two, then
  # on one again, appended to host.tsv as   speedup <settling 2/1> <bed 2/1>
  # (2/1: the 2-thread run against the geometric mean of the 1-thread runs)
  speedup_pair() {
    # shellcheck disable=SC2086  # the lattice is three words
    { OMP_NUM_THREADS=1 "$bench" $big_lattice 1000 --no-orientation
      OMP_NUM_THREADS=2 "$bench" $big_lattice 1000 --no-orientation
      OMP_NUM_THREADS=1 "$bench" $big_lattice 1000 --no-orientation; } | awk '
      { for (k = 1; k < NF; k += 2) v[NR, $k] = $(k + 1) }
      END { printf "speedup\t%.3f\t%.3f\n", v[2, "settle"] / sqrt(v[1, "settle"] * v[3, "settle"]),
                   v[2, "bed"] / sqrt(v[1, "bed"] * v[3, "bed"]) }' >> "$host"
  }

  # liggghts CASE RANKS WALLS DT DIR: one run in DIR (prepared by bench_settle --liggghts).
  liggghts_run() {
    local case_="$1" ranks="$2" walls="$3" dt="$4" dir="$5" log
    local cmd=(liggghts -var dt "$dt" -var steps "$steps" -var walls "$walls" -in settle.in -log none)
    [ "$ranks" = 1 ] || cmd=(mpirun -np "$ranks" "${cmd[@]}")
    log="$(cd "$dir" && "${cmd[@]}" 2>&1)" || { echo "$log" | tail -20 >&2; echo "compare.sh: LIGGGHTS failed in $dir" >&2; exit 1; }
    echo "$log" | awk -v c="$case_" -v r="$ranks" -v w="$walls" -v rep="$r" '
      /^Loop time of/ { t[++n] = $4; steps = $9; atoms = $12 }
      END { if (n < 2) exit 1
            printf "%s\tliggghts-%s\t%s\t%s\t%.3f\t%.3f\t-\t-\t-\t%s\n", c, w, r, atoms, atoms * steps / t[1] * 1e-6, atoms * steps / t[2] * 1e-6, rep }' >> "$results"
  }

  # prepare CASE NX NY NZ [options]: the LIGGGHTS working directory of a case.
  prepare() {
    local dir="$out/$1"; shift
    mkdir -p "$dir"
    cp "$root"/bench/liggghts/*.in "$dir/"
    "$bench" "$1" "$2" "$3" 1 "${@:4}" --liggghts "$dir" >/dev/null
  }

  cases=()
  if [ "$cases_on" = 1 ]; then
    cases=("10k 20 20 25 1.5e-4")
    [ "$big" = 1 ] && cases+=("100k $big_lattice 1.5e-4")
    cases+=("poly-10k 20 20 25 6e-5 --poly 0.002 0.01")
  fi

  echo "results in $out (steps $steps per phase, $repeats repeats, OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-unset} GOMP_SPINCOUNT=${GOMP_SPINCOUNT:-unset}); load before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  for c in "${cases[@]+"${cases[@]}"}"; do
    read -r name nx ny nz dt extra <<< "$c"
    [ "$liggghts" = 1 ] && prepare "$name" "$nx" "$ny" "$nz" --dt "$dt" $extra
  done
  for ((r = 1; r <= repeats; ++r)); do
    [ "$big" = 1 ] && [ "$cases_on" = 1 ] && speedup_pair
    host_ceiling
    for c in "${cases[@]+"${cases[@]}"}"; do
      read -r name nx ny nz dt extra <<< "$c"
      for t in 1 2; do
        echo "repeat $r: $name, $t thread(s) / rank(s)" >&2
        # Equal physics: LIGGGHTS (fix nve/sphere) does not track orientations.
        # Each LIGGGHTS run between two tinydem runs.
        tinydem "$name" "$t" "$nx" "$ny" "$nz" --dt "$dt" --no-orientation $extra
        if [ "$liggghts" = 1 ]; then
          for walls in planes mesh; do
            liggghts_run "$name" "$t" "$walls" "$dt" "$out/$name"
            tinydem "$name" "$t" "$nx" "$ny" "$nz" --dt "$dt" --no-orientation $extra
          done
        fi
        CODE=tinydem-q tinydem "$name" "$t" "$nx" "$ny" "$nz" --dt "$dt" $extra
      done
    done
    # tinydem alone: effects, and sizes for the time per particle-step
    all=rotation,sliding,rolling,twisting,drag,mesh
    for off in none rolling twisting rotation drag sliding; do
      fx="$(echo ",$all," | sed "s/,$off,/,/; s/^,//; s/,$//")"
      tinydem "effects-all-but-$off" 1 20 20 25 --effects "$fx"
    done
    tinydem "effects-all-but-orientation" 1 20 20 25 --effects "$all" --no-orientation
    tinydem "size-1k" 1 10 10 10 --no-orientation
    tinydem "size-30k" 1 30 30 33 --no-orientation
  done
  echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
fi  # report

awk -F'\t' -v steps="$steps" -v repeats="$repeats" '
  function range(a, b) { return a == b ? sprintf("%.2f", a) : sprintf("%.2f-%.2f", a, b) }
  function upd(key, x) { if (!(key in lo) || x < lo[key]) lo[key] = x; if (!(key in hi) || x > hi[key]) hi[key] = x }
  # tinydem in phase ph around row m (a LIGGGHTS run): the geometric mean of
  # the tinydem runs of its case, thread count and repeat just before and
  # just after it (the one there is, when only one is)
  function around(m, ph,   a, x, y) {
    x = y = 0
    for (a = m - 1; a >= 1 && !x; --a) if (same(a, m)) x = ph == "settle" ? rs[a] : rb[a]
    for (a = m + 1; a <= rows && !y; ++a) if (same(a, m)) y = ph == "settle" ? rs[a] : rb[a]
    return x && y ? sqrt(x * y) : x ? x : y
  }
  function same(a, m) { return rcode[a] == "tinydem" && rc[a] == rc[m] && rt[a] == rt[m] && rr[a] == rr[m] }
  {
    c = $1; code = $2; t = $3; n[c] = $4
    ++rows; rc[rows] = c; rcode[rows] = code; rt[rows] = t; rs[rows] = $5; rb[rows] = $6
    # the repeat: column 10; nine-column results have one tinydem run per repeat, made first
    if (NF >= 10) rr[rows] = $10
    else { if (code == "tinydem") ++runs[c, t]; rr[rows] = runs[c, t] }
    upd("settle" SUBSEP c SUBSEP code SUBSEP t, $5); upd("bed" SUBSEP c SUBSEP code SUBSEP t, $6)
    if ($7 != "-") rss[c, t] = ($7 > rss[c, t]) ? $7 : rss[c, t]
    if ($8 != "-") { contacts[c] = $8; rebuilds[c] = $9 }
    if (!(c in seen)) { seen[c] = 1; order[++nc] = c }
  }
  END {
    printf "\nThroughput, million particle-steps per second (min-max over %s repeats, %s steps per phase)\n", repeats, steps
    printf "ratio = tinydem / LIGGGHTS in the same repeat, min-max; tinydem there: the geometric mean of its runs just before and after that LIGGGHTS run\n\n"
    printf "tinydem runs as LIGGGHTS does, without tracking orientations; \"tinydem + q\" tracks them (its cost)\n\n"
    printf "| case | threads/ranks | phase | tinydem | tinydem + q | LIGGGHTS planes | ratio | LIGGGHTS mesh | ratio |\n|---|---|---|---|---|---|---|---|---|\n"
    for (i = 1; i <= nc; ++i) {
      c = order[i]
      if (c ~ /^(effects|size)/) continue
      for (t = 1; t <= 2; ++t) for (p = 1; p <= 2; ++p) {
        ph = p == 1 ? "settle" : "bed"
        line = sprintf("| %s (%d) | %d | %s | %s", c, n[c], t, ph == "settle" ? "settling" : "bed", range(lo[ph, c, "tinydem", t], hi[ph, c, "tinydem", t]))
        line = line sprintf(" | %s", ((ph, c, "tinydem-q", t) in lo) ? range(lo[ph, c, "tinydem-q", t], hi[ph, c, "tinydem-q", t]) : "-")
        for (w = 1; w <= 2; ++w) {
          code = w == 1 ? "liggghts-planes" : "liggghts-mesh"
          if (!((ph, c, code, t) in lo)) { line = line " | - | -"; continue }
          rmin = 1e30; rmax = 0
          for (m = 1; m <= rows; ++m) {
            if (rcode[m] != code || rc[m] != c || rt[m] != t || !(ref = around(m, ph))) continue
            q = ref / (ph == "settle" ? rs[m] : rb[m])
            if (q < rmin) rmin = q; if (q > rmax) rmax = q
          }
          line = line sprintf(" | %s | %s", range(lo[ph, c, code, t], hi[ph, c, code, t]), range(rmin, rmax))
        }
        print line " |"
      }
    }
    printf "\nCost of each effect: tinydem, 1 thread, 10,000 spheres (all effects on, drag with water viscosity).\n"
    printf "Without rolling or sliding friction the columns of the lattice collapse: more contacts, more work.\n\n"
    printf "| effects | settling | bed | contacts at the end | list builds |\n|---|---|---|---|---|\n"
    for (i = 1; i <= nc; ++i) {
      c = order[i]
      if (c !~ /^effects/) continue
      name = c; sub(/^effects-/, "", name); sub(/all-but-none/, "all", name); gsub(/-/, " ", name)
      printf "| %s | %s | %s | %s | %s |\n", name, range(lo["settle", c, "tinydem", 1], hi["settle", c, "tinydem", 1]), range(lo["bed", c, "tinydem", 1], hi["bed", c, "tinydem", 1]), contacts[c], rebuilds[c]
    }
    printf "\nTime per particle-step, tinydem, 1 thread, bed phase (best of the repeats)\n\n"
    printf "| spheres | ns per particle-step |\n|---|---|\n"
    split("size-1k 10k size-30k 100k", sizes, " ")
    worst = 0; best = 1e30
    for (s = 1; s <= 4; ++s) {
      c = sizes[s]
      if (!(("bed", c, "tinydem", 1) in hi)) continue
      ns = 1000 / hi["bed", c, "tinydem", 1]
      printf "| %d | %.1f |\n", n[c], ns
      if (ns > worst) worst = ns; if (ns < best) best = ns
    }
    printf "\nlargest / smallest: %.2f\n", worst / best
    if (("bed", "100k", "tinydem", 2) in hi) {
      printf "\n2-thread speed-up at %d spheres (best of each): settling %.2f, bed %.2f\n", n["100k"],
             hi["settle", "100k", "tinydem", 2] / hi["settle", "100k", "tinydem", 1], hi["bed", "100k", "tinydem", 2] / hi["bed", "100k", "tinydem", 1]
      printf "peak resident set at %d spheres: %.1f MB, %.0f bytes per particle (whole process, 1 thread)\n", n["100k"], rss["100k", 1] / 1e6, rss["100k", 1] / n["100k"]
    }
  }' "$results"
awk -F'\t' -v lattice="$big_lattice" '
  function upd(key, x) { if (!(key in lo) || x < lo[key]) lo[key] = x; if (!(key in hi) || x > hi[key]) hi[key] = x }
  { upd($1, $2); if (NF > 2) upd($1 "-bed", $3) }
  END { if ("speedup" in lo)
          printf "\n2-thread speed-up at 100,000 spheres, runs back to back (bench_settle %s 1000 on 1, 2, 1 threads, once per repeat; 2 against the mean of the 1s, min-max): settling %.2f-%.2f, bed %.2f-%.2f\n", lattice,
                 lo["speedup"], hi["speedup"], lo["speedup-bed"], hi["speedup-bed"]
        if ("arithmetic" in lo)
          printf "the host, 2 threads / 1, right after them (bench_bandwidth 32, min-max): register arithmetic %.2f-%.2f, memory stream of 32 MB per thread %.2f-%.2f\n",
                 lo["arithmetic"], hi["arithmetic"], lo["memory"], hi["memory"] }' "$host"
