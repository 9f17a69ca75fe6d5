# The path-independent half of data/sweeps/tangential_law.yaml at its three largest Delta sigma
# (0.15, 0.2, 0.3; two seeds): members m0014-m0019 of the full sweep are m0000-m0005 here, scene
# for scene. The first four path-independent members (Delta sigma = 0.05 and 0.1) ran in the ninth
# and tenth sessions; tangential_law_pi_low.yaml reruns them (docs/runs/README.md). Run from the
# repository's top:
#   ratchet sweep docs/validation/tangential_law_pi_high.yaml --out runs/tl_pi_high --jobs 2 --resume
name: tangential-law-path-independent-high
base: ../../data/scenes/paper/fig7.yaml
overrides:
  loading.stages[0].ramp_time: 2000
  loading.stages[1].cycles: 1000
  material.tangential_law: path-independent
axes:
  - key: loading.stages[1].dsigma
    values: [0.15, 0.2, 0.3]
mode: grid
replicas: 2
