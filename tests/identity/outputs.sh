#!/bin/sh
# tests/identity/outputs.sh: the outputs a refactoring must leave byte-identical (issue 11).
#
#   tests/identity/outputs.sh run BINARY DIR   run the four reference jobs with BINARY in DIR
#   tests/identity/outputs.sh compare A B      compare two such directories; exit 1 on a difference
#   tests/identity/outputs.sh diff A B FILE    show how FILE (a path inside both) differs
#
# The jobs: `ratchet demo`, a default-scene `ratchet simulate`, `ratchet study stability --quick`
# and a `ratchet lab` reduction of the shipped T 307 example. The comparison ignores only what
# is a clock reading: lines naming wall time (summary.yaml wall_time_s, the report's timings) and
# index.csv's wall_time_s column. Everything else, PNGs included, must be the same bytes.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)

run() {
  bin=$2 out=$3
  mkdir -p "$out"
  "$bin" demo --out "$out/demo" --jobs 1 --quiet > "$out/demo.stdout"
  "$bin" simulate default --out "$out/simulate" --quiet > "$out/simulate.stdout"
  "$bin" study stability --quick --out "$out/stability" > "$out/stability.stdout"
  "$bin" lab "$here/data/lab/t307_base_example.csv" --units kPa --out "$out/lab" > "$out/lab.stdout"
}

# scrub FILE ROOT: FILE's bytes as compared (python3, a developer's tool). What goes:
#   - the tree's root and the checkout's directory in recorded paths (two runs in different
#     places are the same run);
#   - clock readings: the wall_time_s / wall_seconds / wall_s columns of CSV tables and of the
#     stability report's table, `created` time stamps, and lines naming a wall time or a rate
#     per second;
#   - the changes a refactoring is allowed to make to output text, each named here: the source
#     files and the design reference that outputs cite (issue 11 moved app/ into folders and
#     brought the design into the repository as docs/design.md).
scrub() {
  case "$1" in
    *.png) cat "$1" ;;
    # A run checkpoint (a shared compression's .bin): its header holds the run's wall time so
    # far (app/run/checkpoint_file.cc: magic, u32 format, u64 scene hash, u64 timeseries bytes,
    # f64 wall time, ...) and the file ends with a CRC-32 over it: both are blanked.
    *.bin) python3 - "$1" <<'PY'
import sys
data = bytearray(open(sys.argv[1], "rb").read())
magic = b"ratchet-run-checkpoint\n"
if data.startswith(magic) and len(data) >= len(magic) + 28 + 4:
    wall = len(magic) + 4 + 8 + 8
    data[wall:wall + 8] = bytes(8)
    data[-4:] = bytes(4)
sys.stdout.buffer.write(bytes(data))
PY
    ;;
    *) python3 - "$1" "$2" "$here" <<'PY'
import csv, io, re, sys
path, root, here = sys.argv[1:4]
text = open(path, encoding="utf-8", errors="surrogateescape").read()
text = text.replace(root + "/", "").replace(here + "/", "")
for old, new in [("app/lab/lab_run.h", "app/records/lab_run.h"),
                 ("(DESIGN §9; keys", "(docs/design.md §8.4; keys"),
                 ("app/material/material_file.h", "app/formats/material_file.h"),
                 ("DESIGN §", "docs/design.md §")]:
    text = text.replace(old, new)
clock = {"wall_time_s", "wall_seconds", "wall_s"}
if path.endswith(".csv"):
    rows = list(csv.reader(io.StringIO(text)))
    drop = [i for i, h in enumerate(rows[0]) if h in clock] if rows else []
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    for r in rows:
        w.writerow([c for i, c in enumerate(r) if i not in drop])
    text = out.getvalue()
else:
    lines, drop = [], None
    for line in text.split("\n"):
        cells = line.split()
        if "wall_s" in cells:  # a fixed-width table with a wall-time column
            drop = cells.index("wall_s")
        elif not cells:
            drop = None
        if drop is not None and len(cells) > drop:
            cells[drop] = "-"
            line = " ".join(cells)
        if re.search(r"created|wall|elapsed|took|seconds|per second|steps/s", line, re.I):
            continue
        lines.append(line)
    text = "\n".join(lines)
sys.stdout.write(text)
PY
    ;;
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
    scrub "$a/$f" "$a" > /tmp/identity.sa.$$
    scrub "$b/$f" "$b" > /tmp/identity.sb.$$
    if ! cmp -s /tmp/identity.sa.$$ /tmp/identity.sb.$$; then
      echo "differs: $f"; bad=1
    fi
  done < /tmp/identity.a.$$
  rm -f /tmp/identity.*.$$
  [ $bad -eq 0 ] && echo "identical (clock readings aside): $a $b"
  return $bad
}

case "${1:-}" in
  run) run "$@" ;;
  compare) compare "$2" "$3" ;;
  diff)
    scrub "$2/$4" "$2" > /tmp/identity.da.$$
    scrub "$3/$4" "$3" > /tmp/identity.db.$$
    diff /tmp/identity.da.$$ /tmp/identity.db.$$; st=$?
    rm -f /tmp/identity.d?.$$
    exit $st ;;
  *) echo "usage: $0 run BINARY DIR | compare A B | diff A B FILE" >&2; exit 2 ;;
esac
