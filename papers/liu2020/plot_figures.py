#!/usr/bin/env python3
"""Figures of Liu et al. (IEEE TVT 2020), Section V, from the CSV files of `acda reproduce`.

Usage: plot_figures.py OUT

Reads the CSV files that `acda reproduce` (or `acda estimate`, `acda control`, `acda uq compare`,
`acda compare-solvers`, `acda network`) wrote into OUT
and writes PNG files into OUT/figures/, printing one line per figure. A figure whose input file is missing is
skipped with a message. Needs Python 3 with numpy and matplotlib only (Debian: python3-matplotlib).

Exit status: 0 when every figure whose inputs exist was written (skipped figures do not count as failures),
1 when an input file was malformed (e.g. a column missing; the other figures are still written),
2 on a usage error, 3 when numpy or matplotlib cannot be imported.
"""

import csv
import math
import os
import re
import sys
import time

USAGE = "usage: plot_figures.py OUT   (OUT: the directory acda reproduce wrote, e.g. out/liu2020)"

# The paper's colour code: real = blue solid, estimated / derived = red dotted, GPS = green dots.
REAL = dict(color="tab:blue", linestyle="-", linewidth=1.6)
EST = dict(color="tab:red", linestyle=":", linewidth=2.0)
EST2 = dict(color="tab:orange", linestyle="--", linewidth=1.2)
GPS = dict(color="tab:green", marker=".", linestyle="none", markersize=4)
ANT = dict(color="0.45", linestyle="-.", linewidth=1.0)
DPI = 100


class Missing(Exception):
    """An input file of a figure does not exist (the figure is skipped)."""


class Malformed(Exception):
    """An input file exists but cannot be used (a column missing, no rows, ...)."""


# --------------------------------------------------------------------------------------------------------------
# Reading CSV files


class Table:
    """The rows of one CSV file, as strings, with numeric access to its columns."""

    def __init__(self, path):
        self.path = path
        self.name = os.path.basename(path)
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            self.columns = [c.strip() for c in (reader.fieldnames or [])]
            self.rows = [{k.strip(): (v or "").strip() for k, v in r.items() if k is not None} for r in reader]

    def has(self, *names):
        return all(n in self.columns for n in names)

    def need(self, *names):
        missing = [n for n in names if n not in self.columns]
        if missing:
            raise Malformed("%s has no column %s (columns: %s)" % (self.name, ", ".join(missing), ", ".join(self.columns)))

    def where(self, **conditions):
        """A new Table holding the rows whose columns equal the given strings (a list value: any of them)."""
        self.need(*conditions)
        out = Table.__new__(Table)
        out.path, out.name, out.columns = self.path, self.name, self.columns
        out.rows = [r for r in self.rows
                    if all((r[k] in v) if isinstance(v, (list, tuple)) else (r[k] == v)
                           for k, v in conditions.items())]
        return out

    def values(self, name):
        self.need(name)
        return [r[name] for r in self.rows]

    def unique(self, name):
        seen = []
        for v in self.values(name):
            if v not in seen:
                seen.append(v)
        return seen

    def num(self, name):
        """The column as a float array; an empty cell is NaN."""
        return np.array([to_float(v) for v in self.values(name)], dtype=float)

    def __len__(self):
        return len(self.rows)


def to_float(s):
    if s is None or s == "":
        return math.nan
    try:
        return float(s)
    except ValueError:
        return math.nan


def load(out, *names):
    """The first of the given file names that exists in OUT, as a Table; Missing if none does."""
    for n in names:
        p = os.path.join(out, n)
        if os.path.isfile(p):
            return Table(p)
    raise Missing(" or ".join(os.path.join(out, n) for n in names) + " missing")


# --------------------------------------------------------------------------------------------------------------
# Helpers


def wrap(a):
    """Angles wrapped to (-pi, pi]."""
    a = np.asarray(a, dtype=float)
    w = np.mod(a + math.pi, 2 * math.pi) - math.pi
    return np.where(w == -math.pi, math.pi, w)


def unwrap_nan(a):
    """np.unwrap that leaves NaN entries NaN."""
    a = np.asarray(a, dtype=float)
    out = np.full_like(a, np.nan)
    ok = np.isfinite(a)
    if ok.any():
        out[ok] = np.unwrap(a[ok])
    return out


def follow(reference, a):
    """The angle a moved by multiples of 2 pi next to reference (so that both curves plot without jumps)."""
    return reference + wrap(np.asarray(a, dtype=float) - reference)


