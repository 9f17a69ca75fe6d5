#!/usr/bin/env python3
"""Synthetic laboratory records for `ratchet lab` (data/lab/README.md). Deterministic (seeded).

t307_base_example.csv   per-cycle records of an AASHTO T 307 base/subbase test: conditioning
                        (500 cycles) and sequences 1-15 (100 cycles each) at the protocol stresses,
                        resilient strain from the MEPDG law k1 = 1100, k2 = 0.62, k3 = -0.11
                        (p_a = 101.325 kPa) with 1 % multiplicative noise, permanent strain from
                        eps_p = 2e-4 N^0.18 over the cumulative cycle count.
t307_timeseries_example.csv  raw time series (100 samples/s, haversine 0.1 s pulse + 0.9 s rest)
                        of the first three base sequences, 12 cycles each: shows cycle and sequence
                        detection; the sequences are flagged as truncated (12 of 100 cycles).
"""
import math
import random

PA = 101.325
K1, K2, K3 = 1100.0, 0.62, -0.11
BASE = [  # sequence, sigma3, sigma_cyclic, cycles (AASHTO T 307 Table 1, kPa)
    (0, 103.4, 93.1, 500), (1, 20.7, 18.6, 100), (2, 20.7, 37.3, 100), (3, 20.7, 55.9, 100),
    (4, 34.5, 31.0, 100), (5, 34.5, 62.0, 100), (6, 34.5, 93.1, 100), (7, 68.9, 62.0, 100),
    (8, 68.9, 124.1, 100), (9, 68.9, 186.1, 100), (10, 103.4, 62.0, 100), (11, 103.4, 93.1, 100),
    (12, 103.4, 186.1, 100), (13, 137.9, 93.1, 100), (14, 137.9, 124.1, 100),
    (15, 137.9, 248.2, 100)]


def mepdg(s3, sd):
    theta = sd + 3 * s3
    tau = math.sqrt(2) / 3 * sd
    return K1 * PA * (theta / PA) ** K2 * (tau / PA + 1) ** K3


def per_cycle(path):
    rng = random.Random(307)
    n_total = 0
    with open(path, "w") as f:
        f.write("# synthetic AASHTO T 307 base test (data/lab/make_examples.py); stresses in kPa\n")
        f.write("sequence,cycle,sigma3 [kPa],sigma_d [kPa],eps_r,eps_p\n")
        for seq, s3, sd, cycles in BASE:
            for c in range(1, cycles + 1):
                n_total += 1
                s3m = s3 * (1 + rng.gauss(0, 0.002))
                sdm = sd * (1 + rng.gauss(0, 0.003))
                eps_r = sdm / mepdg(s3m, sdm) * (1 + rng.gauss(0, 0.01))
                eps_p = 2e-4 * n_total ** 0.18
                f.write(f"{seq},{c},{s3m:.4f},{sdm:.4f},{eps_r:.6e},{eps_p:.6e}\n")


def time_series(path):
    rng = random.Random(11)
    dt = 0.01
    t = 0.0
    with open(path, "w") as f:
        f.write("# synthetic raw T 307 time series (data/lab/make_examples.py)\n")
        f.write("time,confining_pressure [kPa],axial_stress [kPa],axial_strain\n")
        eps_perm = 0.0
        for seq, s3, sd, _ in BASE[1:4]:
            contact = sd / 9.0  # contact stress = 0.1 sigma_max, cyclic = 0.9 sigma_max
            eps_r = sd / mepdg(s3, sd)
            for _ in range(12):
                for k in range(100):  # one 1 s cycle
                    tc = k * dt
                    pulse = 0.5 * (1 - math.cos(2 * math.pi * tc / 0.1)) if tc < 0.1 else 0.0
                    q = contact + sd * pulse
                    eps = eps_perm + eps_r * pulse
                    f.write(f"{t:.3f},{s3 + rng.gauss(0, 0.05):.3f},{q + rng.gauss(0, 0.05):.4f},"
                            f"{eps + rng.gauss(0, 1e-7):.6e}\n")
                    t += dt
                eps_perm += 2e-6


if __name__ == "__main__":
    per_cycle("t307_base_example.csv")
    time_series("t307_timeseries_example.csv")
