#!/usr/bin/env python3
"""The tables of docs/validation.md, "Tangential law": both laws over the Delta sigma ladder.

Reads the sweeps' index.csv files (one row per run: Delta sigma, seed, M_R, zeta, strain rate
with its standard error, regime, solid fraction at the start of cycling) of each law and prints
two Markdown tables: one row per (Delta sigma, seed), and one per Delta sigma (means over the
seeds, the rate ratio path-independent / Cundall-Strack). Run from the repository's top:

  python3 docs/validation/tangential_law_table.py \
      --cundall-strack docs/reproduction/study/fig9b_index.csv \
      --path-independent docs/runs/tl_pi_low/index.csv docs/runs/tl_pi_high/index.csv

A rate is "measured" when it is more than two standard errors from zero (a negative one: the
axial strain falls cycle by cycle); otherwise the table gives its upper bound (rate + 2 standard
errors) and the ratio is an upper bound too. The error of a mean over the seeds is that of the
runs' own errors, not the seeds' spread.
"""
import argparse
import csv
import math
import sys

DSIGMA = "loading.stages[1].dsigma"


def read(paths):
    runs = {}
    for p in paths:
        with open(p, newline="") as f:
            for row in csv.DictReader(f):
                if row["status"] != "done":
                    sys.exit(f"{p}: {row['id']}: status {row['status']}, not done")
                key = (float(row[DSIGMA]), int(row["seed"]))
                if key in runs:
                    sys.exit(f"{p}: {row['id']}: a second run at dsigma {key[0]}, seed {key[1]}")
                runs[key] = {k: row[k] for k in row}
    return runs


def num(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else math.nan


def measured(rate, se):
    return abs(rate) > 2 * se


def rate_text(rate, se):
    if measured(rate, se):
        return f"{rate:.3g} ± {se:.2g}"  # negative: the axial strain falls cycle by cycle
    return f"< {rate + 2 * se:.2g} ({rate:.2g} ± {se:.2g})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cundall-strack", nargs="+", required=True, metavar="INDEX_CSV")
    ap.add_argument("--path-independent", nargs="+", required=True, metavar="INDEX_CSV")
    a = ap.parse_args()
    cs, pi = read(a.cundall_strack), read(a.path_independent)
    keys = sorted(set(cs) & set(pi))
    missing = sorted(set(cs) ^ set(pi))
    if missing:
        print(f"(runs of one law only, left out: {missing})\n")

    print("| Δσ | seed | rate C-S [1/cycle] | rate P-I [1/cycle] | regime C-S / P-I "
          "| M_R [P0] C-S / P-I | ζ C-S / P-I | Φ start C-S / P-I |")
    print("|---|---|---|---|---|---|---|---|")
    for k in keys:
        c, p = cs[k], pi[k]
        print(f"| {k[0]:g} | {k[1]} "
              f"| {rate_text(num(c, 'strain_rate'), num(c, 'strain_rate_stderr'))} "
              f"| {rate_text(num(p, 'strain_rate'), num(p, 'strain_rate_stderr'))} "
              f"| {c['regime']} / {p['regime']} "
              f"| {num(c, 'M_R'):.2f} / {num(p, 'M_R'):.2f} "
              f"| {num(c, 'zeta'):.3f} / {num(p, 'zeta'):.3f} "
              f"| {num(c, 'solid_fraction_start'):.4f} / {num(p, 'solid_fraction_start'):.4f} |")

    print()
    print("| Δσ | runs | mean rate C-S | mean rate P-I | ratio P-I / C-S "
          "| mean M_R C-S [P0] | mean M_R P-I [P0] | M_R P-I / C-S | mean ζ C-S / P-I |")
    print("|---|---|---|---|---|---|---|---|---|")
    for ds in sorted({k[0] for k in keys}):
        ks = [k for k in keys if k[0] == ds]
        n = len(ks)

        def mean(runs, key):
            return sum(num(runs[k], key) for k in ks) / n

        def mean_se(runs):  # standard error of the mean of the runs' rates (their own errors)
            return math.sqrt(sum(num(runs[k], "strain_rate_stderr") ** 2 for k in ks)) / n

        rc, rp = mean(cs, "strain_rate"), mean(pi, "strain_rate")
        sc, sp = mean_se(cs), mean_se(pi)
        ratio = f"{rp / rc:.3g}" if measured(rp, sp) else f"< {(rp + 2 * sp) / rc:.2g}"
        mc, mp = mean(cs, "M_R"), mean(pi, "M_R")
        print(f"| {ds:g} | {n} | {rate_text(rc, sc)} | {rate_text(rp, sp)} | {ratio} "
              f"| {mc:.2f} | {mp:.2f} | {mp / mc:.3f} "
              f"| {mean(cs, 'zeta'):.3f} / {mean(pi, 'zeta'):.3f} |")


if __name__ == "__main__":
    main()
