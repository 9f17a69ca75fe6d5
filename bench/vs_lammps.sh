#!/usr/bin/env bash
# `make bench`: LAMMPS (gran/hooke/history, the peer input of ../shared/peers/lammps) and
# dem_bench side by side in one run, LAMMPS before and after ours, and every ratio
# ours / LAMMPS, wall clock and per CPU second (bench/README.md). Without `lmp` on the PATH or
# without the peer folder, the LAMMPS columns are skipped with a note and dem_bench runs alone.
#
# Env: NS="400 4000" (N = 40000 too when its packing is in $RATCHET_BENCH_DATA),
#      NSTEPS=auto (1.6e7 / N steps per run, at least 200: the same particle-steps at every N;
#      or a number for every N),
#      CONFIGS="" (all eight; or e.g. "verlet-hooke-friction gear5-area-friction"),
#      THREADS=1, BENCH=./build/bench/dem_bench, PEERS=<repo>/../shared/peers/lammps,
#      BENCH_ARGS="--sort" (dem_bench options; --sort re-sorts the disks by cell at rebuilds, as
#      LAMMPS sorts its atoms by default, atom_modify sort; BENCH_ARGS="" turns it off),
#      ROUNDS=3 (LAMMPS, ours, LAMMPS repeated: each program's best round is compared, since
#      these machines run a fixed loop at either of two speeds about 2x apart, run by run;
#      the min-max of the rounds is printed beside it, bench/README.md)
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
BENCH=${BENCH:-$here/build/bench/dem_bench}
PEERS=${PEERS:-$here/../shared/peers/lammps}
[ -d "$PEERS" ] || PEERS=/work/shared/peers/lammps
NS=${NS:-"400 4000"}
NSTEPS=${NSTEPS:-auto}
BENCH_ARGS=${BENCH_ARGS---sort}
steps_for() {  # the steps of one run at N = $1
  if [ "$NSTEPS" = auto ]; then echo $(( 16000000 / $1 > 200 ? 16000000 / $1 : 200 )); else echo "$NSTEPS"; fi
}
CONFIGS=${CONFIGS:-""}
THREADS=${THREADS:-1}
ROUNDS=${ROUNDS:-3}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1

have_lammps=1
if ! command -v lmp > /dev/null 2>&1; then
  echo "note: lmp not found on the PATH: the LAMMPS columns are skipped (Debian: apt-get install lammps)"
  have_lammps=0
elif [ ! -f "$PEERS/in.bench.lmp" ]; then
  echo "note: no peer input $PEERS/in.bench.lmp: the LAMMPS columns are skipped"
  have_lammps=0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ $have_lammps = 1 ]; then
  cp -r "$PEERS"/. "$work"/ && mkdir -p "$work/logs" "$work/data"
  [ -n "${RATCHET_BENCH_DATA:-}" ] && cp -n "$RATCHET_BENCH_DATA"/pack_*.data "$work/data/" 2> /dev/null
fi

# One LAMMPS run: prints "<particle-steps per s wall> <per CPU s>" or nothing.
lammps_rate() {
  local n=$1 tag=$2 log steps
  steps=$(steps_for "$n")
  log="$work/logs/bench_${n}_$tag.log"
  (cd "$work" && lmp -in in.bench.lmp -var N "$n" -var nsteps "$steps" -log "$log" -echo none \
      > /dev/null 2>&1) || return 0
  awk -v n="$n" '/^Loop time of/ {t = $4; s = $9} /% CPU use/ {c = $1}
    END {if (t > 0) {c = (c > 0 ? c : 100); printf "%.4g %.4g\n", n * s / t, n * s / t / (c / 100)}}' "$log"
}

printf "%-28s %7s %12s %12s %12s %12s %9s %9s  %s\n" config N ours_wall ours_cpu lammps_wall \
  lammps_cpu ratio_wall ratio_cpu "rounds: ours_cpu min-max, lammps_cpu min-max"
for n in $NS; do
  if [ $have_lammps = 1 ] && [ ! -f "$work/data/pack_$n.data" ]; then
    echo "note: N = $n: no pack_$n.data (make it with in.pack.lmp, bench/README.md): skipped"
    continue
  fi
  args=(--n "$n" --steps "$(steps_for "$n")" --threads "$THREADS")
  [ -n "${BENCH_ARGS:-}" ] && read -r -a extra <<< "$BENCH_ARGS" && args+=("${extra[@]}")
  [ $have_lammps = 1 ] && args+=(--data-dir "$work/data")
  ours="$work/ours_$n" peer="$work/lammps_$n"
  : > "$ours"
  : > "$peer"
  # LAMMPS once, then each round: ours (every config), LAMMPS.
  [ $have_lammps = 1 ] && lammps_rate "$n" r0 >> "$peer"
  for r in $(seq "$ROUNDS"); do
    out=$(mktemp -p "$work")
    if [ -z "$CONFIGS" ]; then
      "$BENCH" "${args[@]}" > "$out" 2> "$out.err"
    else
      for c in $CONFIGS; do "$BENCH" "${args[@]}" --config "$c" >> "$out" 2>> "$out.err"; done
    fi
    # Ours: config, wall rate (stdout), per-CPU-second rate (stderr), line by line.
    paste -d' ' <(grep '^config=' "$out") <(grep 'particle-steps per cpu s' "$out.err") |
      awk '{split($1, c, "="); split($4, w, "=");
            match($0, /\([0-9.e+-]+ particle-steps per cpu s\)/);
            cpu = substr($0, RSTART + 1, RLENGTH - 1); split(cpu, cc, " ");
            print c[2], w[2], cc[1]}' >> "$ours"
    [ $have_lammps = 1 ] && lammps_rate "$n" "r$r" >> "$peer"
  done
  # Each program's best: the fastest wall rate of its rounds, and the fastest per-CPU rate.
  read -r lw lc lcmin lcmax <<< "$(awk 'NF == 2 {if ($1 > w) w = $1; if ($2 > c) c = $2;
      if (mn == "" || $2 < mn) mn = $2; if ($2 > mx) mx = $2}
    END {if (w > 0) printf "%.4g %.4g %.3g %.3g\n", w, c, mn, mx}' "$peer")"
  awk -v n="$n" -v lw="${lw:-}" -v lc="${lc:-}" -v lr="${lcmin:-}-${lcmax:-}" '
    {if (!($1 in w)) order[++k] = $1;
     if ($2 > w[$1]) w[$1] = $2; if ($3 > c[$1]) c[$1] = $3;
     if (!($1 in mn) || $3 < mn[$1]) mn[$1] = $3; if ($3 > mx[$1]) mx[$1] = $3}
    END {for (i = 1; i <= k; ++i) {x = order[i];
      range = sprintf("%.3g-%.3g", mn[x], mx[x]);
      if (lw != "") printf "%-28s %7s %12.4g %12.4g %12s %12s %8.2fx %8.2fx  %s, %s\n", x, n, w[x], c[x], lw, lc, w[x] / lw, c[x] / lc, range, lr;
      else printf "%-28s %7s %12.4g %12.4g %12s %12s %9s %9s  %s\n", x, n, w[x], c[x], "-", "-", "-", "-", range}}' "$ours"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg); threads=$THREADS, NSTEPS=$NSTEPS timed steps, dem_bench ${BENCH_ARGS:-(no options)}, best of $ROUNDS rounds"
