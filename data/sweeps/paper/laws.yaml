# The laws of García-Rojo, Alonso-Marroquín & Herrmann, Phys. Rev. E 72, 041302 (2005) that
# `ratchet study paper` reproduces, each fitted with the product's own code (`ratchet calibrate
# --model run-law`: result = C factor^exponent in log space, app/calibrate/run_laws.h) over the runs of
# one sweep of this folder. `paper` is the paper's value, `band` the half-width of the goal
# (issue 15: "within the paper's bands"); `figure` names the PNG. A law's verdict is `within`
# when |value - paper| <= band and the standard error is at most `max_stderr`, `outside` when
# the difference exceeds the band by more than 2 standard errors with the standard error at
# most `max_stderr`, and `unresolved` otherwise (docs/reproduction.md). Optional per law:
# `kind` (power: the exponent, default; mean: the mean of the result over the runs in the factor
# range; bu_gt_bl: the fraction of ratcheting runs with B_U > B_L), `factor_min`/`factor_max`,
# `regimes` (the regimes whose strain rate counts; default ratcheting only), `pool_trend`
# (default true: undetermined runs count when the group trend test shows the runs' rate steady,
# docs/calibration.md), `shakedown_rate` (the runs' regimes re-derived from their summaries with
# this analysis.shakedown_rate [1/cycle], `ratchet calibrate --shakedown-rate`) and `compare:
# magnitude` (the verdict compares |value|).
#
# shakedown_rate: 0 on the paper's rate laws. The paper's shakedown is "no further accumulation
# of permanent strain" (Sec. VIII) and its ratcheting "a small but persistent accumulation" at a
# constant rate (Sec. I), whatever its size; the lab's default threshold (2.25e-8 per cycle,
# Werkmeister's range-A bound) is an engineering criterion that would cut the bottom of the
# ladders (the Fig. 9(b) runs at dsigma = 0.05 ratchet at 1.3e-9 and 2.3e-9 per cycle, 20 and 17
# standard errors above zero). Decided at 3 of the 10 fig9b runs, before any rate law was
# fitted (docs/reproduction.md).
max_stderr: 0.1
laws:
  - name: rate ~ t0^g             # not a paper law: the rate must not depend on t0 (converged)
    figure: t0
    sweep: rate_t0.yaml
    result: strain_rate
    factor: t0
    factor_min: 3000            # converged from 3e3 t_s on (pilot); 1e3 is shown, not fitted
    regimes: [ratcheting, decaying, undetermined]
    paper: 0
    band: 0.1
  - name: A_H ~ dsigma^a          # Fig. 7: "the power law y ~ x^3"; Sec. V derives a = 3
    figure: "7"
    sweep: fig7.yaml
    result: A_H
    factor: dsigma
    paper: 3
    band: 0.3
  - name: rate ~ dsigma^a         # Fig. 9(b): y ~ x^3 (polygons: 2.8 +- 0.1)
    figure: 9b
    sweep: fig9b.yaml
    result: strain_rate
    factor: dsigma
    paper: 3
    band: 0.3
    shakedown_rate: 0
  - name: rate ~ (P0/kn)^b        # Fig. 9(a), Eq. 21: linear
    figure: 9a
    sweep: fig9a.yaml
    result: strain_rate
    factor: P0_over_kn
    paper: 1
    band: 0.15
    shakedown_rate: 0
  - name: rate ~ (P0/kn)^b, kn varied  # Fig. 9(a) open circles: k_n varied at a fixed P0
    figure: 9a-kn
    sweep: fig9a_kn.yaml
    result: strain_rate
    factor: P0_over_kn
    paper: 1
    band: 0.15
    shakedown_rate: 0
  - name: rate ~ mu^c             # Fig. 10, Eq. 22: -2.0 +- 0.05, above the onset mu = 0.05
    figure: "10"
    sweep: fig10.yaml
    result: strain_rate
    factor: mu
    factor_min: 0.05
    paper: -2
    band: 0.2
    shakedown_rate: 0
  - name: rate ~ (kt/kn)^d        # Fig. 11, Eq. 23
    figure: "11"
    sweep: fig11.yaml
    result: strain_rate
    factor: kt_over_kn
    paper: -0.3
    band: 0.1
    shakedown_rate: 0
  - name: M_R ~ theta^n (k-theta) # Fig. 12, Eq. 24: n = 0.34 +- 0.02. At fixed k_n and
    figure: "12"                  # Delta sigma, theta = (2 + Delta sigma) P0 is proportional
    sweep: fig12.yaml             # to P0/k_n, so n is the exponent of M_R [kPa] in P0/k_n.
    result: M_R_kPa
    factor: P0_over_kn
    paper: 0.34
    band: 0.05
  - name: zeta ~ (P0/kn)^e        # Fig. 12 bottom: zeta flat near 0.35 (exponent 0)
    figure: "12"
    sweep: fig12.yaml
    result: zeta
    factor: P0_over_kn
    paper: 0
    band: 0.1
  - name: M_R ~ (kt/kn)^f         # Fig. 15: "M_R ~ (k_n/k_t)^0.28", exponent 0.28 +- 0.03, for
    figure: "15"                  # k_t/k_n < 0.1. The sign is in doubt: the text goes on "closer
    sweep: fig15.yaml             # to unity, M_R remains approximately constant or even
    result: M_R                   # decreases", i.e. it grew before (docs/reproduction.md), so
    factor: kt_over_kn            # the magnitude is compared (issue 15: "0.28 +- 0.05 in
    factor_max: 0.1               # magnitude").
    compare: magnitude
    paper: 0.28
    band: 0.05
  - name: zeta at small dsigma    # Fig. 13: zeta ~ 0.35 (fit 0.336 at dsigma -> 0) for dsigma <= 0.1
    figure: "13"
    sweep: fig13.yaml
    kind: mean
    result: zeta
    factor: dsigma
    factor_max: 0.1
    paper: 0.35
    band: 0.05
  - name: B_U > B_L in ratcheting # Sec. V: "In the ratcheting regime, the factors fulfill B_U > B_L"
    figure: "8"
    sweep: all
    kind: bu_gt_bl
    paper: 1
    band: 0
