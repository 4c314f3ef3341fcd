#!/usr/bin/env bash
# tinydem against LIGGGHTS, side by side, on beds like users' (docs/performance.md explains the tables).
#
#   bench/compare.sh [--repeats N] [--steps N] [--quick] [--no-liggghts] [--no-100k] [--effects-only] [--beds DIR] [--out DIR]
#   bench/compare.sh --report DIR    the tables of an earlier run's results in DIR (one cut short, say)
#
# Runs the settling benchmark (bench/bench_settle.cpp and its LIGGGHTS twin
# bench/liggghts/settle.in: the same particles, velocities, radii, walls,
# material, time step and neighbour skin) in both codes, alternating them run
# by run. Every bed is one users have, dense (about 2 to 3 contacts per
# sphere), never the columns a lattice at rest falls into:
#   - lattices: 10,000 (20x20x25) and 100,000 (50x50x40) spheres of 5 mm, and
#     10,000 of radii 2 to 10 mm (time step 6e-5 s), each sphere given a small
#     random horizontal velocity (up to 2.5 cm/s, from seed 1: bench_settle
#     writes the same velocities into the LIGGGHTS data file), so the columns
#     collapse into a bed;
#   - poured beds: 10,000 spheres of 5 mm, and 10,000 of radii 2 to 10 mm,
#     poured into the box by tinydem (bench/pour_bed.sh, the scenes
#     bench/scenes/pour_*.toml) once; both codes start from the same frame of
#     the pour, the bed formed but still moving (bench_settle --from); the
#     monodisperse one once more without rolling friction, in both codes;
#   - equal physics: Hertz with tangential history, rolling friction as
#     LIGGGHTS' epsd3 (a rolling spring carried from step to step, like
#     tinydem's) with tinydem's rolling stiffness and damping, rigid walls
#     (bench_settle --liggghts writes the model into model.in);
#   - tinydem on 1 and 2 threads against LIGGGHTS on 1 and 2 MPI ranks, its
#     walls as six planes and as an STL mesh, settling phase and bed phase;
#     tinydem at equal physics does not track orientations (--no-orientation:
#     LIGGGHTS' fix nve/sphere has none); the runs that do are shown beside;
#   - each case's bed: contacts per particle at the end (pairs and wall touches
#     in tinydem, pairs in LIGGGHTS: compute contact/atom), candidates in the
#     neighbour list per touching pair;
#   - the user's path: `tinydem run` on the poured bed as a scene file
#     (bench/scenes/bed_mono.toml: CSV frames at 30 per second), with
#     --no-render (which tracks orientations: its frames are drawn later),
#     once with one frame, and with 640x360 pictures, plain (no orientations)
#     and checkered (tracked), beside bench_settle on the same bed, 1 thread;
#   - tinydem alone: the cost of each effect (all on, then rolling,
#     twisting, rotation, drag, sliding, orientation off in turn, and all on
#     with two materials of the same values: the table of laws alone), time per particle-step
#     from 1,000 to 100,000 spheres, the 2-thread speed-up and the peak
#     resident set per particle at 100,000;
#   - once per repeat, tinydem's 2-thread speed-up at 100,000 spheres from
#     three runs back to back (1,000 + 1,000 steps; one thread, two, one
#     again: the two-thread run against the geometric mean of the others),
#     the same on the poured 5 mm bed of 10,000 (a host can give two threads
#     less on a bed that stays in the caches and still pass the others),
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
# and size runs of tinydem), --beds DIR (the poured beds: made there by
# bench/pour_bed.sh when missing, kept for the next run; default OUT/beds),
# --out DIR (raw results and the LIGGGHTS working files; default a temporary directory).
# Installs liggghts and openmpi-bin with apt-get when they are missing
# (Debian; as root or through sudo). Builds bench_settle and tinydem in $BUILD (default build/).
set -euo pipefail

