#!/usr/bin/env python3
"""Lab files as machines and databases write them, derived from the synthetic examples of this
directory (make_examples.py), for the reader tests of issue 13 (tests/app/records/records_test.cc).
Deterministic: run `python3 make_variants.py` here to regenerate variants/. Public domain."""
import csv
import os

HERE = os.path.dirname(os.path.abspath(__file__))
KPA_PER_PSI = 6.894757293168361


def rows(name):
    with open(os.path.join(HERE, name)) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.reader(lines))


def write(name, text, bom=False):
    with open(os.path.join(HERE, "variants", name), "w", newline="") as f:
        if bom:
            f.write("\ufeff")
        f.write(text)


base = rows("t307_base_example.csv")[1:]

# 1. UTF-8 BOM, a metadata block, spelled-out column names with units in parentheses, psi.
out = ["Laboratory: synthetic (ratchet data/lab/make_variants.py)",
       "Specimen: B-12, crushed stone base",
       "Test standard: AASHTO T 307",
       "",
       "Seq No,Cycle Number,Confining Pressure (psi),Cyclic Stress (psi),Resilient Strain,Permanent Strain"]
for s, c, s3, sd, er, ep in base:
    out.append("%s,%s,%.6f,%.6f,%s,%s" % (s, c, float(s3) / KPA_PER_PSI, float(sd) / KPA_PER_PSI, er, ep))
write("bom_metadata_psi.csv", "\r\n".join(out) + "\r\n", bom=True)

# 2. A European machine: ';' separators, decimal commas, kPa in brackets.
out = ["Pruefung;T 307", "sequence;cycle;sigma3 [kPa];sigma_d [kPa];eps_r;eps_p"]
for s, c, s3, sd, er, ep in base:
    out.append(";".join([s, c, s3.replace(".", ","), sd.replace(".", ","),
                         er.replace(".", ","), ep.replace(".", ",")]))
write("semicolon_decimal_comma.csv", "\n".join(out) + "\n")

# 3. A raw time series with two LVDTs on a 152.4 mm gauge length, reading 4 % above and below
#    the specimen's strain (8 % apart: averaged, not flagged).
ts = rows("t307_timeseries_example.csv")[1:]
out = ["time,confining_pressure [kPa],axial_stress [kPa],deformation_1 [mm],deformation_2 [mm],length [mm]"]
for t, conf, q, eps in ts:
    e = float(eps)
    out.append("%s,%s,%s,%.9e,%.9e,152.4" % (t, conf, q, 1.04 * e * 152.4, 0.96 * e * 152.4))
write("two_lvdt_timeseries.csv", "\n".join(out) + "\n")

# 4. A per-sequence summary (one row per sequence, M_R the mean of sigma_d / eps_r over the last
#    5 cycles, as AASHTO T 307 reduces it), in the spelled-out column style of database exports.
by_seq = {}
for s, c, s3, sd, er, ep in base:
    by_seq.setdefault(int(s), []).append((float(s3), float(sd), float(er)))
out = ["Sequence No,Confining Pressure (kPa),Cyclic Stress (kPa),Resilient Modulus (kPa),"
       "MR Std (kPa),Number of Cycles"]
for s in sorted(by_seq):
    rows = by_seq[s]
    last = rows[-5:]
    mr = [sd / er for _, sd, er in last]
    mean = sum(mr) / len(mr)
    std = (sum((x - mean) ** 2 for x in mr) / (len(mr) - 1)) ** 0.5
    out.append("%d,%r,%r,%r,%r,%d" % (s, sum(r[0] for r in last) / 5, sum(r[1] for r in last) / 5,
                                      mean, std, len(rows)))
write("per_sequence_summary.csv", "\n".join(out) + "\n")