def save(fig, out, name, note=""):
    d = os.path.join(out, "figures")
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, name)
    fig.savefig(path, dpi=DPI, pil_kwargs={"optimize": True})
    plt.close(fig)
    print("wrote %s (%d kB)%s" % (path, (os.path.getsize(path) + 512) // 1024, ("; " + note) if note else ""))
    return path


def shade_learning(ax, t, learning, label=True):
    """Grey background over the steps where learning is 1."""
    if learning is None:
        return
    on = np.isfinite(learning) & (learning > 0.5)
    if not on.any():
        return
    dt = np.nanmedian(np.diff(t)) if len(t) > 1 else 1.0
    # contiguous runs
    idx = np.flatnonzero(on)
    starts = [idx[0]]
    ends = []
    for a, b in zip(idx[:-1], idx[1:]):
        if b != a + 1:
            ends.append(a)
            starts.append(b)
    ends.append(idx[-1])
    for i, (s, e) in enumerate(zip(starts, ends)):
        ax.axvspan(t[s] - dt / 2, t[e] + dt / 2, color="0.9", zorder=0,
                   label=("learning phase" if (label and i == 0) else None))


def uav_key(v):
    """'1', 'uav1', 'UAV 1' -> 1."""
    m = re.search(r"(\d+)", v)
    return int(m.group(1)) if m else v


def uav_name(u):
    """'uav1' or '1' -> 'UAV 1'."""
    k = uav_key(u)
    return "UAV %s" % k


def first_seed(t):
    return t.unique("seed")[0] if t.has("seed") and len(t) else None


def xy(t, prefix=""):
    return t.num(prefix + "x_m"), t.num(prefix + "y_m")


def finish_traj(ax, title):
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")


# --------------------------------------------------------------------------------------------------------------
# Fig. 4: Table I's traced realisation, GPS available


def fig4(out):
    t = load(out, "estimates.csv")
    t.need("seed", "estimator", "mode", "x_m", "y_m", "true_x_m", "true_y_m")
    seed = first_seed(t)
    t = t.where(seed=seed)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))

    # (a) UAV 1, the local UAV: its own UKF (known maneuver, own GPS)
    ax = axes[0]
    loc = t.where(estimator="local ukf", mode="own gps")
    if len(loc) == 0:
        raise Malformed("estimates.csv has no rows estimator='local ukf', mode='own gps' (UAV 1)")
    tx, ty = xy(loc, "true_")
    ex, ey = xy(loc)
    ax.plot(tx, ty, label="real", **REAL)
    ax.plot(ex, ey, label="estimated (UKF, own maneuver)", **EST)
    gps1 = t.where(estimator="raw gps", mode="own gps")
    if len(gps1):
        gx, gy = xy(gps1)
        ax.plot(gx, gy, label="GPS", **GPS)
    ax.plot(tx[:1], ty[:1], "k^", markersize=6, label="start")
    finish_traj(ax, "(a) UAV 1 (local)" + ("" if len(gps1) else "  [no GPS fixes of UAV 1 in the data]"))

    # (b) UAV 2, the remote UAV: MPCM-UKF from GPS
    ax = axes[1]
    est = t.where(estimator="mpcm-ukf moment-matched", mode="gps")
    paper = t.where(estimator="mpcm-ukf paper", mode="gps")
    ref = est if len(est) else paper
    if len(ref) == 0:
        raise Malformed("estimates.csv has no MPCM-UKF rows in mode 'gps'")
    tx, ty = xy(ref, "true_")
    ax.plot(tx, ty, label="real", **REAL)
    if len(est):
        ax.plot(*xy(est), label="estimated: MPCM-UKF, moment-matched", **EST)
    if len(paper):
        ax.plot(*xy(paper), label="estimated: MPCM-UKF, paper's eq. (24)", **EST2)
    gps2 = t.where(estimator="raw gps", mode="gps")
    if len(gps2):
        ax.plot(*xy(gps2), label="GPS", **GPS)
    ax.plot(tx[:1], ty[:1], "k^", markersize=6, label="start")
    finish_traj(ax, "(b) UAV 2 (remote)")
    fig.suptitle("Fig. 4: real, estimated and GPS trajectories, GPS available (Table I, seed %s)" % seed)
    fig.tight_layout()
    return save(fig, out, "fig4_trajectories.png", "seed %s" % seed)


# --------------------------------------------------------------------------------------------------------------
# Figs. 5, 6, 8: per-step traces of the control study (steps.csv)


def steps_of(t, controller, uav):
    s = t.where(controller=controller, uav=uav)
    if t.has("seed"):
        s = s.where(seed=first_seed(s)) if len(s) else s
    return s


def uavs_of(t):
    return sorted(t.unique("uav"), key=uav_key)


def learned_controllers(t):
    """Controllers that learn (a learned_gain_max_dbi value somewhere), fused first."""
    names = []
    for c in t.unique("controller"):
        if any(v != "" for v in t.where(controller=c).values("learned_gain_max_dbi")):
            names.append(c)
    names.sort(key=lambda c: (0 if "fus" in c else 1, c))
    return names


def fig5(out):
    t = load(out, "steps.csv")
    t.need("controller", "uav", "time_s", "learned_gain_max_dbi", "learned_environment_shift_rad",
           "true_gain_max_dbi", "true_environment_shift_rad")
    ctrls = learned_controllers(t)
    if not ctrls:
        raise Malformed("steps.csv has no controller with learned_gain_max_dbi values")
    uavs = uavs_of(t)
    fig, axes = plt.subplots(2, len(uavs), figsize=(5.5 * len(uavs), 6.4), squeeze=False, sharex=True)
    styles = [EST, EST2]
    for j, u in enumerate(uavs):
        ref = steps_of(t, ctrls[0], u)
        time_s = ref.num("time_s")
        learning = ref.num("learning") if ref.has("learning") else None
        for i, (learned, true, label, unit) in enumerate((
                ("learned_gain_max_dbi", "true_gain_max_dbi", r"$G_{\max}$", "dBi"),
                ("learned_environment_shift_rad", "true_environment_shift_rad", r"$\theta_{env}$", "rad"))):
            ax = axes[i][j]
            shade_learning(ax, time_s, learning)
            ax.plot(time_s, ref.num(true), label="real", **REAL)
            for k, c in enumerate(ctrls):
                s = steps_of(t, c, u)
                ax.plot(s.num("time_s"), s.num(learned), label="learned (%s)" % c, **styles[k % 2])
            if i == 1:
                lim = math.radians(20)
                ax.axhline(lim, color="k", linewidth=0.6, linestyle="--", label=r"bound $|\theta_{env}| \leq 20°$")
                ax.axhline(-lim, color="k", linewidth=0.6, linestyle="--")
                ax.set_xlabel("time (s)")
            ax.set_ylabel("%s (%s)" % (label, unit))
            ax.set_title("(%s) %s of %s's antenna" % ("ab"[i], label, uav_name(u)))
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8, loc="best")
    fig.suptitle("Fig. 5: learned against real environment parameters of the RSSI model")
    fig.tight_layout()
    return save(fig, out, "fig5_learned_parameters.png")


