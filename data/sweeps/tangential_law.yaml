# The ratcheting study of issue 16: does linear ratcheting survive a change of the tangential
# contact law, and by how much does the strain rate change? The strain rate and M_R over the
# Delta sigma ladder of Fig. 9(b) (fig9b.yaml: the fig7 scene, the pressure ramped over 2000 t_s,
# 1000 cycles, two seeds) with each tangential law (docs/contact_laws.md):
#   cundall-strack    Eqs. 4-6, the paper's (these ten members are fig9b's, scene for scene)
#   path-independent  McNamara, Garcia-Rojo & Herrmann, PRE 77, 031304 (2008)
#   ratchet sweep data/sweeps/tangential_law.yaml --out runs/tangential_law --jobs 2
#   ratchet calibrate runs/tangential_law --model run-law ...   (docs/validation.md)
# 20 members of about 40 minutes each alone on one core (docs/validation.md, "Tangential law").
# tests/app/sweep/tangential_law_slow_test.cc runs a reduced ladder of it (label slow).
name: tangential-law
base: ../scenes/paper/fig7.yaml
overrides:
  loading.stages[0].ramp_time: 2000
  loading.stages[1].cycles: 1000
axes:
  - key: material.tangential_law
    values: [cundall-strack, path-independent]
  - key: loading.stages[1].dsigma
    values: [0.05, 0.1, 0.15, 0.2, 0.3]
mode: grid
replicas: 2
