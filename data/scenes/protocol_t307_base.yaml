# An AASHTO T 307 base/subbase replay (data/protocols/aashto_t307_base.yaml) on the default
# scene's N = 400 disks of the paper's weak material (mu = 0.1, k_t/k_n = 0.33, P0 = 1e-4 k_n),
# reduced afterwards like a laboratory record (docs/scenes.md, "Protocol replay"):
#
#   ratchet simulate data/scenes/protocol_t307_base.yaml --out /tmp/t307
#   ratchet lab /tmp/t307/protocol_record.csv --protocol /tmp/t307/protocol_run.yaml --out /tmp/t307/lab
#
# 103.4 kPa (15 psi, the conditioning's confinement) of the table is P0. A quasi-static pulse of
# 4000 t_s (docs/numerics.md), the default rest of 1000 t_s, and at most 10 cycles per sequence
# (the standard's 2000 cycles would take days; the cap is reported in summary.yaml). This
# material cannot carry sequence 2 (sigma_max = 2 sigma3 needs a 2D friction angle of 30 deg; mu
# = 0.1 peaks near 15 deg, docs/validation.md): the test ends there by T 307's 5 % rule. Not run
# here; the whole capped table is 8.2e5 t_s, 1.6e7 steps, about 7 CPU-minutes at the measured
# 6.5e-8 CPU-s per particle-step (docs/numerics.md), the standard's 2000 cycles about 1.5 CPU-hours.
name: protocol-t307-base
seed: 1
sample:
  particles: 400
material:
  normal_law: area
  kn: 2.0e6                    # [N/m]
  kt_over_kn: 0.33
  friction: 0.1
loading:
  P0_over_kn: 1.0e-4
  stages:
    - type: compression
    - type: protocol
      protocol: t307-base
      stress_scale: 103.4      # [kPa]: the table stress that is P0
      pulse: 4000              # [t_s]: the standard's 0.1 s
      cycles_per_sequence: 10  # a reported deviation: the table asks 500 + 15 x 100
