# An AASHTO T 307 base/subbase replay (data/protocols/aashto_t307_base.yaml) on the realistic
# granular base of data/scenes/monotonic_base.yaml (mu = 0.5, rolling resistance mu_r = 0.5,
# compacted at mu_p = 0.05; peak friction angle 41.2 deg, docs/validation.md), reduced afterwards
# like a laboratory record (docs/scenes.md, "Protocol replay"; docs/validation.md, "A T 307
# replay of the realistic base"):
#
#   ratchet simulate data/scenes/protocol_t307_base_realistic.yaml --out /tmp/t307r
#   ratchet lab /tmp/t307r/protocol_record.csv --protocol /tmp/t307r/protocol_run.yaml \
#       --out /tmp/t307r/lab --skip-bad-rows
#
# The mapping as in protocol_t307_base.yaml: 103.4 kPa of the table is P0, a 4000 t_s pulse, the
# default rest of 1000 t_s, at most 10 cycles per sequence (a reported deviation). Unlike the
# mu = 0.1 material it carries every sequence, 15 included (sigma_d / sigma3 = 1.8). Measured:
# 18 min wall, 7.8 CPU-min on a shared core (15 December 2026). --skip-bad-rows: the first cycle
# of sequence 3 has a negative recoverable strain (the packing still settling after the ramp to
# the new stresses), which the lab reader refuses; the reduction uses the last 5 cycles.
name: protocol-t307-base-realistic
seed: 1
sample:
  particles: 400
material:
  normal_law: area
  kn: 2.0e6                    # [N/m]
  kt_over_kn: 0.33
  friction: 0.5
  rolling_friction: 0.5        # mu_r (docs/contact_laws.md, "Rolling resistance")
loading:
  P0_over_kn: 1.0e-4
  stages:
    - type: compression
      preparation: {friction: 0.05}   # compact at mu_p = 0.05, then come to rest at mu = 0.5
    - type: protocol
      protocol: t307-base
      stress_scale: 103.4      # [kPa]: the table stress that is P0
      pulse: 4000              # [t_s]: the standard's 0.1 s
      cycles_per_sequence: 10  # a reported deviation: the table asks 500 + 15 x 100
