#!/usr/bin/env bash
# Carries the long studies' finished runs from one machine to the next through the repository.
#
# A development machine does not outlive its session, and the paper study and the tangential-law
# study take more CPU-hours than one session has. This keeps, for every finished run under a run
# directory (a directory with summary.yaml and no checkpoint.bin), the small files the fits read:
# summary.yaml, cycles.csv, stages.csv, scene.resolved.yaml; and for every sweep its index.csv and
# sweep.resolved.yaml, for a study its study.yaml, reproduction.csv and report.md. Not kept:
# timeseries.csv (tens of MB per 1000-cycle run; the fits do not read it), checkpoints, the
# shared-compression cache, plots. A run still in progress is not kept: it restarts.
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
    saved=0
    # Finished runs: summary.yaml and no checkpoint.bin beside it.
    while IFS= read -r -d '' summary; do
      run=$(dirname "$summary")
      [ -e "$run/checkpoint.bin" ] && continue
      rel=${run#"$from"}
      mkdir -p "$to$rel"
      for f in summary.yaml cycles.csv stages.csv scene.resolved.yaml; do
        [ -e "$run/$f" ] && cp -p "$run/$f" "$to$rel/$f"
      done
      saved=$((saved + 1))
    done < <(find "$from" -name summary.yaml -print0 | sort -z)
    # The sweeps' and the study's own tables.
    while IFS= read -r -d '' f; do
      rel=${f#"$from"}
      mkdir -p "$to$(dirname "$rel")"
      cp -p "$f" "$to$rel"
    done < <(find "$from" \( -name index.csv -o -name sweep.resolved.yaml -o -name study.yaml \
               -o -name reproduction.csv -o -name report.md \) -print0 | sort -z)
    echo "$0: $saved finished runs of $from kept in $to"
    ;;
  restore)
    mkdir -p "$to"
    cp -Rpn "$from/." "$to/"
    echo "$0: $from restored into $to (nothing overwritten)"
    ;;
  *) usage ;;
esac
