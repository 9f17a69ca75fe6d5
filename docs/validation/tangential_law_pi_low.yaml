# The path-independent half of data/sweeps/tangential_law.yaml at its two smallest Delta sigma
# (0.05, 0.1; two seeds): members m0010-m0013 of the full sweep are m0000-m0003 here, scene for
# scene. These four ran in the ninth and tenth sessions on a machine that is gone
# (docs/runs/README.md); this reruns them. With tangential_law_pi_high.yaml (the other six) it
# is the whole path-independent half. Run from the repository's top:
#   ratchet sweep docs/validation/tangential_law_pi_low.yaml --out runs/tl_pi_low --jobs 2 --resume
name: tangential-law-path-independent-low
base: ../../data/scenes/paper/fig7.yaml
overrides:
  loading.stages[0].ramp_time: 2000
  loading.stages[1].cycles: 1000
  material.tangential_law: path-independent
axes:
  - key: loading.stages[1].dsigma
    values: [0.05, 0.1]
mode: grid
replicas: 2
