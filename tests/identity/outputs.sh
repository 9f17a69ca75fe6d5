#!/bin/sh
# tests/identity/outputs.sh: the outputs a refactoring must leave byte-identical (issue 11).
#
#   tests/identity/outputs.sh run BINARY DIR   run the four reference jobs with BINARY into DIR
#   tests/identity/outputs.sh compare A B      compare two such directories; exit 1 on a difference
#
# The jobs: `ratchet demo`, a default-scene `ratchet simulate`, `ratchet study stability --quick`
# and a `ratchet lab` reduction of the shipped T 307 example. The comparison ignores only what
# is a clock reading: lines naming wall time (summary.yaml wall_time_s, the report's timings) and
# index.csv's wall_time_s column. Everything else, PNGs included, must be the same bytes.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)

run() {
  bin=$1 out=$2
  mkdir -p "$out"
  "$bin" demo --out "$out/demo" --jobs 1 --quiet > "$out/demo.stdout"
  "$bin" simulate default --out "$out/simulate" --quiet > "$out/simulate.stdout"
  "$bin" study stability --quick --out "$out/stability" > "$out/stability.stdout"
  "$bin" lab "$here/data/lab/t307_base_example.csv" --units kPa --out "$out/lab" > "$out/lab.stdout"
}

# Drop clock readings: any line mentioning wall time or seconds of elapsed time, and the
# wall_time_s column of CSV tables (found by its header).
scrub() {
  case "$1" in
    *.csv)
      awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_time_s") w = i }
               { if (w) $w = ""; print }' OFS=, "$1" ;;
    *.png) cat "$1" ;;
    *) grep -v -i -E 'wall|elapsed|[0-9] ?s\)|took|seconds|per second|steps/s' "$1" || true ;;
  esac
}

compare() {
  a=$1 b=$2 bad=0
  (cd "$a" && find . -type f | sort) > /tmp/identity.a.$$
  (cd "$b" && find . -type f | sort) > /tmp/identity.b.$$
  if ! diff /tmp/identity.a.$$ /tmp/identity.b.$$; then
    echo "the two trees hold different files"; bad=1
  fi
  while read -r f; do
    [ -f "$b/$f" ] || continue
    scrub "$a/$f" > /tmp/identity.sa.$$
    scrub "$b/$f" > /tmp/identity.sb.$$
    if ! cmp -s /tmp/identity.sa.$$ /tmp/identity.sb.$$; then
      echo "differs: $f"; bad=1
    fi
  done < /tmp/identity.a.$$
  rm -f /tmp/identity.*.$$
  [ $bad -eq 0 ] && echo "identical (clock readings aside): $a $b"
  return $bad
}

case "${1:-}" in
  run) run "$2" "$3" ;;
  compare) compare "$2" "$3" ;;
  *) echo "usage: $0 run BINARY DIR | compare A B" >&2; exit 2 ;;
esac
