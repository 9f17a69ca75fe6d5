#!/usr/bin/env bash
# Regenerates the runs, figures and table of docs/validation.md: the default scene
# (data/scenes/default.yaml) at Delta sigma = 0.03, 0.14 and 0.3. About 3 CPU-minutes; the two
# cores run two scenes at a time.
#   bash docs/validation/make_validation.sh            (after `make build`)
set -euo pipefail
cd "$(dirname "$0")/../.."
R=${R:-build/ratchet}
OUT=${OUT:-build/validation}
mkdir -p "$OUT"
run() {
  local ds=$1 scene="$OUT/default-dsigma-$1.yaml"
  sed "s/^      dsigma: 0.14/      dsigma: $ds/; s/^name: default/name: default-dsigma-$ds/" \
    data/scenes/default.yaml > "$scene"
  rm -rf "$OUT/dsigma-$ds"
  "$R" simulate "$scene" --out "$OUT/dsigma-$ds" --quiet
}
run 0.03 & run 0.14 & wait
run 0.3
for ds in 0.03 0.14 0.3; do
  for p in loops strain resilient; do cp "$OUT/dsigma-$ds/$p.png" "docs/validation/dsigma-$ds-$p.png"; done
done
printf "| dsigma | regime | strain rate [1/cycle] | M_R [P0] | zeta | steady window | max sigma1 RMS error | max energy-balance error |\n"
printf "|---|---|---|---|---|---|---|---|\n"
for ds in 0.03 0.14 0.3; do
  s="$OUT/dsigma-$ds/summary.yaml"
  val() { grep -A0 "^  $1:" "$s" | sed -E 's/.*value: ([^,]*), stderr: ([^}]*)}.*/\1 ± \2/'; }
  printf "| %s | %s | %s | %s | %s | %s–%s | %s | %s |\n" "$ds" \
    "$(grep '^  regime:' "$s" | awk '{print $2}')" "$(val strain_rate)" "$(val M_R)" "$(val zeta)" \
    "$(grep '^  first_cycle:' "$s" | awk '{print $2}')" "$(grep '^  last_cycle:' "$s" | awk '{print $2}')" \
    "$(grep 'sigma1_rms_error_max' "$s" | awk '{print $2}')" "$(grep 'energy_balance_error_max' "$s" | awk '{print $2}')"
done
