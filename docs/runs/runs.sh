#!/usr/bin/env bash
# Carries the long studies' finished runs from one machine to the next through the repository.
#
# A development machine does not outlive its session, and the paper, tangential-law and integrator
# studies take more CPU-hours than one session has. This keeps the tables (*.csv, *.yaml, *.md)
# under a run directory: of every finished run (summary.yaml and no checkpoint.bin) all but
# timeseries.csv (tens of MB per 1000-cycle run; no fit reads it), and those of the sweeps and
# studies around them (index.csv, sweep.resolved.yaml, study.yaml, convergence.csv, ...). Not
# kept: timeseries.csv, checkpoints, the shared-compression cache, plots, and any run still in
# progress (it restarts).
#
#   bash docs/runs/runs.sh save    RUN_DIR docs/runs/NAME   # after a session's runs
#   bash docs/runs/runs.sh restore docs/runs/NAME RUN_DIR   # before resuming them elsewhere
#
# After `restore`, the same `ratchet sweep ... --resume` or `ratchet study paper ... --resume`
# command skips every restored run (a run directory with summary.yaml and no checkpoint is
# finished, app/run/simulate.cc) and continues with the rest. `restore` never overwrites.
set -euo pipefail

usage() { echo "usage: $0 save RUN_DIR ARCHIVE_DIR | restore ARCHIVE_DIR RUN_DIR" >&2; exit 2; }
[ $# -eq 3 ] || usage
mode=$1 from=${2%/} to=${3%/}
[ -d "$from" ] || { echo "$0: $from: no such directory" >&2; exit 1; }

case "$mode" in
  save)
    mkdir -p "$to"
    saved=0 skipped=0
    # A run directory is finished when it has summary.yaml and no checkpoint.bin, in progress
    # when it has a checkpoint or a timeseries.csv without summary.yaml.
    finished() { [ -e "$1/summary.yaml" ] && [ ! -e "$1/checkpoint.bin" ]; }
    running() { [ -e "$1/checkpoint.bin" ] || { [ -e "$1/timeseries.csv" ] && [ ! -e "$1/summary.yaml" ]; }; }
    while IFS= read -r -d '' f; do
      d=$(dirname "$f") rel=${f#"$from"}
      case "$rel" in */compressions/*) continue ;; esac
      if running "$d"; then continue; fi
      if finished "$d" && [ "$(basename "$f")" = timeseries.csv ]; then continue; fi
      mkdir -p "$to$(dirname "$rel")"
      cp -p "$f" "$to$rel"
    done < <(find "$from" -type f \( -name '*.csv' -o -name '*.yaml' -o -name '*.md' \) -print0 | sort -z)
    while IFS= read -r -d '' s; do
      if finished "$(dirname "$s")"; then saved=$((saved + 1)); fi
    done < <(find "$from" -name summary.yaml -print0)
    while IFS= read -r -d '' d; do
      if running "$d"; then skipped=$((skipped + 1)); fi
    done < <(find "$from" -type d -print0)
    echo "$0: $saved finished runs of $from kept in $to ($skipped in progress left out)"
    ;;
  restore)
    mkdir -p "$to"
    cp -Rpn "$from/." "$to/"
    echo "$0: $from restored into $to (nothing overwritten)"
    ;;
  *) usage ;;
esac
