#!/usr/bin/env bash
# Builds one `ratchet study paper` directory from every finished run the repository keeps, so that
# a single `ratchet study paper --out DIR --resume` fits all the laws (docs/reproduction.md):
#
#   bash docs/runs/paper_study_dir.sh assemble DIR   # then: ratchet study paper --out DIR --resume
#   bash docs/runs/paper_study_dir.sh check DIR      # after it: the preparations against the runs'
#
# `assemble` restores docs/runs/paper-study (the sweeps run since the eleventh session, in the
# study's layout) and adds the sweeps the earlier machines ran, whose runs survive as tables in
# docs/reproduction/study (<sweep>_<member>_summary.yaml and _cycles.csv, <sweep>_index.csv): each
# member becomes DIR/<sweep>/runs/members/<member>/ with its summary.yaml and cycles.csv, which a
# resumed sweep takes as finished (app/run/simulate.cc) and the fits read. Nothing is overwritten.
# The study then runs only what no machine kept: the prepared sweeps' preparation searches
# (compression-only runs, minutes each) and the 40-cycle rate_t0 sweep.
#
# `check` compares each prepared sweep's preparation friction, found again by the study, with the
# friction its kept members were compressed at (their summary.yaml preparation.friction): the
# same search on the same packing must find the same friction, and a difference means the
# members came from another preparation than the one the report names.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
usage() { echo "usage: $0 assemble DIR | check DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
mode=$1 dir=${2%/}

case "$mode" in
  assemble)
    bash "$here/runs.sh" restore "$here/paper-study" "$dir" > /dev/null
    # A sweep's index.csv is derived from its members: the kept one is the newest (restore
    # leaves an older copy from an earlier assembly in place).
    (cd "$here/paper-study" && find . -name index.csv -print0) |
      while IFS= read -r -d '' f; do cp -p "$here/paper-study/$f" "$dir/$f"; done
    tables=$here/../reproduction/study
    added=0
    for index in "$tables"/*_index.csv; do
      sweep=$(basename "$index" _index.csv)
      mkdir -p "$dir/$sweep/runs/members"
      [ -e "$dir/$sweep/runs/index.csv" ] || cp -p "$index" "$dir/$sweep/runs/index.csv"
      for summary in "$tables/${sweep}"_m*_summary.yaml; do
        member=$(basename "$summary" _summary.yaml)
        member=${member#"${sweep}_"}
        to=$dir/$sweep/runs/members/$member
        [ -e "$to/summary.yaml" ] && continue
        mkdir -p "$to"
        cp -p "$summary" "$to/summary.yaml"
        cp -p "$tables/${sweep}_${member}_cycles.csv" "$to/cycles.csv"
        added=$((added + 1))
      done
    done
    echo "$0: $dir holds docs/runs/paper-study and $added runs from docs/reproduction/study"
    ;;
  check)
    status=0
    for prep in "$dir"/*/preparation/summary.yaml; do
      [ -e "$prep" ] || continue
      sweep=$(basename "$(dirname "$(dirname "$prep")")")
      found=$(awk '/^preparation:/{p=1;next} p&&/friction:/{print $2; exit}' "$prep")
      same=1
      for s in "$dir/$sweep"/runs/members/*/summary.yaml; do
        used=$(awk '/^preparation:/{p=1;next} p&&/friction:/{print $2; exit}' "$s")
        if [ -n "$used" ] && [ "$used" != "$found" ]; then
          echo "$sweep: $(basename "$(dirname "$s")") was compressed at friction $used, the study's preparation found $found"
          same=0 status=1
        fi
      done
      if [ $same -eq 1 ]; then
        echo "$sweep: every kept member was compressed at the preparation's friction $found"
      fi
    done
    exit $status
    ;;
  *) usage ;;
esac