def heading_panels(ax_h, ax_e, s, title, shade=True):
    """Heading panel (real optimal, derived optimal, antenna) and error panel of one (controller, uav)."""
    time_s = s.num("time_s")
    opt = unwrap_nan(s.num("true_optimal_heading_rad"))
    der = follow(opt, s.num("derived_optimal_heading_rad"))
    ant = follow(opt, s.num("antenna_heading_rad"))
    learning = s.num("learning") if (shade and s.has("learning")) else None
    for ax in (ax_h, ax_e):
        shade_learning(ax, time_s, learning, label=(ax is ax_h))
    ax_h.plot(time_s, opt, label="real optimal heading", **REAL)
    ax_h.plot(time_s, der, label="derived optimal heading", **EST)
    ax_h.plot(time_s, ant, label="antenna heading", **ANT)
    ax_h.set_ylabel("heading (rad)")
    ax_h.set_title(title)
    ax_h.grid(True, alpha=0.3)
    ax_h.legend(fontsize=7, loc="best")
    e_der = wrap(s.num("derived_optimal_heading_rad") - s.num("true_optimal_heading_rad"))
    e_ant = wrap(s.num("antenna_heading_rad") - s.num("true_optimal_heading_rad"))
    ax_e.axhline(0, color="k", linewidth=0.5)
    ax_e.plot(time_s, e_der, color="tab:red", linewidth=1.2,
              label="derived - optimal (mean |.| %.3f rad)" % np.nanmean(np.abs(e_der)))
    ax_e.plot(time_s, e_ant, color="0.45", linewidth=1.0,
              label="antenna - optimal (mean |.| %.3f rad)" % np.nanmean(np.abs(e_ant)))
    ax_e.set_ylabel("error (rad)")
    ax_e.set_xlabel("time (s)")
    ax_e.grid(True, alpha=0.3)
    ax_e.legend(fontsize=7, loc="best")


HEADING_COLUMNS = ("controller", "uav", "time_s", "true_optimal_heading_rad", "derived_optimal_heading_rad",
                   "antenna_heading_rad")


def fig6(out):
    """Paper Fig. 6: GPS available, RSSI model unknown, i.e. the learning phase of a learned controller."""
    t = load(out, "steps.csv")
    t.need(*HEADING_COLUMNS)
    ctrls = learned_controllers(t) if t.has("learned_gain_max_dbi") else []
    if not ctrls:
        raise Malformed("steps.csv has no learned controller")
    c = ctrls[0]
    uavs = uavs_of(t)
    fig, axes = plt.subplots(2, len(uavs), figsize=(5.5 * len(uavs), 5.8), squeeze=False, sharex="col",
                             gridspec_kw=dict(height_ratios=[2, 1]), layout="constrained")
    note = "whole run"
    for j, u in enumerate(uavs):
        s = steps_of(t, c, u)
        if s.has("learning"):
            phase = s.where(learning="1")
            if len(phase) >= 2:
                s = phase
                note = "learning phase"
        name = uav_name(u)
        heading_panels(axes[0][j], axes[1][j], s, "(%s) %s, %s" % ("ab"[j], name, c), shade=False)
        axes[0][j].tick_params(labelbottom=False)
    fig.suptitle("Fig. 6: derived against real optimal antenna headings with GPS and unknown RSSI model (%s)" % note)
    return save(fig, out, "fig6_headings_gps.png", "%s, %s" % (c, note))


def fig8(out):
    """Paper Fig. 8: with the learned RSSI model, (a) GPS denied (RSSI only), (b) GPS available (fused)."""
    t = load(out, "steps.csv")
    t.need(*HEADING_COLUMNS)
    names = t.unique("controller")
    denied = [c for c in names if "rssi" in c and "learn" in c] or [c for c in names if "rssi" in c]
    avail = [c for c in names if "fus" in c]
    if not denied or not avail:
        raise Malformed("steps.csv lacks an RSSI-only or a fused learned controller (has: %s)" % ", ".join(names))
    uavs = uavs_of(t)
    fig = plt.figure(figsize=(5.5 * len(uavs), 10.5), layout="constrained")
    outer = fig.add_gridspec(2, len(uavs), hspace=0.08)
    for i, (c, what) in enumerate(((denied[0], "GPS denied (RSSI only)"), (avail[0], "GPS available (fused)"))):
        for j, u in enumerate(uavs):
            inner = outer[i, j].subgridspec(2, 1, height_ratios=[2, 1], hspace=0.0)
            ax_h = fig.add_subplot(inner[0])
            ax_e = fig.add_subplot(inner[1], sharex=ax_h)
            heading_panels(ax_h, ax_e, steps_of(t, c, u), "(%s) %s, %s: %s" % ("ab"[i], what, uav_name(u), c))
            ax_h.tick_params(labelbottom=False)
    fig.suptitle("Fig. 8: derived against real optimal antenna headings with the learned RSSI model "
                 "(grey: learning phase)")
    return save(fig, out, "fig8_headings_denied.png", "%s vs %s" % (denied[0], avail[0]))


# --------------------------------------------------------------------------------------------------------------
# Fig. 7: UAV 2's trajectory, GPS denied vs GPS available

STEP_POSITIONS = ("remote_true_x_m", "remote_true_y_m", "remote_estimated_x_m", "remote_estimated_y_m")


def fig7(out):
    """From steps.csv if it has the remote UAV's positions, otherwise from the estimation study's RSSI and fused
    modes (estimates.csv), which is the same state estimation in the GPS-denied and GPS-available cases."""
    try:
        steps = load(out, "steps.csv")
    except Missing:
        steps = None
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
    if steps is not None and steps.has("controller", "uav", *STEP_POSITIONS):
        names = steps.unique("controller")
        denied = [c for c in names if "rssi" in c and "learn" in c] or [c for c in names if "rssi" in c]
        avail = [c for c in names if "fus" in c]
        if not denied or not avail:
            raise Malformed("steps.csv lacks an RSSI-only or a fused learned controller")
        u = uavs_of(steps)[0]
        pairs = [(steps_of(steps, denied[0], u), "GPS denied (%s)" % denied[0]),
                 (steps_of(steps, avail[0], u), "GPS available (%s)" % avail[0])]
        source = "control study (steps.csv), estimated by %s" % u
        for ax, (s, what) in zip(axes, pairs):
            tx, ty = s.num("remote_true_x_m"), s.num("remote_true_y_m")
            ax.plot(tx, ty, label="real", **REAL)
            ax.plot(s.num("remote_estimated_x_m"), s.num("remote_estimated_y_m"), label="estimated", **EST)
            ax.plot(tx[:1], ty[:1], "k^", markersize=6, label="start")
            finish_traj(ax, "(%s) UAV 2, %s" % ("ab"[axes.tolist().index(ax)], what))
    else:
        t = load(out, "estimates.csv")
        t.need("seed", "estimator", "mode", "x_m", "y_m", "true_x_m", "true_y_m")
        t = t.where(seed=first_seed(t))
        names = t.unique("estimator")
        est = "mpcm-ukf moment-matched" if "mpcm-ukf moment-matched" in names else "mpcm-ukf paper"
        source = "estimation study (estimates.csv, seed %s, antennas on the oracle; steps.csv has no positions)" % (
            first_seed(t))
        for k, (mode, what) in enumerate((("rssi", "GPS denied (RSSI only)"), ("fused", "GPS available (fused)"))):
            ax = axes[k]
            s = t.where(estimator=est, mode=mode)
            if len(s) == 0:
                raise Malformed("estimates.csv has no rows estimator=%r, mode=%r" % (est, mode))
            tx, ty = xy(s, "true_")
            ax.plot(tx, ty, label="real", **REAL)
            ax.plot(*xy(s), label="estimated (%s)" % est, **EST)
            ax.plot(tx[:1], ty[:1], "k^", markersize=6, label="start")
            err = s.num("error_m") if s.has("error_m") else np.hypot(s.num("x_m") - tx, s.num("y_m") - ty)
            finish_traj(ax, "(%s) UAV 2, %s: mean error %.2f m" % ("ab"[k], what, np.nanmean(err[1:])))
    fig.suptitle("Fig. 7: real and estimated trajectories of UAV 2\nfrom the " + source, fontsize=11)
    fig.tight_layout()
    return save(fig, out, "fig7_trajectories_control.png", source.split(" (")[0])


