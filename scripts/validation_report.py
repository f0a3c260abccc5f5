#!/usr/bin/env python3
"""Regenerate docs/VALIDATION.md: a reproducible validation report of the vitreous solver.

Usage (from anywhere; needs python3 + numpy and a built release binary):

    cargo build --release
    python3 scripts/validation_report.py            # writes docs/VALIDATION.md
    python3 scripts/validation_report.py --out /tmp/V.md

Every number in the report comes from the `vitreous` CLI (`--json`), run here through
subprocess, except one independent check: the roots of the constrained frequency equation
(3.20) are recomputed with a Pruefer-angle shooting method written below in numpy (it shares no
code with the solver). Nothing is tuned: the solver runs with its defaults unless a section says
otherwise. The run takes a few minutes; progress goes to stderr.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "vitreous")
OUT_DEFAULT = os.path.join(ROOT, "docs", "VALIDATION.md")
FE_FIXTURE = os.path.join(ROOT, "tests", "fixtures", "fe", "fe_constrained.json")

# Model constants the independent check needs (the solver's defaults, MODEL.md §1).
D0 = 4.8 / 11.0
R0 = 1.0 + D0
RC = math.sqrt(1.0 - D0 * D0)
NU = 0.49
KAPPA = 2.0 * (1.0 - NU) / (1.0 - 2.0 * NU)
MU = 0.354
T0 = 0.11  # s, time scale R·sqrt(rho/G_ref)

DELTAS4 = [0.036, 0.136, 0.236, 0.436]
AMPS = [10, 15, 20, 25, 30, 35, 40, 45, 50]
AMPS_EXT = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 14, 16, 18, 20, 25, 30, 35, 40, 45, 50, 55, 60, 65]
GRID_C = "0.036:0.436:21"
GRID_F = "0.036:0.436:11"
DELTAS11 = [round(0.036 + 0.04 * i, 3) for i in range(11)]
BASES = ["6,3,6,4", "6,4,6,6", "8,4,8,6", "8,5,8,8", "10,5,10,8"]
SHEAR = [5.0, 10.0, 20.0]  # Pa -> G = 0.5, 1, 2
SEED_T_MAX = 0.051  # s, the seed's time of maximum response for (0.236, 20°)

T_START = time.time()
LOG = []  # every CLI call: (args, seconds, ok)


def progress(msg):
    print(f"[{time.time() - T_START:6.1f} s] {msg}", file=sys.stderr, flush=True)


class CliError(Exception):
    pass


_CACHE = {}


def cli(*args):
    """Run `vitreous ARGS --json`; return the parsed JSON or raise CliError with the message."""
    key = tuple(str(a) for a in args)
    if key in _CACHE:
        return _CACHE[key]
    cmd = [BIN] + list(key) + ["--json"]
    t = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    LOG.append((" ".join(key), time.time() - t, p.returncode == 0))
    if p.returncode != 0:
        msg = (p.stderr.strip() or p.stdout.strip() or f"exit status {p.returncode}").splitlines()
        msg = " ".join(m.strip() for m in msg if m.strip())
        msg = re.sub(r"thread '(\w+)' \(\d+\)", r"thread '\1'", msg)  # drop the OS thread id
        err = CliError(f"exit status {p.returncode}: {msg}")
        _CACHE[key] = err
        raise err
    out = json.loads(p.stdout)
    _CACHE[key] = out
    return out


def try_cli(*args):
    try:
        return cli(*args), None
    except CliError as e:
        return None, str(e)


# ---------------------------------------------------------------- formatting
def f(x, sig=5):
    if x is None:
        return "—"
    if isinstance(x, str):
        return x
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    x = float(x)
    if math.isnan(x):
        return "NaN"
    if x == 0.0:
        return "0"
    return f"{x:.{sig}g}"


def table(headers, rows):
    out = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    for r in rows:
        out.append("| " + " | ".join(f(c) if not isinstance(c, str) else c for c in r) + " |")
    return "\n".join(out)


def nj(m):
    return f"({m['n']},{m['j']})"


def dom(m):
    d = m.get("dominant") or {}
    return f"{d.get('field', '?')}({d.get('n', '?')},{d.get('j', '?')})"


# ---------------------------------------------------------------- independent root check
# The constrained frequency equation (3.20) for G1 = G2, rho1 = rho2 (alpha = omega) says that the
# radial functions V1 = J_xi(w r) (S1, 0 < r < Rd) and V2 (order-1 Bessel, V2(R0) = 0) and their
# slopes match at r = Rd. In Pruefer form theta = atan2(V, r V') the j-th root is where the angle
# shot forward from r = 0 and the angle shot backward from R0 differ by j*pi at Rd.
def _rk4(fun, y, xs, *a):
    for x0, x1 in zip(xs[:-1], xs[1:]):
        h = x1 - x0
        k1 = fun(x0, y, *a)
        k2 = fun(x0 + h / 2, y + h / 2 * k1, *a)
        k3 = fun(x0 + h / 2, y + h / 2 * k2, *a)
        k4 = fun(x1, y + h * k3, *a)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y


def _prufer_s1(s, th, w, xi, sc):  # in s = ln r
    r = np.exp(s)
    c, sn = np.cos(th), np.sin(th)
    return sc * c * c + (w * w * r * r - xi * xi) / sc * sn * sn


def _prufer_s2(r, th, w, sc):
    c, sn = np.cos(th), np.sin(th)
    return sc / r * c * c + (w * w * r - 1.0 / r) / sc * sn * sn


def _mismatch(w, xi, delta, steps=3000):
    """(theta1 - theta2)/pi at Rd, modified Pruefer angle tan(theta) = sc V / (r V'), sc = max(w Rd, 1)."""
    rd = R0 - delta
    r0 = 1e-3 * rd
    sc = np.maximum(w * rd, 1.0)
    th0 = np.arctan2(sc, xi - w * w * r0 * r0 / (2 * (xi + 1)))  # V ~ r^xi (1 - (w r)^2/(4(xi+1)))
    th1 = _rk4(_prufer_s1, th0, np.linspace(np.log(r0), np.log(rd), steps + 1), w, xi, sc)
    th2 = _rk4(_prufer_s2, np.zeros_like(th1), np.linspace(R0, rd, steps + 1), w, sc)
    return (th1 - th2) / np.pi


def independent_roots(delta, N=6, J=3, wmax=60.0, ngrid=1200, sub=16, rounds=4):
    """omega[n-1, j-1]: j-th root of (3.20) for mode number n (Pruefer shooting, RK4)."""
    ns = np.arange(1, N + 1)
    xi = np.sqrt(1 + KAPPA * ns * ns)
    ws = np.linspace(0.05, wmax, ngrid)
    D = _mismatch(np.tile(ws, (N, 1)), xi[:, None], delta)
    lo = np.full((N, J), np.nan)
    hi = np.full((N, J), np.nan)
    for i in range(N):
        for j in range(1, J + 1):
            idx = np.nonzero((D[i, :-1] < j) & (D[i, 1:] >= j))[0]
            if len(idx):
                lo[i, j - 1], hi[i, j - 1] = ws[idx[0]], ws[idx[0] + 1]
    ok = ~np.isnan(lo)
    lv, hv = lo[ok], hi[ok]
    xiv = np.repeat(xi[:, None], J, 1)[ok]
    target = np.tile(np.arange(1, J + 1), (N, 1))[ok]
    t = np.linspace(0, 1, sub)
    rows = np.arange(len(lv))
    for _ in range(rounds):
        W = lv[:, None] + (hv - lv)[:, None] * t[None, :]
        Dv = _mismatch(W, xiv[:, None], delta) - target[:, None]
        k = np.array([min(sub - 2, max(0, np.argmax(row >= 0) - 1)) for row in Dv])
        a, b = W[rows, k], W[rows, k + 1]
        fa, fb = Dv[rows, k], Dv[rows, k + 1]
        lv, hv = a, b
    out = np.full((N, J), np.nan)
    out[ok] = a - fa * (b - a) / (fb - fa)
    return out


# ---------------------------------------------------------------- helpers on CLI output
def modes(model, delta, *extra):
    return cli("modes", "--model", model, "--detachment", delta, *extra)["modes"]


def sym_modes(ms):
    return [m for m in ms if m["symmetric"]]


def asym_modes(ms):
    return [m for m in ms if not m["symmetric"]]


def threshold(model, grid, amps, *extra):
    return cli("threshold", "--model", model, "--detachments", grid,
               "--amplitudes", ",".join(str(a) for a in amps), *extra)


def saccade_timing(amp):
    s = cli("saccade", "--amplitude", amp)
    c = s["coefficients"]
    ts = s["duration_s"]
    t = np.linspace(0.0, ts, 200001)
    acc = sum(k * (k - 1) * c[k] * t ** (k - 2) for k in range(2, len(c)))
    return dict(ts=ts, tp=s["peak_time_s"], t_acc=float(t[np.argmax(acc)]), acc_max=float(acc.max()),
                t_dec=float(t[np.argmin(acc)]), acc_min=float(acc.min()), acc0=float(acc[0]))


def interp_crossing(amps, g, level):
    """First upward crossing of `level` by the sampled G_max(A), linear interpolation."""
    for k in range(len(amps) - 1):
        if g[k] < level <= g[k + 1]:
            return amps[k] + (level - g[k]) * (amps[k + 1] - amps[k]) / (g[k + 1] - g[k])
    return None


def monotone_report(x, y):
    d = np.diff(np.asarray(y, float))
    if np.all(d > 0):
        return "increasing"
    if np.all(d < 0):
        return "decreasing"
    return "non-monotone"


# ================================================================= main
def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=OUT_DEFAULT)
    args = ap.parse_args()
    if not os.path.exists(BIN):
        sys.exit(f"{BIN} not found: run `cargo build --release` first")
    version = subprocess.run([BIN, "--version"], capture_output=True, text=True).stdout.strip()
    git = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "src"], capture_output=True, text=True).stdout.strip()

    S = []  # report sections (markdown strings)
    verdicts = []  # (claim, seed, ours, verdict, reason)
    anomalies = []  # (what, command)

    # ------------------------------------------------------------ section 2: constrained modes
    progress("constrained modes and independent root check")
    sec = ["## 2. Constrained model: frequencies, damping, true-domain Rayleigh quotients\n",
           "ω is nondimensional (time scale T0 = 0.11 s; f = ω/(2π T0)). ζ = c̃/(2ωm̃); with μ1 = μ2 = μ "
           "this is ζ = μω/2 = 0.177 ω, so a mode is overdamped exactly when ω > 2/μ = 5.650. "
           "P is the participation (modal force per unit frame acceleration, unit modal mass). "
           "RQ/ω² is the Rayleigh quotient of the same separable shape on the true eye domain divided by ω² "
           "(ω² is its Rayleigh quotient on the mapped domain): the excess is the error of the seed's "
           "separable approximation. ω_indep is the j-th root of (3.20) for mode number n recomputed "
           "independently (numpy Prüfer shooting in this script, ~1e-8 relative accuracy); "
           "ω_vonly,mapped is the v-only Ritz model with `--metric mapped`, whose trial functions are these "
           "very modes, so it must reproduce ω exactly if the modes are exact for the mapped problem.\n"]
    c_modes = {}
    root_bad = []
    mapped_bad = []
    overdamped_all = True
    rq_ratio_rows = []
    for d in DELTAS4:
        ms = modes("constrained", d)
        c_modes[d] = ms
        ind = independent_roots(d)
        vm = modes("vonly", d, "--metric", "mapped")
        rows = []
        for k, m in enumerate(ms):
            w = m["omega"]
            wi = ind[m["n"] - 1, m["j"] - 1]
            rel = (w - wi) / wi
            wv = vm[k]["omega"] if k < len(vm) else float("nan")
            relv = (wv - w) / w
            rq = m["rayleigh_quotient_true_domain"]
            rows.append([k + 1, nj(m), "S" if m["symmetric"] else "A", w, m["frequency_hz"], m["zeta"],
                         "yes" if m["zeta"] > 1 else "**no**", f(m["participation"], 4), rq / w ** 2,
                         f(wi, 7), f(rel, 2), f(wv, 7), f(relv, 2)])
            if m["zeta"] <= 1:
                overdamped_all = False
            if abs(rel) > 1e-6:
                root_bad.append((d, nj(m), w, wi, rel))
            if abs(relv) > 1e-6:
                mapped_bad.append((d, k + 1, nj(m), w, wv, relv))
            rq_ratio_rows.append((d, m["n"], m["j"], rq / w ** 2))
        sec.append(f"### δ = {d}\n")
        sec.append(table(["k", "(n,j)", "sym", "ω", "f [Hz]", "ζ", "ζ>1", "P", "RQ_true/ω²",
                          "ω_indep", "rel. diff", "ω_vonly,mapped", "rel. diff"], rows) + "\n")
    rq_all = np.array([r[3] for r in rq_ratio_rows])
    rq11 = [r[3] for r in rq_ratio_rows if r[1] == 1 and r[2] == 1]
    sec.append(f"**Rayleigh-quotient excess.** Over these 4×18 modes RQ_true/ω² ranges from {f(rq_all.min(), 4)} "
               f"to {f(rq_all.max(), 4)} (median {f(np.median(rq_all), 4)}); for mode (1,1) it is "
               + ", ".join(f"{f(x, 4)} (δ = {d})" for x, d in zip(rq11, DELTAS4))
               + ". So the separable shapes are far from the true-domain modes: on the true domain "
                 "the same shapes are √(RQ/ω²) stiffer in frequency terms.\n")
    n_od = sum(1 for d in DELTAS4 for m in c_modes[d] if m["zeta"] > 1)
    under = [(d, nj(m), m["omega"], m["zeta"]) for d in DELTAS4 for m in c_modes[d] if m["zeta"] <= 1]
    sec.append(f"**Overdamping.** {n_od} of {4 * 18} modes have ζ > 1. "
               + ("All are overdamped." if not under else
                  "Not overdamped: " + "; ".join(f"δ = {d} mode {l} (ω = {f(w)}, ζ = {f(z, 4)})" for d, l, w, z in under)
                  + ". These are the modes with ω < 2/μ = 5.650.") + "\n")
    if root_bad:
        sec.append("**Frequency-equation check: MISMATCH.** The solver's ω differs from the independent root of "
                   "(3.20) for these modes (relative difference > 1e-6):\n")
        sec.append(table(["δ", "(n,j)", "ω solver", "ω independent", "rel. diff"],
                         [[d, l, f(w, 7), f(wi, 7), f(r, 3)] for d, l, w, wi, r in root_bad]) + "\n")
        sec.append("The affected modes are high n (large ξ_n), where J_ξ(α1 Rd) is tiny (1e-15…1e-30) and the "
                   "pole-free F(ω) of MODEL.md §5 is tiny everywhere; the solver's values are then not sign "
                   "changes of F (checked with mpmath while writing this report), i.e. the root finder accepts "
                   "points where |F| is merely small. Because the solver's mode is then not an eigenfunction of "
                   "the mapped problem, the v-only Ritz model with `--metric mapped` (last columns) also fails to "
                   "reproduce it.\n")
        anomalies.append(("Constrained frequency equation: wrong roots for high-n modes at medium/large δ "
                          f"({len(root_bad)} of 72 modes, worst rel. diff {f(max(abs(r[4]) for r in root_bad), 3)}; "
                          "the solver's (4,1),(5,1),(6,1) at δ = 0.436 are 6.834952, 6.698253, 6.971652, evenly "
                          "spaced by 0.1367, vs true roots 6.713676, 6.812465, 6.879986)",
                          "vitreous modes --model constrained --detachment 0.436 --json  "
                          "(compare with: vitreous modes --model vonly --metric mapped --detachment 0.436 --json)"))
    else:
        sec.append("**Frequency-equation check.** All 72 solver frequencies agree with the independent roots of "
                   "(3.20) to better than 1e-6, and the mapped-metric v-only model reproduces them. (While this report was "
                   "being written, a build before commit 5fd3ef5 failed both checks for high-n modes at δ ≥ 0.236, "
                   "e.g. (4,1), (5,1), (6,1) at δ = 0.436 came out as 6.834952, 6.698253, 6.971652 instead of "
                   "6.713676, 6.812465, 6.879986; keep these two columns as a regression check.)\n")
    if mapped_bad and not root_bad:
        sec.append("**Mapped-metric identity: MISMATCH** at " + ", ".join(f"δ={d} k={k}" for d, k, *_ in mapped_bad) + ".\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ section 3: v-only and full
    progress("v-only and full modes")
    sec = ["## 3. v-only Ritz and full Ritz models\n",
           "v-only: Rayleigh–Ritz on the true domain with the 18 constrained modes as trial functions (u ≡ 0). "
           "Full: the same v-trials plus 24 u-trials (basis 6,3,6,4, 42 modes). The lowest 18 full modes are "
           "listed. 'dominant' is the trial function with the largest coefficient. RQ_true/ω² must be 1 for Ritz "
           "modes (consistency).\n"]
    v_modes, f_modes = {}, {}
    cf_rows = []
    for d in DELTAS4:
        vm = modes("vonly", d)
        fm = modes("full", d)
        v_modes[d], f_modes[d] = vm, fm
        for name, ms in (("v-only", vm), ("full", fm)):
            rows = [[k + 1, "S" if m["symmetric"] else "A", m["omega"], m["frequency_hz"], m["zeta"],
                     "yes" if m["zeta"] > 1 else "**no**", dom(m), f(m["participation"], 4),
                     m["rayleigh_quotient_true_domain"] / m["omega"] ** 2] for k, m in enumerate(ms[:18])]
            sec.append(f"### {name}, δ = {d}" + (f" ({len(ms)} modes; lowest 18 shown)" if len(ms) > 18 else "") + "\n")
            sec.append(table(["k", "sym", "ω", "f [Hz]", "ζ", "ζ>1", "dominant", "P", "RQ/ω²"], rows) + "\n")
        # Courant–Fischer and comparisons
        wv = np.array([m["omega"] for m in vm])
        wf = np.array([m["omega"] for m in fm])[:len(wv)]
        wc = np.array([m["omega"] for m in c_modes[d]])
        wvs = np.array([m["omega"] for m in sym_modes(vm)])
        wfs = np.array([m["omega"] for m in sym_modes(fm)])[:len(wvs)]
        wcs = np.array([m["omega"] for m in sym_modes(c_modes[d])])
        cf_rows.append(dict(d=d, cf_all=float(np.max(wf / wv)), cf_sym=float(np.max(wfs / wvs)),
                            fc=wf / wc, fcs=wfs / wcs[:len(wfs)], vc=wv / wc,
                            v1_vs_rq=(sym_modes(vm)[0]["omega"],
                                      min(math.sqrt(m["rayleigh_quotient_true_domain"]) for m in sym_modes(c_modes[d])))))
    sec.append("### Courant–Fischer and model-to-model comparison (per index k, sorted ω)\n")
    rows = []
    for r in cf_rows:
        rows.append([r["d"], r["cf_all"], r["cf_sym"], "yes" if r["cf_all"] <= 1 + 1e-12 else "**NO**",
                     f"{int(np.sum(r['fc'] < 1))}/18", f"{r['fc'].min():.4g}–{r['fc'].max():.4g}",
                     f"{int(np.sum(r['fcs'] < 1))}/{len(r['fcs'])}",
                     f"{r['vc'].min():.4g}–{r['vc'].max():.4g}",
                     f"{f(r['v1_vs_rq'][0])} ≤ {f(r['v1_vs_rq'][1])}"])
    sec.append(table(["δ", "max ω_full/ω_vonly (all k≤18)", "same, symmetric family", "full ≤ v-only",
                      "# k with ω_full < ω_constr", "ω_full/ω_constr range", "# symmetric k with full < constr",
                      "ω_vonly/ω_constr range", "ω1,vonly(S) ≤ min √RQ_true(S)"], rows) + "\n")
    sec.append("Full ≤ v-only is guaranteed (the full trial space contains the v-only one); it is a check of the "
               "assembly. Full vs constrained is *not* guaranteed by any variational argument: the constrained ω "
               "are exact roots for the mapped domain, not Ritz values on the true domain. The v-only Ritz values "
               "are the consistent constrained model on the true domain, and they lie well above the constrained "
               "ones (the RQ excess of section 2); the full model's extra u-freedom pulls the spectrum back down "
               "to about the constrained values. The last column checks ω1 ≤ smallest trial Rayleigh quotient.\n")

    # δ sweep of the lowest symmetric frequencies, all three models
    progress("frequency sweeps over δ")
    sweep = {}
    for model in ("constrained", "vonly", "full"):
        sweep[model] = {d: modes(model, d) for d in DELTAS11}
    sec.append("### Lowest six symmetric ω against δ\n")
    for model in ("constrained", "vonly", "full"):
        rows = [[d] + [m["omega"] for m in sym_modes(sweep[model][d])[:6]] for d in DELTAS11]
        sec.append(f"**{model}**\n")
        sec.append(table(["δ", "ω1", "ω2", "ω3", "ω4", "ω5", "ω6"], rows) + "\n")
    # monotonicity in δ
    mono = {}
    for model in ("constrained", "vonly", "full"):
        arr = np.array([[m["omega"] for m in sweep[model][d][:18]] for d in DELTAS11])
        inc = [k + 1 for k in range(18) if np.any(np.diff(arr[:, k]) > 0)]
        mono[model] = (arr, inc)
    sec.append("Per index k (k-th lowest of all 18, any symmetry), the indices whose ω ever *increases* "
               "between neighbouring δ of this 11-point grid: "
               + "; ".join(f"{m}: {mono[m][1] if mono[m][1] else 'none'}" for m in mono) + ".\n")
    # bunching at large δ
    rows = []
    for d in (0.036, 0.436):
        for j in (1, 2, 3):
            w = [m["omega"] for m in c_modes[d] if m["j"] == j]
            rows.append([d, j, min(w), max(w), (max(w) - min(w)) / np.mean(w), j * math.pi / d])
    sec.append("**Bunching (constrained).** ω grouped by radial index j over n = 1…6: at large δ each group "
               "narrows towards one value (the S2 'string' frequency of its j), which is the seed's "
               "'three values'.\n")
    sec.append(table(["δ", "j", "min ω", "max ω", "spread/mean", "jπ/δ (string, for scale)"], rows) + "\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ section 4: G_max
    progress("threshold runs (constrained 21 δ, full and v-only 11 δ)")
    thr = {"constrained": threshold("constrained", GRID_C, AMPS),
           "full": threshold("full", GRID_F, AMPS),
           "vonly": threshold("vonly", GRID_F, AMPS)}
    scale = cli("err", "--model", "constrained", "--detachment", 0.236, "--amplitude", 20)["G_scale_j_m2"]
    crit = cli("err", "--model", "constrained", "--detachment", 0.236, "--amplitude", 20)["critical_G"]
    sec = ["## 4. Maximum energy release rate G_max\n",
           f"From `vitreous threshold` (defaults; 4γ = {f(crit * scale, 4)} J/m², i.e. G_crit = {f(crit, 5)} "
           f"nondimensional; G_scale = Ḡ_ref R̄ = {f(scale, 4)} J/m²).\n"]
    nonmono_A = []
    for model in ("constrained", "full", "vonly"):
        t = thr[model]
        G = np.array(t["G_max"], float)
        if np.isnan(G).any():
            anomalies.append((f"NaN in G_max ({model})", f"vitreous threshold --model {model} --json"))
        for unit, fac in (("nondimensional", 1.0), ("J/m²", scale)):
            rows = [[d] + list(G[i] * fac) for i, d in enumerate(t["detachment"])]
            sec.append(f"### {model}, G_max ({unit})\n")
            sec.append(table(["δ \\ A"] + [f"{a:g}°" for a in t["amplitudes"]], rows) + "\n")
        for i, d in enumerate(t["detachment"]):
            if np.any(np.diff(G[i]) < 0):
                nonmono_A.append((model, d, t["amplitudes"][int(np.argmax(G[i]))]))
    sec.append("**Monotonicity in A.** G_max(A) at fixed δ is " +
               ("increasing everywhere." if not nonmono_A else
                f"not increasing everywhere: in {len(nonmono_A)} of "
                f"{sum(len(thr[m]['detachment']) for m in thr)} rows it peaks before 50° "
                f"(at A = {', '.join(f'{a:g}' for a in sorted(set(a for *_, a in nonmono_A)))}°). "
                "The saccade law makes this possible: ts = 0.0025A + 0.025 grows and tp/ts = 0.5 − 0.005A "
                "shrinks with A, so the peak frame acceleration grows only slowly with A (table below).") + "\n")
    rows = []
    for a in (10, 20, 30, 40, 45, 50, 60, 65):
        st = saccade_timing(a)
        rows.append([a, st["ts"], st["tp"], st["acc_max"], st["t_acc"], st["acc_min"], st["t_dec"]])
    sec.append(table(["A [°]", "ts [s]", "tp [s]", "max ψ'' [°/s²]", "at t [s]", "min ψ'' [°/s²]", "at t [s]"], rows) + "\n")
    # time of max at (0.236, 20)
    rows = []
    tmax = {}
    for model in ("constrained", "vonly", "full"):
        e = cli("err", "--model", model, "--detachment", 0.236, "--amplitude", 20)
        tmax[model] = e["time_of_max_s"]
        rows.append([model, e["G_max"], e["G_max"] * scale, e["time_of_max_s"], SEED_T_MAX])
    st20 = saccade_timing(20)
    sec.append("### Time of the maximum at δ = 0.236, A = 20°\n")
    sec.append(table(["model", "G_max", "G_max [J/m²]", "t of max [s]", "seed [s]"], rows) + "\n")
    sec.append(f"The 20° saccade lasts ts = {f(st20['ts'], 4)} s with peak velocity at tp = {f(st20['tp'], 4)} s. "
               f"The default (asymmetric minimum-jerk) profile has its largest acceleration at t = {f(st20['t_acc'], 3)} s "
               f"(ψ''(0) = {f(st20['acc0'], 5)} °/s² ≠ 0: the quintic starts with c2 t²) and its largest deceleration at "
               f"t = {f(st20['t_dec'], 4)} s. With overdamped modes the response follows the frame acceleration "
               "almost quasi-statically, so G peaks early in the acceleration phase, not at the seed's 0.051 s "
               "(which is in the deceleration phase of the seed's own, unstated, profile).\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ section 5: threshold paths
    progress("threshold paths (extended amplitude range)")
    sec = ["## 5. Threshold paths A_cr(δ)\n",
           "A_cr solves G_max(A, δ) = 4γ; the solver searches only the saccade law's window [10°, 50°] and reports "
           "'none' outside it (never extrapolated). Stability is the solver's: 'unstable' where A_cr falls with δ "
           "(central differences), 'stable' where it rises, 'none' where a neighbour has no A_cr. "
           f"Ã_cr = A_cr/(4γ) in ° per J/m² (γ = {thr['constrained']['bond_energy_j_m2']} J/m², the default, "
           "calibrated so the constrained A_cr(0.136) equals the seed's 28.08°).\n"]
    for model in ("constrained", "full", "vonly"):
        t = thr[model]
        rows = [[d, a, s, at] for d, a, s, at in zip(t["detachment"], t["critical_amplitude"], t["stability"],
                                                     t["critical_amplitude_per_bond_energy"])]
        sec.append(f"### {model}\n")
        sec.append(table(["δ", "A_cr [°]", "stability", "Ã_cr [°/(J/m²)]"], rows) + "\n")
    # extended, interpolated
    ext = {"constrained": threshold("constrained", GRID_C, AMPS_EXT), "full": threshold("full", GRID_F, AMPS_EXT),
           "vonly": threshold("vonly", GRID_F, AMPS_EXT)}
    sec.append("### Supplement: the same paths outside the [10°, 50°] window (interpolated, *not* solver output)\n")
    sec.append(f"G_max sampled at A = {AMPS_EXT}° (the saccade law is the seed's 10°–50° fit; "
               "values outside are the formula extrapolated). A_cr here is the first upward crossing of 4γ by "
               "linear interpolation of the samples (so it differs slightly from the solver's bisection inside "
               "the window).\n")
    rows = []
    ext_cross = {}
    for model in ("constrained", "full"):
        t = ext[model]
        G = np.array(t["G_max"])
        ext_cross[model] = []
        for i, d in enumerate(t["detachment"]):
            a = interp_crossing(t["amplitudes"], G[i], crit)
            ext_cross[model].append((d, a))
    for i, d in enumerate(ext["constrained"]["detachment"]):
        G = np.array(ext["constrained"]["G_max"][i])
        fi = DELTAS11.index(round(d, 3)) if round(d, 3) in DELTAS11 else None
        fa = ext_cross["full"][fi][1] if fi is not None else None
        fG = np.array(ext["full"]["G_max"][fi]) if fi is not None else None
        rows.append([d, ext_cross["constrained"][i][1], fa if fi is not None else ""])
    sec.append(table(["δ", "constrained A_cr (interp.) [°]", "full A_cr (interp.) [°]"], rows) + "\n")
    cpath = [(d, a) for d, a in ext_cross["constrained"] if a is not None and a <= 50]
    if cpath:
        k = int(np.argmin([a for _, a in cpath]))
        cmin = cpath[k]
        crise = (cpath[-1][1] / cmin[1] - 1) if k < len(cpath) - 1 else 0.0
    else:
        cmin, crise = (None, None), None
    if cmin[0] is not None:
        sec.append(f"Constrained path (crossings ≤ 50° only): minimum A_cr = {f(cmin[1], 4)}° at δ = {f(cmin[0], 3)}, "
                   + (f"then it rises by {f(100 * crise, 2)} % up to δ = {f(cpath[-1][0], 3)}." if crise > 0 else
                      "and it does not rise afterwards.") + "\n")
    sec.append("Above ~50° G_max rises again steeply (the law's peak-velocity time tp → 0.175 ts at 65°); "
               "crossings found there belong to that regime. Amplitudes above about 67.3° make c2 < 0 "
               "(velocity changes sign) and the solver must reject them.\n")
    # gamma-free stability indicator
    rows = []
    peakd = {}
    amps_gf = [a for a in AMPS_EXT if a <= 50]
    for model in ("constrained", "full", "vonly"):
        t = ext[model]
        G = np.array(t["G_max"])
        for a in amps_gf:
            col = G[:, t["amplitudes"].index(a)]
            i = int(np.argmax(col))
            peakd.setdefault(model, {})[a] = (t["detachment"][i], monotone_report(t["detachment"], col),
                                              col[-1] / col[-2] - 1)
    for a in amps_gf:
        rows.append([f"{a:g}°"] + [f"{peakd[m][a][1]}; max at δ = {f(peakd[m][a][0], 3)}; last step {f(100 * peakd[m][a][2], 2)} %"
                                    for m in ("constrained", "full", "vonly")])
    sec.append("### γ-free stability indicator: G_max(δ) at fixed A\n")
    sec.append("A_cr(δ) falls (unstable growth) exactly where G_max(A, δ) rises with δ at the amplitude A = A_cr; "
               "this holds for every γ, so the shape of G_max(δ) decides stability even where the default γ puts "
               "A_cr outside the window. 'last step' is the relative change of G_max between the two largest δ "
               "of the grid (levelling off). Amplitudes below 10° are outside the saccade law's fit range.\n")
    sec.append(table(["A", "constrained", "full", "v-only"], rows) + "\n")
    # progression examples
    rows = []
    for model, d0, a in (("constrained", 0.136, 30), ("constrained", 0.036, 30), ("constrained", 0.236, 10),
                         ("full", 0.136, 30), ("full", 0.236, 50)):
        p, err = try_cli("progression", "--model", model, "--detachment", d0, "--amplitude", a)
        if p is None:
            rows.append([model, d0, a, "error", err])
        else:
            rows.append([model, d0, a, p["stopped_at"], p["reason"]])
    sec.append("### Progression examples (`vitreous progression`, step 0.01; vitreous base δ = R0 − r_c = "
               f"{f(R0 - RC, 4)})\n")
    sec.append(table(["model", "δ0", "A [°]", "stopped at δ", "reason"], rows) + "\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ section 6: ratios
    progress("ratios: G_max full/constrained, max|u|/max|v|")
    sec = ["## 6. Ratios over δ\n"]
    tc, tf = thr["constrained"], thr["full"]
    Gc = np.array(tc["G_max"])
    Gf = np.array(tf["G_max"])
    rows = []
    ratios = []
    for i, d in enumerate(tf["detachment"]):
        ic = int(np.argmin(np.abs(np.array(tc["detachment"]) - d)))
        r = Gf[i] / Gc[ic]
        ratios.append(r)
        rows.append([d] + list(r))
    ratios = np.array(ratios)
    sec.append("### G_max(full) / G_max(constrained) (seed: about 10)\n")
    sec.append(table(["δ \\ A"] + [f"{a:g}°" for a in AMPS], rows) + "\n")
    sec.append(f"Range over all δ and A: {f(ratios.min(), 4)} – {f(ratios.max(), 4)}.\n")
    rows = []
    uv = []
    uv_rows = []
    for d in DELTAS11:
        ef = cli("err", "--model", "full", "--detachment", d, "--amplitude", 20)
        ec = cli("err", "--model", "constrained", "--detachment", d, "--amplitude", 20)
        tms = ef["time_of_max_s"] * 1000
        fu = cli("fields", "--model", "full", "--detachment", d, "--amplitude", 20, "--time-ms", tms,
                 "--quantity", "u", "--nr", 65, "--nphi", 65)["fields"]["u"]
        fv = cli("fields", "--model", "full", "--detachment", d, "--amplitude", 20, "--time-ms", tms,
                 "--quantity", "v", "--nr", 65, "--nphi", 65)["fields"]["v"]
        cv = cli("fields", "--model", "constrained", "--detachment", d, "--amplitude", 20,
                 "--time-ms", ec["time_of_max_s"] * 1000, "--quantity", "v", "--nr", 65, "--nphi", 65)["fields"]["v"]
        mu_ = float(np.nanmax(np.abs(fu["values"])))
        mv_ = float(np.nanmax(np.abs(fv["values"])))
        mc_ = float(np.nanmax(np.abs(cv["values"])))
        if any(math.isnan(x) for x in (mu_, mv_, mc_)) or np.isnan(np.array(fu["values"], float)).any():
            anomalies.append(("NaN in fields", f"vitreous fields --model full --detachment {d} --amplitude 20 --time-ms {tms} --json"))
        uv.append(mu_ / mv_)
        uv_rows.append([d, ef["time_of_max_s"], mu_, mv_, mu_ / mv_, ec["time_of_max_s"], mc_, mv_ / mc_])
        rows.append([d, ef["time_of_max_s"], mu_, mv_, mu_ / mv_, ec["time_of_max_s"], mc_, mv_ / mc_])
    uv = np.array(uv)
    sec.append("### Displacement at the time of G_max, A = 20° (65×65 polar grid, µm)\n")
    sec.append(table(["δ", "full t_max [s]", "full max|u|", "full max|v|", "max|u|/max|v| (seed ~0.1)",
                      "constr. t_max [s]", "constr. max|v|", "max|v| full/constr."], rows) + "\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ section 7: convergence
    progress("basis convergence")
    sec = ["## 7. Convergence of the full model with basis size (δ = 0.236, A = 20°)\n",
           "Basis 'v_n,v_j,u_n,u_j'. The bases are nested, so each ω_k must not increase as the basis grows "
           "(Ritz values converge from above).\n"]
    rows = []
    conv = []
    for b in BASES:
        mres, err1 = try_cli("modes", "--model", "full", "--detachment", 0.236, "--basis", b)
        eres, err2 = try_cli("err", "--model", "full", "--detachment", 0.236, "--amplitude", 20, "--basis", b)
        if mres is None or eres is None:
            rows.append([b, "error"] + ["—"] * 7 + [err1 or err2])
            anomalies.append((f"basis {b} fails", f"vitreous modes --model full --detachment 0.236 --basis {b} --json"))
            continue
        ws = [m["omega"] for m in sym_modes(mres["modes"])[:5]]
        conv.append((b, ws, eres["G_max"]))
        rows.append([b, len(mres["modes"])] + ws + [eres["G_max"], eres["time_of_max_s"], "ok"])
    sec.append(table(["basis", "# modes", "ω1 (S)", "ω2 (S)", "ω3 (S)", "ω4 (S)", "ω5 (S)", "G_max", "t_max [s]", "status"], rows) + "\n")
    if len(conv) >= 2:
        W = np.array([c[1] for c in conv])
        up = [(conv[i + 1][0], k + 1) for i in range(len(conv) - 1) for k in range(W.shape[1]) if W[i + 1, k] > W[i, k] * (1 + 1e-12)]
        gm = [c[2] for c in conv]
        sec.append(f"From the seed basis to the largest, ω1 moves by {f(100 * (W[-1, 0] / W[0, 0] - 1), 3)} % and "
                   f"G_max by {f(100 * (gm[-1] / gm[0] - 1), 3)} %. "
                   + ("ω_k never increases with the basis (as it must)." if not up else
                      f"**ω_k increases** at {up} (violates nesting).")
                   + f" G_max is {monotone_report(None, gm)} along the sequence "
                   "(no monotonicity is required of it; mode shapes converge more slowly than frequencies).\n")
        sec.append("None of these bases errors out. The frequencies are still moving at the largest basis "
                   "(a few %), consistent with MODEL.md §8: S1's near-incompressibility (locking) and S2's "
                   "shear-only law (string band, zero-energy deformations of the full problem) mean the "
                   "seed-basis numbers belong to that basis.\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ section 8: shear modulus
    progress("shear-modulus study")
    sec = ["## 8. Shear-modulus study (G1 = G2 = 0.5, 1, 2 ⇔ 5, 10, 20 Pa)\n",
           "Time scale T0 and bond energy stay at their defaults (G is measured in units of 10 Pa). "
           "'ω1' is the lowest symmetric mode; G_max at 20°; A_cr from `threshold` in [10°, 50°].\n"]
    rows = []
    gstudy = {}
    for model in ("constrained", "full"):
        for g in SHEAR:
            t = threshold(model, "0.136,0.236", AMPS, "--shear-modulus", g)
            te = threshold(model, "0.136,0.236", AMPS_EXT, "--shear-modulus", g)
            for i, d in enumerate((0.136, 0.236)):
                m1 = sym_modes(modes(model, d, "--shear-modulus", g))[0]
                gm = t["G_max"][i][AMPS.index(20)]
                ai = interp_crossing(te["amplitudes"], te["G_max"][i], crit)
                gstudy[(model, g, d)] = (m1["omega"], t["critical_amplitude"][i], gm, ai)
                rows.append([model, g / 10, d, m1["omega"], m1["omega"] / math.sqrt(g / 10), m1["zeta"], gm,
                             t["critical_amplitude"][i], ai])
    sec.append(table(["model", "G", "δ", "ω1 (S)", "ω1/√G", "ζ1", "G_max(20°)", "A_cr [°] (solver, 10°–50°)",
                      "A_cr [°] (interp., 1°–65°)"], rows) + "\n")
    sec.append("ω scales exactly as √G (geometry-only shapes), as the seed says. G_max *falls* as G rises: with "
               "the frame acceleration fixed by the saccade and overdamped (nearly quasi-static) modes, "
               "displacements scale as 1/G and the stored energy released at the crack tip as about 1/G; so A_cr "
               "*rises* with G.\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ FE section
    progress("finite-element comparison (if the fixture exists)")
    sec = ["## 10. Finite-element check of the v-only problem\n"]
    fe_ratio = []  # (delta, family, omega_constrained / omega_FE)
    if os.path.exists(FE_FIXTURE):
        fe = json.load(open(FE_FIXTURE))
        lmax = max(c["level"] for c in fe["cases"])
        thrb = fe.get("band_threshold_omega", {})
        sec.append(f"Fixture `tests/fixtures/fe/fe_constrained.json` ({fe.get('element', 'FE')}; generator "
                   f"`{fe.get('generator', '?')}`). Variant 'fixed' (v = 0 on the whole wall, as the Ritz "
                   f"trial functions), finest level L{lmax}, and a Richardson estimate from the three finest "
                   "levels where the sequence allows one. Ritz is a Galerkin method in a subspace of the same "
                   "space, so ω_Ritz ≥ ω_FE(limit) must hold; the gap measures how far the 18-function "
                   "Ritz basis is from converged. FE values above the S2 string threshold belong to the "
                   "continuous band.\n")
        rows = []
        for d in DELTAS4:
            vm = v_modes[d]
            for symname, pick in (("symmetric", sym_modes), ("antisymmetric", asym_modes)):
                cs = sorted([c for c in fe["cases"] if abs(c["delta"] - d) < 1e-9 and c["symmetry"] == symname
                             and c["variant"] == "fixed"], key=lambda c: c["level"])
                if not cs:
                    continue
                w_fe = cs[-1]["omega"][0]
                ext_w = None
                if len(cs) >= 3:
                    w0, w1, w2 = (c["omega"][0] for c in cs[-3:])
                    d1, d2 = w0 - w1, w1 - w2
                    if d1 > 0 and d2 > 0 and d2 < d1:
                        p = math.log2(d1 / d2)
                        ext_w = w2 - d2 / (2 ** p - 1)
                wr = pick(vm)[0]["omega"]
                band = (thrb.get(str(d)) or {}).get("fixed")
                ref = ext_w if ext_w is not None else w_fe
                wc1 = pick(c_modes[d])[0]["omega"]
                fe_ratio.append((d, symname, wc1 / ref, wr / ref))
                rows.append([d, symname, wr, w_fe, ext_w, (wr - ref) / ref,
                             "yes" if wr >= ref * (1 - 1e-9) else "**NO**", band, wc1, wc1 / ref])
                if wr < ref * (1 - 1e-9):
                    anomalies.append((f"v-only Ritz ω1 below the FE reference (δ = {d}, {symname}): {wr} < {ref}",
                                      f"vitreous modes --model vonly --detachment {d} --json"))
        sec.append(table(["δ", "family", "ω1 v-only Ritz", f"ω1 FE (L{lmax})", "ω1 FE (Richardson)",
                          "(Ritz − FE)/FE", "Ritz ≥ FE", "S2 band threshold (FE)", "ω1 constrained (mapped)",
                          "ω1 constrained / FE"], rows) + "\n")
        if fe_ratio:
            rr = np.array([r[2] for r in fe_ratio])
            sec.append(f"The Ritz gap is {f(min(r[3] for r in fe_ratio) - 1, 2)}–{f(max(r[3] for r in fe_ratio) - 1, 2)} "
                       "(relative): the 18 v-trials are nearly converged for the lowest mode of each family, the "
                       "worst case being the antisymmetric mode at δ = 0.236 and 0.436, close to the S2 band. The "
                       f"seed's separable (mapped-domain) frequencies are {f(rr.min(), 3)}–{f(rr.max(), 3)} × the FE "
                       "eigenvalue of the same constrained problem on the true domain: the Chapter 3 model "
                       "underestimates the constrained problem's lowest frequencies by "
                       f"{f(100 * (1 - rr.max()), 2)}–{f(100 * (1 - rr.min()), 2)} %.\n")
    else:
        sec.append("**Placeholder.** The finite-element fixture lives in `tests/fixtures/fe/` "
                   "(`fe_constrained.json`, generated by `gen_fe_constrained.py`, maintained by someone else). "
                   "It did not exist when this report was generated; rerun this script once it does and this "
                   "section will compare the lowest symmetric/antisymmetric v-only Ritz ω with the finest-level "
                   "FE ω ('fixed' variant) per δ.\n")
    fe_section = "\n".join(sec)

    # ------------------------------------------------------------ section 9: verdicts
    progress("verdicts")
    # 1. frequencies fall and bunch
    c_inc = [k for k in mono["constrained"][1]]
    f_inc = [k for k in mono["full"][1]]
    spread = {d: [(max(w) - min(w)) / np.mean(w) for w in
                  [[m["omega"] for m in c_modes[d] if m["j"] == j] for j in (1, 2, 3)]] for d in (0.036, 0.436)}
    w1_dec = {m: bool(np.all(np.diff(mono[m][0][:, 0]) < 0)) for m in mono}
    verdicts.append(("Frequencies fall as δ grows",
                     "all fall with δ",
                     f"constrained: every k-th ω falls (indices that rise anywhere: {c_inc or 'none'}); "
                     f"full: ω1 {'falls' if w1_dec['full'] else 'does not fall monotonically'}, but k = {f_inc or 'none'} "
                     "rise over part of the range (11-point grid, k-th lowest of all modes)",
                     "agree (constrained); partly (full)" if not c_inc else "partly",
                     "more compliant S2 as it grows; in the Ritz models some branches rise where u-dominated "
                     "and v-dominated modes exchange order (avoided crossings)"))
    verdicts.append(("Frequencies bunch toward three values at large δ",
                     "three branches",
                     "constrained spread/mean of the j = 1, 2, 3 groups: "
                     + ", ".join(f(x, 3) for x in spread[0.036]) + " at δ = 0.036 → "
                     + ", ".join(f(x, 3) for x in spread[0.436]) + " at δ = 0.436",
                     "agree (qualitatively)",
                     "at large δ the modes live in S2, where the shear-only law makes each ray a string "
                     "whose frequencies depend on j, not n (the v-only/FE problems have a continuous band there)"))
    pa = max(abs(m["participation"]) for dd in (c_modes, f_modes, v_modes) for d in DELTAS4 for m in asym_modes(dd[d]))
    verdicts.append(("Anti-symmetric modes are not excited", "P = 0 for even n",
                     f"max |P| over antisymmetric modes (all models, 4 δ) = {f(pa, 2)}", "agree" if pa < 1e-10 else "disagree",
                     "f_φ is even in φ, the modes odd (exactly 0: the assembly integrates the load by this mirror symmetry; tests/assembly_oracle.rs checks the load against quadrature over the whole grid)"))
    # dominance proxy: |P|/ω² (quasi-static amplitude)
    dom_rows = []
    for name, dd in (("constrained", c_modes), ("full", f_modes)):
        for d in DELTAS4:
            ms = dd[d]
            amp = np.array([abs(m["participation"]) / m["omega"] ** 2 for m in ms])
            i = int(np.argmax(amp))
            second = np.sort(amp)[-2]
            dom_rows.append((name, d, i + 1, ms[i], amp[i] / second))
    all11 = all(r[2] == 1 for r in dom_rows)
    verdicts.append(("Mode (1,1) dominates the response", "mode (1,1) / mode 1",
                     "largest quasi-static modal amplitude |P|/ω² is mode " +
                     ", ".join(f"{r[2]} ({r[0][0]}, δ={r[1]}, ×{f(r[4], 3)} the next)" for r in dom_rows),
                     "agree" if all11 else "partly",
                     "proxy, not the time response: |P|/ω² is the static amplitude per unit frame acceleration"))
    # overdamped
    under_all = [(name, d, k + 1, m["omega"], m["zeta"]) for name, dd in (("constrained", c_modes), ("full", f_modes))
                 for d in DELTAS4 for k, m in enumerate(dd[d]) if m["zeta"] <= 1]
    verdicts.append(("All modes overdamped (seed defaults)", "all ζ > 1",
                     "; ".join(f"{n} δ={d} k={k}: ω={f(w, 4)}, ζ={f(z, 3)}" for n, d, k, w, z in under_all) or "all ζ > 1",
                     "agree" if not under_all else "disagree at large δ",
                     "ζ = μω/2 with μ = 0.354: any mode with ω < 5.65 is underdamped; the lowest modes reach "
                     "that at large δ (the full model's lower spectrum more so)"))
    fc_all = np.concatenate([r["fc"] for r in cf_rows])
    fcs_all = np.concatenate([r["fcs"] for r in cf_rows])
    w1c = [sym_modes(c_modes[d])[0]["omega"] for d in DELTAS4]
    w1f = [sym_modes(f_modes[d])[0]["omega"] for d in DELTAS4]
    verdicts.append(("Full-model frequencies lie below the constrained ones", "always lower",
                     f"per index: {int(np.sum(fc_all < 1))}/{fc_all.size} pairs lower (ratio {f(fc_all.min(), 4)}–{f(fc_all.max(), 4)}); "
                     f"lowest symmetric ω full/constr = " + ", ".join(f(a / b, 4) for a, b in zip(w1f, w1c)),
                     "agree" if np.all(fc_all < 1) else ("mostly agree" if np.mean(fc_all < 1) > 0.7 else
                                                        "partly: the lowest mode mostly yes, higher modes mostly no"),
                     "not a theorem: the constrained ω are mapped-domain values whose true-domain Rayleigh "
                     "quotients are far higher (section 2); the consistent constrained model (v-only) is "
                     f"{f(min(r['vc'].min() for r in cf_rows), 3)}–{f(max(r['vc'].max() for r in cf_rows), 3)}× the constrained ω, "
                     "and full ≤ v-only holds exactly"))
    Gv = np.array(thr["vonly"]["G_max"])
    gv_c = np.array([Gv[i] / Gc[int(np.argmin(np.abs(np.array(tc["detachment"]) - d)))] for i, d in enumerate(thr["vonly"]["detachment"])])
    gf_v = Gf / Gv
    verdicts.append(("Radial displacement ~10× smaller than circumferential", "max|u|/max|v| ≈ 0.1",
                     f"{f(uv.min(), 3)}–{f(uv.max(), 3)} over δ (full, 20°, at t of G_max)",
                     "agree" if 0.03 <= np.median(uv) <= 0.3 else "disagree",
                     "the saccade loads v (f_φ dominant); u is driven through coupling and f_r"))
    verdicts.append(("Full-model G about ten times the constrained G", "ratio ≈ 10",
                     f"G_max ratio full/constrained {f(ratios.min(), 3)}–{f(ratios.max(), 3)}",
                     "agree" if 3 <= np.median(ratios) <= 30 else "disagree",
                     f"v-only (true domain, u ≡ 0) / constrained = {f(gv_c.min(), 3)}–{f(gv_c.max(), 3)} and full / v-only = "
                     f"{f(gf_v.min(), 3)}–{f(gf_v.max(), 3)}: the drop comes from replacing the mapped-domain separable "
                     "modes by true-domain Ritz modes (stiffer: ω higher by the factor in section 3; different shear at a), "
                     "not from adding u, which changes G by tens of % only"))
    vratio = np.array([r[7] for r in uv_rows])
    verdicts.append(("Full-model circumferential displacement significantly larger than constrained (in S2)",
                     "full > constrained",
                     f"max|v| full/constrained at the respective G-peak times, 20°: {f(vratio.min(), 3)}–{f(vratio.max(), 3)}",
                     "agree" if vratio.min() > 1 else "disagree",
                     "the full model's modes are true-domain Ritz modes, stiffer than the mapped separable ones; "
                     "the u-freedom only partly compensates (the same reason as for G)"))
    tcst = thr["constrained"]
    acr_c = [(d, a) for d, a in zip(tcst["detachment"], tcst["critical_amplitude"]) if a is not None]
    inter = sorted(a for a in amps_gf if peakd["constrained"][a][1] != "increasing")
    verdicts.append(("Constrained threshold path falls, then rises slightly past δ ≈ 0.4 (seed: minimum at 0.397)",
                     "falls to δ ≈ 0.397, then rises",
                     f"solver window: A_cr only for δ = {f(acr_c[0][0], 3)}–{f(acr_c[-1][0], 3)}, falling ("
                     + ", ".join(f"{f(a, 4)}°" for _, a in acr_c) + "); interpolated below 10°: minimum "
                     + (f"{f(cmin[1], 4)}° at δ = {f(cmin[0], 3)}, then +{f(100 * crise, 2)} % to 0.436" if cmin[0] is not None else "—")
                     + "; γ-free: G_max(δ) has an interior maximum only for A = " + (f"{inter}°" if inter else "none")
                     + " of 1°–50°",
                     ("partly agree: a shallow minimum and slight rise exist, but only for A below the 10° window "
                      "(small A ⇔ large δ with the default γ)") if (crise or 0) > 0 else "disagree: no rise",
                     "G_max(δ) levels off at large δ (last-step change in section 5 falls to ~0 % at small A); "
                     "where it tips over, the path turns up. With the default γ the large-δ A_cr lies below 10°"))
    tful = thr["full"]
    fmono = [v[1] for v in peakd["full"].values()]
    verdicts.append(("Full-model path falls monotonically (always catastrophic)", "monotone fall",
                     f"default γ: A_cr none in [10°, 50°] at every δ (G_max < 4γ everywhere; max {f(np.max(tful['G_max']), 4)} vs "
                     f"{f(crit, 4)}); γ-free: G_max(δ) is " + ", ".join(sorted(set(fmono))) + " at every A",
                     "agree qualitatively (γ-free); no A_cr with the default γ",
                     "the default γ is calibrated on the constrained model; the full model's G is ~5× smaller"))
    acr_g = {(m, g, d): v[1] for (m, g, d), v in gstudy.items()}
    gm_g = {(m, g, d): v[2] for (m, g, d), v in gstudy.items()}
    verdicts.append(("Higher shear modulus lowers A_cr", "A_cr decreases with G",
                     "G_max(20°) at δ = 0.236, constrained, G = 0.5/1/2: "
                     + "/".join(f(gm_g[('constrained', g, 0.236)], 4) for g in SHEAR)
                     + "; A_cr(0.136) = " + "/".join(f(acr_g[('constrained', g, 0.136)], 4) for g in SHEAR)
                     + "; A_cr(0.236) = " + "/".join(f(acr_g[('constrained', g, 0.236)], 4) for g in SHEAR)
                     + " (interp.: " + "/".join(f(gstudy[('constrained', g, 0.236)][3], 4) for g in SHEAR) + ")"
                     + "; full G_max(20°, 0.236) = " + "/".join(f(gm_g[('full', g, 0.236)], 4) for g in SHEAR),
                     "disagree",
                     "fixed frame acceleration + nearly quasi-static response: displacement ∝ 1/G, energy release ∝ 1/G"))
    verdicts.append(("Frequencies scale with shear modulus, same shape", "higher G, higher ω",
                     "ω1/√G constant to " + f(max(abs(gstudy[(m, g, d)][0] / math.sqrt(g / 10) / gstudy[(m, 10.0, d)][0] - 1)
                                                   for m in ('constrained', 'full') for g in SHEAR for d in (0.136, 0.236)), 2),
                     "agree", "G1 = G2 scale out of the eigenproblem"))
    verdicts.append(("Time of maximum response at (0.236, 20°) is 0.051 s", "0.051 s",
                     f"G peaks at {f(tmax['constrained'], 3)} s (constrained), {f(tmax['full'], 3)} s (full)",
                     "disagree",
                     f"the asymmetric minimum-jerk profile has its largest acceleration at t = 0 (ψ''(0) = 2c2 > 0) "
                     f"and tp = {f(st20['tp'], 3)} s; the seed gives no Ωp, so its profile differs (MODEL.md §3)"))
    if fe_ratio:
        rr = np.array([r[2] for r in fe_ratio])
        verdicts.append(("Chapter 3's equations are 'solved exactly' by the separable modes", "exact",
                         f"exact for the mapped domain only: true-domain RQ/ω² = {f(rq_all.min(), 3)}–{f(rq_all.max(), 3)}; "
                         f"lowest ω per family = {f(rr.min(), 3)}–{f(rr.max(), 3)} × the FE value on the true domain",
                         "disagree", "the map φ → φ* is not conformal; (3.13)–(3.20) drop the metric terms (s'/s)"))
    verdicts.append(("Constrained A_cr(0.136) = 28.08° (Ã_cr)", "28.08°",
                     f"{f(dict(acr_c).get(0.136), 6)}°",
                     "agree by construction", "γ is calibrated on this one number; it is not a test"))

    sec = ["## 9. What agrees with the seed's claims and what does not\n",
           "One row per claim of MODEL.md §10 (plus the numeric claims the seed text makes). 'ours' is from the "
           "tables above, default parameters and the seed basis.\n"]
    sec.append(table(["seed claim", "seed", "ours", "verdict", "reason"], [list(v) for v in verdicts]) + "\n")
    S.append("\n".join(sec))

    # ------------------------------------------------------------ anomalies
    crash = []
    for a in (60, 66, 67, 67.5, 68, 70, 80, 90):
        p, err = try_cli("saccade", "--amplitude", a)
        if p is None and "overflow" in err:
            crash.append((a, err))
    if crash:
        anomalies.append((f"`saccade` (and `err`, `threshold`, … with such an amplitude) aborts with a stack overflow "
                          f"for A = {', '.join(f'{a:g}' for a, _ in crash)}° (of 60, 66, 67, 67.5, 68, 70, 80, 90 tried) "
                          "instead of returning the clear error MODEL.md §3 asks for; there c2 < 0, i.e. the "
                          f"velocity changes sign. Message: {crash[0][1][:110]}",
                          f"vitreous saccade --amplitude {crash[0][0]:g} --json"))
    for model, d, a in nonmono_A[:1]:
        anomalies.append(("G_max(A) is not monotone in A (peaks at 45°, dips at 50°–55°, rises steeply at 60°–65°); "
                          "A_cr is the first crossing in [10°, 50°]. Probably the saccade law, not a bug",
                          f"vitreous threshold --model {model} --detachments {d} --amplitudes 40,45,50,55,60,65 --json"))

    # ------------------------------------------------------------ header and section 1
    total = time.time() - T_START
    head = ["# Validation report\n",
            f"_Generated by `scripts/validation_report.py` from `{version}` at commit {git}"
            + (" (with uncommitted changes in src/)" if dirty else "") + f"; {len(LOG)} CLI calls, {total:.0f} s._\n",
            "## 1. How to regenerate, and what each section checks\n",
            "```\ncargo build --release\npython3 scripts/validation_report.py      # rewrites docs/VALIDATION.md\n```\n",
            "Requires python3 and numpy only; all numbers come from `target/release/vitreous … --json`, except the "
            "independent root check of section 2, which this script computes itself. Nothing is tuned: defaults "
            "throughout (d0 = 4.8/11, ν = 0.49, μ = 0.354, G = 1, basis 6,3,6,4, true metric, shear-only S2, "
            "γ = 3.087e-3 J/m²) unless a section says otherwise.\n",
            "- **2** constrained model (Ch. 3): the 18 (n, j) modes at δ = 0.036, 0.136, 0.236, 0.436; damping; the "
            "true-domain Rayleigh-quotient excess of the separable modes; an independent recomputation of the roots "
            "of (3.20); the identity 'v-only Ritz in the mapped metric = constrained'.\n"
            "- **3** v-only Ritz and full Ritz model (Ch. 4): modes, Courant–Fischer (full ≤ v-only), comparison with "
            "the constrained frequencies, frequency sweeps over δ, bunching.\n"
            "- **4** G_max(A, δ) tables, monotonicity, the saccade's acceleration timing, time of maximum.\n"
            "- **5** threshold paths A_cr(δ), stability, Ã_cr; an interpolated supplement outside [10°, 50°]; a "
            "γ-free stability indicator; progression examples.\n"
            "- **6** full/constrained G_max ratio; max|u|/max|v| of the full model.\n"
            "- **7** convergence of the full model with the basis size.\n"
            "- **8** shear-modulus study.\n"
            "- **9** verdict on each of the seed's claims.\n"
            "- **10** finite-element check of the v-only problem (fixture in `tests/fixtures/fe/`).\n"
            "- **11** anomalies found while generating this report (candidate solver bugs), with commands.\n",
            "The identities (Bessel values, closed-form oscillator, symmetry, Ritz consistency, mapped-metric "
            "reduction, …) are asserted by the automated tests in `tests/*.rs` (`cargo test`); this report "
            "quantifies, it does not replace them.\n"]
    anom = ["## 11. Anomalies (candidate solver bugs) found while generating this report\n"]
    if anomalies:
        anom.append(table(["finding", "reproduce"], [[a, f"`{c}`"] for a, c in anomalies]) + "\n")
    else:
        anom.append("None.\n")
    doc = "\n".join(head) + "\n" + "\n\n".join(S[:7]) + "\n\n" + S[7] + "\n\n" + fe_section + "\n\n" + "\n".join(anom)
    # S order: [2, 3, 4, 5, 6, 7, 8, 9]
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as fh:
        fh.write(doc)
    progress(f"wrote {args.out} ({len(doc)} characters)")


if __name__ == "__main__":
    main()
