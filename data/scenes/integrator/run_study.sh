#!/bin/sh
# The integrator study of issue 14 (docs/numerics.md, "The integrator study"): which integrator
# and time step give every result (M_R, zeta, B_L, B_U, A_H_fit, strain rate) within 1 % of its
# converged value at the least cost, on four scenes: the default, high P0/k_n, high k_t/k_n and
# large Delta sigma (the *.yaml beside this file). One `ratchet study convergence` per scene into
# OUT/<scene>/; each is resumable, so the same command continues an interrupted study (and
# re-analyses a finished one at no cost).
#
#   usage: data/scenes/integrator/run_study.sh RATCHET OUT [JOBS]
#   e.g.   nohup data/scenes/integrator/run_study.sh build/ratchet /work/integrator-study 2 &
#
# Ladders: Gear-5 and velocity Verlet at 0.8, 0.4, 0.2, 0.1 of each one's dt limit (the stages
# after the compression), t0 x 1, 2, 4, 8 (Gear-5 at the scene's dt), no N ladder (x 1 is the
# scene's own run), 2 replicas (the least the study takes; the seed-to-seed spread is measured on
# the default scene already, docs/numerics.md). 13 runs per scene, 52 in all, of which 3 per scene
# compress (the Gear-5 rungs share one packing; the Verlet rungs cycle the same packing, switching
# to Verlet at the cyclic stage, from a cache entry of their own; the replica has its own); about
# 4 CPU-hours in all (docs/numerics.md, "The integrator study").
# (tests/app/study/convergence_test.cc checks that every case of these ladders is valid.)
ladders="--tolerance 0.01 --integrators gear5,verlet --dt-fractions 0.8,0.4,0.2,0.1 --t0-factors 1,2,4,8 --n-factors 1 --replicas 2"
set -eu
if [ $# -lt 2 ]; then
  echo "usage: $0 RATCHET OUT [JOBS]" >&2
  exit 2
fi
ratchet=$1
out=$2
jobs=${3:-2}
here=$(cd "$(dirname "$0")" && pwd)
for scene in default high_p0 high_kt large_dsigma; do
  # shellcheck disable=SC2086 # $ladders is a list of flags
  "$ratchet" study convergence "$here/$scene.yaml" --out "$out/$scene" --jobs "$jobs" --resume \
    --quiet $ladders
done
for scene in default high_p0 high_kt large_dsigma; do
  echo "== $scene: $out/$scene/recommended.yaml"
  cat "$out/$scene/recommended.yaml"
done