# --------------------------------------------------------------------------------------------------------------
# Fig. 9: bar plots of Table I and Table II

MODE_COLOURS = {"gps": "tab:blue", "rssi": "tab:red", "fused": "tab:purple", "own gps": "tab:cyan",
                "no gps": "tab:gray"}


def short_estimator(name):
    return (name.replace("mpcm-ukf moment-matched", "MPCM-UKF mm")
                .replace("mpcm-ukf paper", "MPCM-UKF paper")
                .replace(" monte carlo", "\n(Monte Carlo)").replace(" unscented", "\n(unscented)")
                .replace("particle filter", "particle\nfilter").replace("local ukf", "local UKF\n(UAV 1)")
                .replace("imm", "IMM").replace("raw gps", "raw GPS"))


def fig9(out):
    have = []
    for n in ("table1.csv", "table2.csv"):
        try:
            have.append(load(out, n))
        except Missing:
            have.append(None)
    t1, t2 = have
    if t1 is None and t2 is None:
        raise Missing(os.path.join(out, "table1.csv") + " and " + os.path.join(out, "table2.csv") + " missing")
    rows = [r for r, t in (("t1", t1), ("t2", t2)) if t is not None]
    fig = plt.figure(figsize=(13, 4.6 * len(rows) + 0.4))
    gs = fig.add_gridspec(len(rows), 2, height_ratios=[1.15, 1][:len(rows)] if len(rows) == 2 else [1],
                          width_ratios=[1.5, 1])
    row_of = {r: i for i, r in enumerate(rows)}
    notes = []
    if t1 is not None:
        t1.need("estimator", "mode", "mean_error_m", "standard_error_m")
        ax = fig.add_subplot(gs[row_of['t1'], :])
        ests = t1.unique("estimator")
        modes = t1.unique("mode")
        width = 0.8 / max(1, max(len(t1.where(estimator=e)) for e in ests))
        seen = set()
        paper_done = False
        for i, e in enumerate(ests):
            rows = t1.where(estimator=e)
            n = len(rows)
            for k, r in enumerate(rows.rows):
                x = i + (k - (n - 1) / 2) * width
                m, se = to_float(r["mean_error_m"]), to_float(r["standard_error_m"])
                mode = r["mode"]
                ax.bar(x, m, width * 0.92, color=MODE_COLOURS.get(mode, "tab:olive"),
                       yerr=(se if np.isfinite(se) else None), capsize=2, ecolor="k",
                       label=(mode if mode not in seen else None))
                seen.add(mode)
                p = to_float(r.get("paper_mean_error_m", ""))
                if np.isfinite(p):
                    ax.plot(x, p, "kD", markersize=5, label=(None if paper_done else "paper"))
                    paper_done = True
        ax.set_xticks(range(len(ests)))
        ax.set_xticklabels([short_estimator(e) for e in ests], fontsize=8)
        ax.set_yscale("log")
        ax.set_ylabel("mean distance error (m, log scale)")
        nreal = t1.values("realizations")[0] if t1.has("realizations") and len(t1) else "?"
        ax.set_title("(a) Estimation error of the remote UAV (local UKF: UAV 1's own), by measurement mode; "
                     "mean over %s realisations +- standard error" % nreal, fontsize=10)
        ax.grid(True, axis="y", which="both", alpha=0.3)
        ax.legend(fontsize=8, ncol=len(modes) + 1, loc="upper left")
        notes.append("table1")
    if t2 is not None:
        t2.need("controller", "angle_error_rad", "angle_error_se_rad")
        ctrls = t2.unique("controller")
        x = np.arange(len(ctrls))
        ax = fig.add_subplot(gs[row_of['t2'], 0])
        series = [("angle_error_rad", "angle_error_se_rad", "both UAVs", "tab:blue")]
        for u in ("uav1", "uav2"):
            if t2.has("angle_error_%s_rad" % u, "angle_error_%s_se_rad" % u):
                series.append(("angle_error_%s_rad" % u, "angle_error_%s_se_rad" % u, u.upper(),
                               "tab:cyan" if u == "uav1" else "tab:gray"))
        w = 0.8 / len(series)
        for k, (c, se, label, colour) in enumerate(series):
            ax.bar(x + (k - (len(series) - 1) / 2) * w, t2.num(c), w * 0.92, yerr=t2.num(se), capsize=2,
                   color=colour, ecolor="k", label=label)
        if t2.has("paper_angle_error_rad"):
            p = t2.num("paper_angle_error_rad")
            ok = np.isfinite(p)
            ax.plot(x[ok] - (len(series) - 1) / 2 * w, p[ok], "kD", markersize=5, label="paper")
        ax.set_xticks(x)
        ax.set_xticklabels(ctrls, fontsize=9)
        ax.set_ylabel("mean |antenna - optimal heading| (rad)")
        ax.set_title("(b) Heading angle error per controller (+- standard error)", fontsize=10)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
        if t2.has("rssi_mean_dbm", "rssi_se_db"):
            ax = fig.add_subplot(gs[row_of['t2'], 1])
            ax.errorbar(x, t2.num("rssi_mean_dbm"), yerr=t2.num("rssi_se_db"), fmt="o", color="tab:blue",
                        capsize=4, label="ours")
            if t2.has("paper_rssi_dbm"):
                p = t2.num("paper_rssi_dbm")
                ok = np.isfinite(p)
                ax.plot(x[ok], p[ok], "kD", markersize=5, label="paper")
            ax.set_xticks(x)
            ax.set_xticklabels(ctrls, fontsize=8, rotation=15)
            ax.set_xlim(-0.5, len(ctrls) - 0.5)
            ax.set_ylabel("mean RSSI (dBm)")
            ax.set_title("(c) Mean noise-free RSSI per controller (Table II)", fontsize=10)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
        notes.append("table2")
    fig.suptitle("Fig. 9: bar plots of (a) estimation errors (Table I) and (b) heading angle errors (Table II)")
    fig.tight_layout()
    return save(fig, out, "fig9_errors.png", " + ".join(notes) + ("" if len(notes) == 2 else " only (%s missing)" % (
        "table1.csv" if t1 is None else "table2.csv")))