repeats=3 steps=5000 liggghts=1 big=1 cases_on=1 out="" report=0 beds=""
while [ $# -gt 0 ]; do
  case "$1" in
    --repeats) repeats="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --quick) repeats=1 steps=1000; shift ;;
    --no-liggghts) liggghts=0; shift ;;
    --no-100k) big=0; shift ;;
    --effects-only) cases_on=0 liggghts=0; shift ;;
    --out) out="$2"; shift 2 ;;
    --beds) beds="$2"; shift 2 ;;
    --report) out="$2" report=1; shift 2 ;;
    -h|--help) sed -n '2,57p' "$0"; exit 0 ;;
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
  make -C "$build" -j2 bench_settle bench_bandwidth tinydem >/dev/null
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
  #   CASE code threads particles settle bed rss contacts rebuilds repeat touching walls pairs
  # (code: tinydem, or $CODE when set; repeat: $r, the loop's; contacts: touching pairs
  # and wall touches at the end; pairs: the candidates in the neighbour list).
  tinydem() {
    local case_="$1" threads="$2"; shift 2
    local line
    line="$(OMP_NUM_THREADS="$threads" "$bench" "$1" "$2" "$3" "$steps" "${@:4}")"
    echo "$line" | awk -v c="$case_" -v t="$threads" -v code="${CODE:-tinydem}" -v r="$r" '{
      for (k = 1; k < NF; k += 2) v[$k] = $(k + 1)
      printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", c, code, t, v["particles"], v["settle"], v["bed"], v["rss"], v["contacts"], v["rebuilds"], r,
             v["touching"], v["walls"], v["pairs"] }' >> "$results"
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

  # speedup_pair LABEL ARGS...: bench_settle ARGS on one thread, on two, then
  # on one again, appended to host.tsv as   LABEL <settling 2/1> <bed 2/1>
  # (2/1: the 2-thread run against the geometric mean of the 1-thread runs)
  speedup_pair() {
    local label="$1"; shift
    { OMP_NUM_THREADS=1 "$bench" "$@" --no-orientation
      OMP_NUM_THREADS=2 "$bench" "$@" --no-orientation
      OMP_NUM_THREADS=1 "$bench" "$@" --no-orientation; } | awk -v label="$label" '
      { for (k = 1; k < NF; k += 2) v[NR, $k] = $(k + 1) }
      END { printf "%s\t%.3f\t%.3f\n", label, v[2, "settle"] / sqrt(v[1, "settle"] * v[3, "settle"]),
                   v[2, "bed"] / sqrt(v[1, "bed"] * v[3, "bed"]) }' >> "$host"
  }

  # liggghts CASE RANKS WALLS DT DIR: one run in DIR (prepared by bench_settle --liggghts).
  liggghts_run() {
    local case_="$1" ranks="$2" walls="$3" dt="$4" dir="$5" log
    local cmd=(liggghts -var dt "$dt" -var steps "$steps" -var walls "$walls" -in settle.in -log none)
    [ "$ranks" = 1 ] || cmd=(mpirun -np "$ranks" "${cmd[@]}")
    log="$(cd "$dir" && "${cmd[@]}" 2>&1)" || { echo "$log" | tail -20 >&2; echo "compare.sh: LIGGGHTS failed in $dir" >&2; exit 1; }
    # the thermo rows: step atoms ke z (pairs in contact per particle); the last one is the end of the bed phase
    echo "$log" | awk -v c="$case_" -v r="$ranks" -v w="$walls" -v rep="$r" '
      /^Loop time of/ { t[++n] = $4; steps = $9; atoms = $12 }
      NF == 4 && $1 ~ /^[0-9]+$/ && $2 ~ /^[0-9]+$/ { z = $4 }
      END { if (n < 2) exit 1
            printf "%s\tliggghts-%s\t%s\t%s\t%.3f\t%.3f\t-\t-\t-\t%s\t%s\t-\t-\n", c, w, r, atoms, atoms * steps / t[1] * 1e-6, atoms * steps / t[2] * 1e-6, rep, z == "" ? "-" : z * atoms }' >> "$results"
  }

  # prepare CASE NX NY NZ [options]: the LIGGGHTS working directory of a case.
  prepare() {
    local dir="$out/$1"; shift
    mkdir -p "$dir"
    cp "$root"/bench/liggghts/*.in "$dir/"
    "$bench" "$1" "$2" "$3" 1 "${@:4}" --liggghts "$dir" >/dev/null
  }

  # user_path: the poured bed of 10,000 spheres (CSV LX LY LZ DT: bench/pour_bed.sh's line)
  # as a user runs it, `tinydem run` on bench/scenes/bed_mono.toml, 1 thread,
  # beside bench_settle --from on the same bed; appended to results.tsv as
  #   path-VARIANT code 1 particles wall-throughput loop-throughput - - - repeat
  # (wall: the whole process; loop: the run's own "done in" time, stepping and
  # output, without reading and set-up; bench_settle: both phases).
  user_path() {
    local csv="$1" lx="$2" ly="$3" lz="$4" dt="$5" n frames dur variant t0 t1 log loop
    tinydem path-bench 1 20 20 25 --dt "$dt" --from "$csv" "$lx" "$ly" "$lz" --no-orientation
    CODE=tinydem-q tinydem path-bench 1 20 20 25 --dt "$dt" --from "$csv" "$lx" "$ly" "$lz"
    n=$(($(wc -l < "$csv") - 1))
    dur="$(awk -v s="$steps" -v dt="$dt" 'BEGIN { printf "%.17g", 2 * s * dt }')"
    frames="$(awk -v d="$dur" 'BEGIN { f = int(30 * d + 0.5); print f < 1 ? 1 : f }')"
    for variant in csv one-frame plain-pictures pictures; do
      local extra=(--no-render) f="$frames"
      [ "$variant" = one-frame ] && f=1
      [ "$variant" = plain-pictures ] && extra=(--size 640x360 --set 'render.pattern="plain"')
      [ "$variant" = pictures ] && extra=(--size 640x360)
      t0="$(date +%s.%N)"
      log="$(OMP_NUM_THREADS=1 "$build/tinydem" run "$root/bench/scenes/bed_mono.toml" --threads 1 "${extra[@]}" \
             --out "$out/run-$variant" --set "run.particles_file=\"$csv\"" --set "run.duration=$dur" --set "run.frames=$f" 2>&1)" ||
        { echo "$log" | tail -5 >&2; echo "compare.sh: tinydem run failed" >&2; exit 1; }
      t1="$(date +%s.%N)"
      loop="$(echo "$log" | awk '/^tinydem: done in/ { print $4 }')"
      awk -v v="$variant" -v n="$n" -v s="$steps" -v t0="$t0" -v t1="$t1" -v loop="$loop" -v f="$f" -v r="$r" 'BEGIN {
        printf "path-run-%s\ttinydem-run\t1\t%d\t%.3f\t%.3f\t-\t%s\t-\t%s\t-\t-\t-\n", v, n, n * 2 * s / (t1 - t0) * 1e-6, n * 2 * s / loop * 1e-6, f, r }' >> "$results"
    done
  }

  cases=()
  bed_mono="" bed_poly=""
  if [ "$cases_on" = 1 ]; then
    cases=("10k 20 20 25 1.5e-4")
    [ "$big" = 1 ] && cases+=("100k $big_lattice 1.5e-4")
    cases+=("poly-10k 20 20 25 6e-5 --poly 0.002 0.01")
    beds="${beds:-$out/beds}"
    echo "the poured beds in $beds (made once by bench/pour_bed.sh, about a minute each) ..." >&2
    bed_mono="$(TINYDEM="$build/tinydem" "$root/bench/pour_bed.sh" mono "$beds")"
    bed_poly="$(TINYDEM="$build/tinydem" "$root/bench/pour_bed.sh" poly "$beds")"
    read -r csv lx ly lz dt <<< "$bed_mono"
    cases+=("poured-10k 20 20 25 $dt --from $csv $lx $ly $lz")
    # the same bed without rolling friction: where the two codes' laws are the same to round-off
    cases+=("poured-10k-no-rolling 20 20 25 $dt --from $csv $lx $ly $lz --effects rotation,sliding,mesh")
    read -r csv lx ly lz dt <<< "$bed_poly"
    cases+=("poured-poly-10k 20 20 25 $dt --from $csv $lx $ly $lz")
  fi

  echo "results in $out (steps $steps per phase, $repeats repeats, OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-unset} GOMP_SPINCOUNT=${GOMP_SPINCOUNT:-unset}); load before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  for c in "${cases[@]+"${cases[@]}"}"; do
    read -r name nx ny nz dt extra <<< "$c"
    [ "$liggghts" = 1 ] && prepare "$name" "$nx" "$ny" "$nz" --dt "$dt" $extra
  done
  for ((r = 1; r <= repeats; ++r)); do
    # shellcheck disable=SC2086  # the lattice is three words
    [ "$big" = 1 ] && [ "$cases_on" = 1 ] && speedup_pair speedup $big_lattice 1000
    # the same at 10,000 spheres, on the poured bed: what a host gives two threads on a bed that stays in the caches
    if [ -n "$bed_mono" ]; then
      read -r csv lx ly lz dt <<< "$bed_mono"
      speedup_pair speedup-poured 20 20 25 1000 --dt "$dt" --from "$csv" "$lx" "$ly" "$lz"
    fi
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
    if [ -n "$bed_mono" ]; then
      echo "repeat $r: the user's path (tinydem run on the poured bed)" >&2
      # shellcheck disable=SC2086  # the line is five words
      user_path $bed_mono
    fi
    # tinydem alone: effects, and sizes for the time per particle-step
    all=rotation,sliding,rolling,twisting,drag,mesh
    for off in none rolling twisting rotation drag sliding; do
      fx="$(echo ",$all," | sed "s/,$off,/,/; s/^,//; s/,$//")"
      tinydem "effects-all-but-$off" 1 20 20 25 --effects "$fx"
    done
    tinydem "effects-all-but-orientation" 1 20 20 25 --effects "$all" --no-orientation
    tinydem "effects-all-with-2-materials" 1 20 20 25 --effects "$all" --materials 2
    tinydem "size-1k" 1 10 10 10 --no-orientation
    tinydem "size-30k" 1 30 30 33 --no-orientation
  done
  echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
fi  # report

awk -F'\t' -v steps="$steps" -v repeats="$repeats" '
  function range(a, b) { return a == b ? sprintf("%.2f", a) : sprintf("%.2f-%.2f", a, b) }
  function upd(key, x) { if (!(key in lo) || x < lo[key]) lo[key] = x; if (!(key in hi) || x > hi[key]) hi[key] = x }
  function per(x, m) { return (x == "" || x == "-" || !m) ? "-" : sprintf("%.2f", x / m) }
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
  # both phases of a bench_settle run as one throughput (the same steps in each)
  function both(s, b) { return 2 / (1 / s + 1 / b) }
  {
    c = $1; code = $2; t = $3; n[c] = $4
    ++rows; rc[rows] = c; rcode[rows] = code; rt[rows] = t; rs[rows] = $5; rb[rows] = $6
    # the repeat: column 10; nine-column results have one tinydem run per repeat, made first
    if (NF >= 10) rr[rows] = $10
    else { if (code == "tinydem") ++runs[c, t]; rr[rows] = runs[c, t] }
    if ($5 != "-") upd("settle" SUBSEP c SUBSEP code SUBSEP t, $5)
    if ($6 != "-") upd("bed" SUBSEP c SUBSEP code SUBSEP t, $6)
    if (code == "tinydem-run") { frames[c] = $8 }
    else if ($5 != "-" && $6 != "-") upd("both" SUBSEP c SUBSEP code SUBSEP t, both($5, $6))
    if ($7 != "-") rss[c, t] = ($7 > rss[c, t]) ? $7 : rss[c, t]
    if ($8 != "-" && code ~ /^tinydem(-q)?$/) { contacts[c] = $8; rebuilds[c] = $9 }
    if (NF >= 13 && code ~ /^tinydem(-q)?$/ && $11 != "-") { touching[c] = $11; walls[c] = $12; pairs[c] = $13 }
    if (NF >= 11 && code ~ /^liggghts/ && $11 != "-") ltouching[c] = $11
    if (!(c in seen)) { seen[c] = 1; order[++nc] = c }
  }
  END {
    printf "\nThe beds: contacts per particle at the end of the bed phase (each contact once: 2x this is the mean coordination number)\n"
    printf "effects of every case: rotation, sliding, rolling friction, rigid walls (LIGGGHTS: hertz, tangential history, rolling_friction epsd3\n"
    printf "with tinydem'"'"'s rolling stiffness and damping); the no-rolling case without rolling friction in both codes\n\n"
    printf "| case | particles | contacts per particle (pairs + walls) | pairs touching per particle, tinydem | the same, LIGGGHTS | candidate pairs per touching pair |\n|---|---|---|---|---|---|\n"
    for (i = 1; i <= nc; ++i) {
      c = order[i]
      if (c ~ /^(effects|size|path)/) continue
      printf "| %s | %d | %s | %s | %s | %s |\n", c, n[c], per(contacts[c], n[c]), per(touching[c], n[c]), per(ltouching[c], n[c]),
             (touching[c] ? sprintf("%.2f", pairs[c] / touching[c]) : "-")
    }
    printf "\nThroughput, million particle-steps per second (min-max over %s repeats, %s steps per phase)\n", repeats, steps
    printf "ratio = tinydem / LIGGGHTS in the same repeat, min-max; tinydem there: the geometric mean of its runs just before and after that LIGGGHTS run\n\n"
    printf "tinydem runs as LIGGGHTS does, without tracking orientations; \"tinydem + q\" tracks them (its cost)\n\n"
    printf "| case | contacts/particle | threads/ranks | phase | tinydem | tinydem + q | LIGGGHTS planes | ratio | LIGGGHTS mesh | ratio |\n|---|---|---|---|---|---|---|---|---|---|\n"
    for (i = 1; i <= nc; ++i) {
      c = order[i]
      if (c ~ /^(effects|size|path)/) continue
      for (t = 1; t <= 2; ++t) for (p = 1; p <= 2; ++p) {
        ph = p == 1 ? "settle" : "bed"
        if (!((ph, c, "tinydem", t) in lo)) continue
        line = sprintf("| %s (%d) | %s | %d | %s | %s", c, n[c], per(contacts[c], n[c]), t, ph == "settle" ? "settling" : "bed", range(lo[ph, c, "tinydem", t], hi[ph, c, "tinydem", t]))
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
    if (("both", "path-bench", "tinydem", 1) in lo) {
      ref = hi["both", "path-bench", "tinydem", 1]
      printf "\nThe user'"'"'s path: the poured bed of %d spheres, %d steps, 1 thread; bench_settle --from on it (both phases),\n", n["path-bench"], 2 * steps
      printf "and tinydem run on bench/scenes/bed_mono.toml with it; wall: the whole process, loop: the run'"'"'s own \"done in\" time\n\n"
      printf "| run | orientation | frames written | M particle-steps/s, wall | loop | best wall / best bench_settle without q |\n|---|---|---|---|---|---|\n"
      printf "| bench_settle --no-orientation | no | - | %s | - | 1.00 |\n", range(lo["both", "path-bench", "tinydem", 1], ref)
      if (("both", "path-bench", "tinydem-q", 1) in lo)
        printf "| bench_settle | yes | - | %s | - | %.2f |\n", range(lo["both", "path-bench", "tinydem-q", 1], hi["both", "path-bench", "tinydem-q", 1]), hi["both", "path-bench", "tinydem-q", 1] / ref
      split("csv one-frame plain-pictures pictures", vs, " ")
      split("--no-render|--no-render|--size 640x360, render.pattern plain|--size 640x360 (checker)", label, "|")
      for (k = 1; k <= 4; ++k) {
        c = "path-run-" vs[k]
        if (!(("settle", c, "tinydem-run", 1) in lo)) continue
        printf "| tinydem run %s | %s | %s | %s | %s | %.2f |\n", label[k], vs[k] == "plain-pictures" ? "no" : "yes", frames[c],
               range(lo["settle", c, "tinydem-run", 1], hi["settle", c, "tinydem-run", 1]), range(lo["bed", c, "tinydem-run", 1], hi["bed", c, "tinydem-run", 1]),
               hi["settle", c, "tinydem-run", 1] / ref
      }
    }
    printf "\nCost of each effect: tinydem, 1 thread, the 10,000-sphere lattice with its velocities (all effects on, drag with water viscosity);\n"
    printf "bed vs all: the best bed throughput against that of all effects on (above 1: the effect costs that much)\n\n"
    printf "| effects | settling | bed | bed vs all | contacts per particle at the end | list builds |\n|---|---|---|---|---|---|\n"
    for (i = 1; i <= nc; ++i) {
      c = order[i]
      if (c !~ /^effects/) continue
      name = c; sub(/^effects-/, "", name); sub(/all-but-none/, "all", name); gsub(/-/, " ", name)
      vs_all = (("bed", "effects-all-but-none", "tinydem", 1) in hi) ? sprintf("%.2f", hi["bed", c, "tinydem", 1] / hi["bed", "effects-all-but-none", "tinydem", 1]) : "-"
      printf "| %s | %s | %s | %s | %s | %s |\n", name, range(lo["settle", c, "tinydem", 1], hi["settle", c, "tinydem", 1]), range(lo["bed", c, "tinydem", 1], hi["bed", c, "tinydem", 1]), vs_all, per(contacts[c], n[c]), rebuilds[c]
    }
    printf "\nTime per particle-step, tinydem, 1 thread, bed phase (best of the repeats; lattices with their velocities)\n\n"
    printf "| spheres | contacts per particle | ns per particle-step |\n|---|---|---|\n"
    split("size-1k 10k size-30k 100k", sizes, " ")
    worst = 0; best = 1e30
    for (s = 1; s <= 4; ++s) {
      c = sizes[s]
      if (!(("bed", c, "tinydem", 1) in hi)) continue
      ns = 1000 / hi["bed", c, "tinydem", 1]
      printf "| %d | %s | %.1f |\n", n[c], per(contacts[c], n[c]), ns
      if (ns > worst) worst = ns; if (ns < best) best = ns
    }
    if (worst > 0) printf "\nlargest / smallest: %.2f\n", worst / best
    if (("bed", "100k", "tinydem", 2) in hi) {
      printf "\n2-thread speed-up at %d spheres (best of each): settling %.2f, bed %.2f\n", n["100k"],
             hi["settle", "100k", "tinydem", 2] / hi["settle", "100k", "tinydem", 1], hi["bed", "100k", "tinydem", 2] / hi["bed", "100k", "tinydem", 1]
      printf "peak resident set at %d spheres: %.1f MB, %.0f bytes per particle (whole process, 1 thread); %.1f MB, %.0f bytes (2 threads)\n", n["100k"],
             rss["100k", 1] / 1e6, rss["100k", 1] / n["100k"], rss["100k", 2] / 1e6, rss["100k", 2] / n["100k"]
    }
  }' "$results"
awk -F'\t' -v lattice="$big_lattice" '
  function upd(key, x) { if (!(key in lo) || x < lo[key]) lo[key] = x; if (!(key in hi) || x > hi[key]) hi[key] = x }
  { upd($1, $2); if (NF > 2) upd($1 "-bed", $3) }
  END { if ("speedup" in lo)
          printf "\n2-thread speed-up at 100,000 spheres, runs back to back (bench_settle %s 1000 on 1, 2, 1 threads, once per repeat; 2 against the mean of the 1s, min-max): settling %.2f-%.2f, bed %.2f-%.2f\n", lattice,
                 lo["speedup"], hi["speedup"], lo["speedup-bed"], hi["speedup-bed"]
        if ("speedup-poured" in lo)
          printf "2-thread speed-up on the poured 5 mm bed of 10,000 spheres, the same way (bench_settle --from, 1000 + 1000 steps): settling %.2f-%.2f, bed %.2f-%.2f\n",
                 lo["speedup-poured"], hi["speedup-poured"], lo["speedup-poured-bed"], hi["speedup-poured-bed"]
        if ("arithmetic" in lo)
          printf "the host, 2 threads / 1, right after them (bench_bandwidth 32, min-max): register arithmetic %.2f-%.2f, memory stream of 32 MB per thread %.2f-%.2f\n",
                 lo["arithmetic"], hi["arithmetic"], lo["memory"], hi["memory"] }' "$host"