# --------------------------------------------------------------------------------------------------------------
# Fig. 10: the 10-minute flight of Table III


def fig10(out, zoom_steps=20):
    t = load(out, "intention_trajectory.csv")
    t.need("uav", "true_x_m", "true_y_m", "gps_x_m", "gps_y_m", "estimated_x_m", "estimated_y_m")
    uavs = sorted(t.unique("uav"), key=uav_key)
    fig, axes = plt.subplots(2, len(uavs), figsize=(5.8 * len(uavs), 9.6), squeeze=False,
                             gridspec_kw=dict(height_ratios=[1.4, 1]))
    letters = "abcdefgh"
    for j, u in enumerate(uavs):
        s = t.where(uav=u)
        tx, ty = s.num("true_x_m"), s.num("true_y_m")
        gx, gy = s.num("gps_x_m"), s.num("gps_y_m")
        ex, ey = s.num("estimated_x_m"), s.num("estimated_y_m")
        err = np.nanmean(np.hypot(ex - tx, ey - ty))
        gerr = np.nanmean(np.hypot(gx - tx, gy - ty))
        n = len(s)
        a = max(0, n // 2 - zoom_steps // 2)
        b = min(n, a + zoom_steps)
        for row, sl, ms in ((0, slice(None), 2.0), (1, slice(a, b), 5)):
            ax = axes[row][j]
            ax.plot(tx[sl], ty[sl], label="real", **REAL)
            ax.plot(ex[sl], ey[sl], label="estimated", **dict(EST, linewidth=1.6))
            ax.plot(gx[sl], gy[sl], label="GPS", **dict(GPS, markersize=ms, zorder=3))
            if row == 0:
                ax.plot(tx[:1], ty[:1], "k^", markersize=6, label="start")
                ax.plot(tx[a:b], ty[a:b], color="k", linewidth=4, alpha=0.25, label="zoomed below")
                title = "(%s) UAV %s: %d steps; mean error: estimate %.2f m, GPS %.2f m" % (
                    letters[j], uav_key(u), n, err, gerr)
            else:
                title = "(%s) UAV %s, zoom on steps %d-%d" % (letters[len(uavs) + j], uav_key(u), a, b - 1)
            finish_traj(ax, title)
    fig.suptitle("Fig. 10: trajectories of the 10-minute flight of the intention estimation (Table III)")
    fig.tight_layout()
    return save(fig, out, "fig10_trajectories_10min.png")


# --------------------------------------------------------------------------------------------------------------
# Table III as a figure: estimated against real, ours and the paper's


def table3_fig(out):
    t = load(out, "table3.csv")
    t.need("quantity", "symbol", "unit", "true_value", "estimated_value")
    n = len(t)
    if n == 0:
        raise Malformed("table3.csv has no rows")
    ncol = min(3, n)
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.2 * nrow), squeeze=False)
    for i, r in enumerate(t.rows):
        ax = axes[i // ncol][i % ncol]
        vals = [("real", to_float(r["true_value"]), math.nan, "tab:blue"),
                ("estimated", to_float(r["estimated_value"]), to_float(r.get("standard_error", "")), "tab:red"),
                ("paper real", to_float(r.get("paper_real", "")), math.nan, "lightsteelblue"),
                ("paper est.", to_float(r.get("paper_estimated", "")), math.nan, "lightsalmon")]
        for k, (label, v, se, colour) in enumerate(vals):
            if np.isfinite(v):
                ax.bar(k, v, 0.7, color=colour, yerr=(se if np.isfinite(se) else None), capsize=3, ecolor="k")
            else:
                ax.text(k, 0, "n/a", ha="center", va="bottom", fontsize=8, color="0.4")
        ax.axhline(0, color="k", linewidth=0.5)
        ax.set_xticks(range(4))
        ax.set_xticklabels([v[0] for v in vals], fontsize=8)
        ax.set_ylabel("%s (%s)" % (r["symbol"], r["unit"]))
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
        rel = to_float(r.get("relative_error", ""))
        ax.set_title(r["quantity"] + ("" if not np.isfinite(rel) else "  (rel. error %+.1f%%)" % (100 * rel)),
                     fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
    for i in range(n, nrow * ncol):
        axes[i // ncol][i % ncol].axis("off")
    fig.suptitle("Table III: online intention estimation, estimated against real (+- standard error), "
                 "ours and the paper's", fontsize=11)
    fig.tight_layout()
    return save(fig, out, "table3_intention.png")


# --------------------------------------------------------------------------------------------------------------
# Uncertainty backends: error against evaluations

FAMILY_RE = re.compile(r"\s+(\d+(?:x\d+)*|level\s+\d+|order\s+\d+)$")
FAMILY_STYLE = {"mpcm": ("tab:red", "o"), "mpcm-offd": ("tab:pink", "s"), "smolyak": ("tab:purple", "v"),
                "sobol": ("tab:green", "^"), "monte-carlo": ("tab:blue", "."), "unscented-julier": ("tab:orange", "D"),
                "unscented-merwe": ("tab:brown", "P")}


def uq_fig(out):
    t = load(out, "uq_compare.csv", "compare.csv")
    t.need("mapping", "backend", "evaluations", "absolute_error")
    maps = t.unique("mapping")
    ncol = 2 if len(maps) > 1 else 1
    nrow = (len(maps) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(6.2 * ncol, 4.4 * nrow), squeeze=False)
    floor = 1e-16
    clipped = False
    handles = {}
    for i, m in enumerate(maps):
        ax = axes[i // ncol][i % ncol]
        s = t.where(mapping=m)
        fams = {}
        for r in s.rows:
            fam = FAMILY_RE.sub("", r["backend"])
            fams.setdefault(fam, []).append((to_float(r["evaluations"]), to_float(r["absolute_error"])))
        for fam, pts in fams.items():
            pts = sorted(p for p in pts if np.isfinite(p[0]) and np.isfinite(p[1]))
            if not pts:
                continue
            ev = np.array([p[0] for p in pts])
            er = np.array([p[1] for p in pts])
            if (er < floor).any():
                clipped = True
            colour, marker = FAMILY_STYLE.get(fam, (None, "x"))
            ax.loglog(ev, np.maximum(er, floor), marker=marker, color=colour, linewidth=1.2, markersize=5,
                      label=fam)
        mc = fams.get("monte-carlo")
        if mc:
            ev = np.array(sorted(p[0] for p in mc))
            e0 = np.array([p[1] for p in sorted(mc)])
            c = np.exp(np.nanmean(np.log(np.maximum(e0, floor)) + 0.5 * np.log(ev)))
            ax.loglog(ev, c / np.sqrt(ev), color="0.6", linestyle="--", linewidth=0.8, label="slope -1/2")
        ax.set_xlabel("evaluations of the mapping")
        ax.set_ylabel("absolute error")
        ax.set_title(m, fontsize=10)
        ax.grid(True, which="major", alpha=0.3)
        for h, l in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(l, h)
    for i in range(len(maps), nrow * ncol):
        axes[i // ncol][i % ncol].axis("off")
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=min(8, len(handles)),
               fontsize=8, frameon=False)
    fig.suptitle("Uncertainty backends: absolute error of the mean against the number of evaluations"
                 + ("\n(errors below %g drawn at %g)" % (floor, floor) if clipped else ""), fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return save(fig, out, "uq_error_vs_evaluations.png", t.name)


PAPER_FUSION_RATIO = 0.56 / 0.89  # Table I of the paper: fused over GPS only


def fusion_fig(out):
    t = load(out, "fusion_sweep.csv")
    t.need("parameter", "value", "mean_separation_m", "bound_ratio", "measured_ratio")
    grid = None
    try:
        grid = load(out, "fusion_grid.csv")
        grid.need("rssi_noise_db", "separation_m", "bound_ratio")
    except Missing:
        pass
    panels = [("rssi_noise_db", "RSSI noise (dB)", "value"), ("separation_m", "mean separation (m)", "mean_separation_m"),
              ("gps_noise_m", "GPS noise per axis (m)", "value")]
    fig, axes = plt.subplots(1, 4 if grid is not None else 3, figsize=(17 if grid is not None else 13, 4.0))
    for ax, (parameter, label, x_column) in zip(axes, panels):
        s = t.where(parameter=parameter)
        if len(s) == 0:
            ax.axis("off")
            continue
        x = s.num(x_column)
        ax.semilogx(x, s.num("bound_ratio"), "o-", color="tab:blue", label="bound")
        ax.semilogx(x, s.num("measured_ratio"), "s--", color="tab:red", label="MPCM-UKF, measured")
        if parameter == "separation_m" and grid is not None:
            noise = sorted(set(grid.num("rssi_noise_db")))
            chosen = 2.0 if 2.0 in noise else noise[len(noise) // 2]  # the study's RSSI noise when on the grid
            held = grid.where(rssi_noise_db=[r["rssi_noise_db"] for r in grid.rows
                                             if to_float(r["rssi_noise_db"]) == chosen])
            ax.semilogx(held.num("separation_m"), held.num("bound_ratio"), "^:", color="tab:green",
                        label="bound, separation held (%g dB)" % chosen)
        ax.axhline(PAPER_FUSION_RATIO, color="k", linewidth=0.8, linestyle="--", label="paper (0.56 / 0.89)")
        ax.axhspan(0.0, PAPER_FUSION_RATIO, color="0.9", zorder=0)
        ax.axhline(1.0 / math.sqrt(2.0), color="0.5", linewidth=0.8, linestyle=":", label="1/sqrt(2): range only")
        ax.set_ylim(0.55, 1.05)
        ax.set_xlabel(label)
        ax.set_ylabel("fused / GPS-only RMS error")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    if grid is not None:
        ax = axes[3]
        noise = sorted(set(grid.num("rssi_noise_db")))
        distance = sorted(set(grid.num("separation_m")))
        z = np.full((len(noise), len(distance)), np.nan)
        for r in grid.rows:
            z[noise.index(to_float(r["rssi_noise_db"])), distance.index(to_float(r["separation_m"]))] = to_float(r["bound_ratio"])
        mesh = ax.pcolormesh(np.arange(len(distance) + 1), np.arange(len(noise) + 1), z, cmap="viridis",
                             vmin=PAPER_FUSION_RATIO, vmax=1.0, shading="flat")
        ax.set_xticks(np.arange(len(distance)) + 0.5, ["%g" % d for d in distance])
        ax.set_yticks(np.arange(len(noise)) + 0.5, ["%g" % n for n in noise])
        for i in range(len(noise)):
            for j in range(len(distance)):
                ax.text(j + 0.5, i + 0.5, "%.2f" % z[i, j], ha="center", va="center", fontsize=6, color="w")
        ax.set_xlabel("separation held (m)")
        ax.set_ylabel("RSSI noise (dB)")
        ax.set_title("bound: fused / GPS only\n(the paper's %.2f is the colour scale's floor)" % PAPER_FUSION_RATIO,
                     fontsize=9)
        fig.colorbar(mesh, ax=ax)
    fig.suptitle("Table I: what fusing the RSSI can gain over GPS alone (posterior Cramer-Rao bound and measured)")
    fig.tight_layout()
    return save(fig, out, "fusion_gain.png", t.name)


PAPER_GAP_DB = (16.0, 18.0)  # Table II of the paper: learned over GPS alignment


def gap_fig(out):
    t = load(out, "gap_sweep.csv")
    t.need("parameter", "value", "model_gap_db", "measured_gap_db", "measured_gap_se_db", "learned_angle_error_rad",
           "gps_angle_error_rad")
    grid = None
    try:
        grid = load(out, "gap_grid.csv")
        grid.need("gain_min_dbi", "element_count", "element_spacing_wavelengths", "model_gap_db")
    except Missing:
        pass
    parameters = t.unique("parameter")
    gains = sorted(set(grid.num("gain_min_dbi")), reverse=True) if grid is not None else []
    columns = max(len(parameters), len(gains))
    fig, axes = plt.subplots(2 if gains else 1, columns, figsize=(4.2 * columns, 7.6 if gains else 3.8),
                             squeeze=False)
    for ax, parameter in zip(axes[0], parameters):
        s = t.where(parameter=parameter)
        x = s.num("value")
        ax.plot(x, s.num("model_gap_db"), "o-", color="tab:blue", label="gain model alone")
        ax.errorbar(x, s.num("measured_gap_db"), yerr=1.96 * s.num("measured_gap_se_db"), fmt="s--", color="tab:red",
                    capsize=3, label="measured (learned-fused - GPS alignment)")
        ax.axhspan(*PAPER_GAP_DB, color="0.85", zorder=0, label="paper's gap")
        ax.set_xlabel(parameter)
        ax.set_ylabel("gap (dB)")
        ax.grid(True, alpha=0.3)
        twin = ax.twinx()
        twin.plot(x, s.num("learned_angle_error_rad"), "v:", color="tab:green", label="learned angle error")
        twin.plot(x, s.num("gps_angle_error_rad"), "^:", color="tab:orange", label="GPS alignment angle error")
        twin.set_ylabel("angle error (rad)")
        if parameter == parameters[0]:
            handles = ax.get_legend_handles_labels()[0] + twin.get_legend_handles_labels()[0]
            ax.legend(handles, [h.get_label() for h in handles], fontsize=7, loc="upper left")
    for ax in axes[0][len(parameters):]:
        ax.axis("off")
    for ax, gain in zip(axes[1] if gains else [], gains):
        s = grid.where(gain_min_dbi=[r["gain_min_dbi"] for r in grid.rows if to_float(r["gain_min_dbi"]) == gain])
        counts = sorted(set(s.num("element_count")))
        spacings = sorted(set(s.num("element_spacing_wavelengths")))
        z = np.full((len(counts), len(spacings)), np.nan)
        for r in s.rows:
            z[counts.index(to_float(r["element_count"])),
              spacings.index(to_float(r["element_spacing_wavelengths"]))] = to_float(r["model_gap_db"])
        mesh = ax.pcolormesh(np.arange(len(spacings) + 1), np.arange(len(counts) + 1), z, cmap="magma", shading="flat")
        for i in range(len(counts)):
            for j in range(len(spacings)):
                inside = PAPER_GAP_DB[0] <= z[i, j] <= PAPER_GAP_DB[1]
                ax.text(j + 0.5, i + 0.5, ("[%.1f]" if inside else "%.1f") % z[i, j], ha="center", va="center",
                        fontsize=7, color="c" if inside else "w")
        ax.set_xticks(np.arange(len(spacings)) + 0.5, ["%g" % d for d in spacings])
        ax.set_yticks(np.arange(len(counts)) + 0.5, ["%g" % n for n in counts])
        ax.set_xlabel("element spacing (wavelengths)")
        ax.set_ylabel("element count")
        ax.set_title("gain model's gap, G_min %g dBi ([..]: the paper's 16-18 dB)" % gain, fontsize=8)
        fig.colorbar(mesh, ax=ax)
    for ax in (axes[1][len(gains):] if gains else []):
        ax.axis("off")
    fig.suptitle("Table II: the learned controller's gain over GPS alignment, and what sets it")
    fig.tight_layout()
    return save(fig, out, "gap_sweep.png", t.name)


def solver_profiles_fig(out):
    """acda compare-solvers: performance and data profiles of the optimisers and of the fitters."""
    t = load(out, "profiles.csv")
    t.need("solvers", "profile", "solver", "x", "fraction")
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
    panels = [("optimizers", "performance", "tau (evaluations / cheapest solver's)"),
              ("optimizers", "data", "budget (simplex gradients: 2 evaluations)"),
              ("fitters", "performance", "tau (iterations / cheapest fitter's)"),
              ("fitters", "data", "budget (simplex gradients: 4 iterations)")]
    for ax, (solvers, profile, label) in zip(axes.flat, panels):
        s = t.where(solvers=solvers, profile=profile)
        for i, name in enumerate(s.unique("solver")):  # 20 colours, then the line style tells them apart
            r = s.where(solver=name)
            ax.step(r.num("x"), r.num("fraction"), where="post", label=name, color=plt.cm.tab20(i % 20),
                    linestyle=("-", "--", ":")[(i // 20) % 3] if i >= 20 else ("-" if i % 2 == 0 else "--"))
        ax.set_xscale("log")
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel(label)
        ax.set_ylabel("fraction of problems solved")
        ax.set_title("%s: %s profile" % (solvers, profile))
        ax.grid(True, which="both", alpha=0.3)
        if len(s):
            ax.legend(fontsize=6, ncol=2)
    fig.suptitle("Solver comparison: Dolan-More performance and More-Wild data profiles (a wrong answer does not solve)")
    fig.tight_layout()
    return save(fig, out, "solver_profiles.png", t.name)


def solver_accuracy_cost_fig(out):
    """acda compare-solvers: accuracy against cost, optimisers and fitters."""
    o = load(out, "optimizers.csv")
    o.need("optimizer", "calls", "evaluations_per_call", "wrong_answers", "failures", "mean_value_shortfall")
    f = load(out, "fitters.csv")
    f.need("fitter", "data", "time_per_update_us", "solver_gain_min_error_dbi", "estimator_gain_min_error_dbi")
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 5))
    solved = 1.0 - (o.num("wrong_answers") + o.num("failures")) / o.num("calls")
    for i, (name, x, y) in enumerate(zip(o.values("optimizer"), o.num("evaluations_per_call"), solved)):
        a.semilogx(x, y, "o", color=plt.cm.tab20(i % 20))
        a.annotate(name, (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
    a.set_xlabel("evaluations per call")
    a.set_ylabel("fraction of calls within the tolerance of the reference")
    a.set_ylim(-0.02, 1.05)
    a.set_title("policy optimisers: accuracy against cost")
    a.grid(True, which="both", alpha=0.3)
    markers = "osd^v<>p*h"
    for i, data in enumerate(f.unique("data")):
        s = f.where(data=data)
        b.loglog(s.num("time_per_update_us"), np.maximum(s.num("solver_gain_min_error_dbi"), 1e-6),
                 markers[i % len(markers)], label=data)
        for name, x, y in zip(s.values("fitter"), s.num("time_per_update_us"), s.num("solver_gain_min_error_dbi")):
            b.annotate(name, (x, max(y, 1e-6)), fontsize=5, xytext=(2, 2), textcoords="offset points")
    b.set_xlabel("us per update")
    b.set_ylabel("solver error of G_min: |estimate - least-squares minimum| (dB)")
    b.set_title("environment fitters: the solver's error against cost\n(the estimator's own error is apart: fitters.csv)")
    b.grid(True, which="both", alpha=0.3)
    b.legend(fontsize=6)
    fig.suptitle("Solver comparison: accuracy against cost")
    fig.tight_layout()
    return save(fig, out, "solver_accuracy_cost.png", o.name)


def network_fig(out):
    """The swarm of `acda network`: every link's RSSI over time (a row per link, coloured), per predictor, and
    the worst link's against the threshold."""
    t = load(out, "network_links.csv")
    t.need("predictor", "step", "time_s", "uav_a", "uav_b", "rssi_true_dbm", "threshold_dbm")
    predictors = t.unique("predictor")
    if not predictors:
        raise Malformed("network_links.csv has no rows")
    threshold = t.num("threshold_dbm")[0]
    first = t.where(predictor=predictors[0])
    times = sorted(set(first.num("time_s")))
    links = sorted(set(zip(first.num("uav_a").astype(int), first.num("uav_b").astype(int))))
    row_of = {link: i for i, link in enumerate(links)}
    grids = []
    for p in predictors:
        s = t.where(predictor=p)
        grid = np.full((len(links), len(times)), np.nan)
        column = {time: j for j, time in enumerate(times)}
        for a, b, time, rssi in zip(s.num("uav_a").astype(int), s.num("uav_b").astype(int), s.num("time_s"),
                                    s.num("rssi_true_dbm")):
            grid[row_of[(a, b)], column[time]] = rssi
        grids.append(grid)
    low = min(np.nanpercentile(g, 2) for g in grids)
    high = max(np.nanmax(g) for g in grids)
    fig, axes = plt.subplots(2, len(predictors), figsize=(4.2 * len(predictors), 7.0), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 1.4]})
    for ax, worst_ax, p, grid in zip(axes[0], axes[1], predictors, grids):
        image = ax.imshow(grid, aspect="auto", interpolation="nearest", cmap="viridis", vmin=low, vmax=high,
                          extent=(times[0], times[-1], len(links) - 0.5, -0.5))
        ax.set_title(p)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("link (pair of UAVs)")
        if len(links) <= 12:
            ax.set_yticks(range(len(links)))
            ax.set_yticklabels(["%d-%d" % link for link in links], fontsize=7)
        fig.colorbar(image, ax=ax, label="noise-free RSSI (dBm)")
        worst_ax.plot(times, np.nanmin(grid, axis=0), color="tab:red", label="worst link")
        worst_ax.plot(times, np.nanmedian(grid, axis=0), color="tab:blue", label="median link")
        worst_ax.axhline(threshold, color="0.4", linestyle=":", label="link up at %g dBm" % threshold)
        worst_ax.set_xlabel("time (s)")
        worst_ax.set_ylabel("RSSI (dBm)")
        worst_ax.grid(True, alpha=0.3)
        worst_ax.legend(fontsize=7)
    fig.suptitle("Links over time, first seed (%d links)" % len(links))
    fig.tight_layout()
    return save(fig, out, "network_links.png")


# --------------------------------------------------------------------------------------------------------------

FIGURES = [
    ("fig4_trajectories.png", fig4),
    ("fig5_learned_parameters.png", fig5),
    ("fig6_headings_gps.png", fig6),
    ("fig7_trajectories_control.png", fig7),
    ("fig8_headings_denied.png", fig8),
    ("fig9_errors.png", fig9),
    ("fig10_trajectories_10min.png", fig10),
    ("table3_intention.png", table3_fig),
    ("uq_error_vs_evaluations.png", uq_fig),
    ("fusion_gain.png", fusion_fig),
    ("gap_sweep.png", gap_fig),
    ("solver_profiles.png", solver_profiles_fig),
    ("solver_accuracy_cost.png", solver_accuracy_cost_fig),
    ("network_links.png", network_fig),
]


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__ if len(argv) == 2 else USAGE, file=(sys.stdout if len(argv) == 2 else sys.stderr))
        return 0 if len(argv) == 2 else 2
    out = argv[1]
    global np, plt
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print("plot_figures.py: cannot import numpy/matplotlib (%s); install Debian's python3-matplotlib: "
              "sudo apt-get install python3-matplotlib" % e, file=sys.stderr)
        return 3
    if not os.path.isdir(out):
        print("plot_figures.py: %s is not a directory; %s" % (out, USAGE), file=sys.stderr)
        return 2
    plt.rcParams.update({"font.size": 9, "axes.titlesize": 10, "figure.titlesize": 12})
    start = time.monotonic()
    written, skipped, failed = 0, 0, 0
    for name, make in FIGURES:
        try:
            make(out)
            written += 1
        except Missing as e:
            print("skipped %s: %s" % (name, e))
            skipped += 1
        except Malformed as e:
            print("failed %s: %s" % (name, e))
            failed += 1
        finally:
            plt.close("all")
    print("plot_figures.py: %d written, %d skipped (input missing), %d failed, %.1f s -> %s"
          % (written, skipped, failed, time.monotonic() - start, os.path.join(out, "figures")))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
