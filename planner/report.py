"""Plots of optimizer and planner results (matplotlib, headless Agg backend)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from planner.optimizer import OptimizerResult


def plot_history(result: OptimizerResult, path: str | Path, limb: str = "right_foot") -> Path:
    """The paper's Fig. 3: BRLV norm per iteration (left) and ``limb``'s elements above 1.0.

    The right panel plots, for every BRLV element of ``limb`` (chain torques, force, moment)
    that exceeds 1.0 in some iteration, its absolute value over the iterations.
    """
    path = Path(path)
    hist = result.history
    its = [h.iteration for h in hist]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
    ax1.plot(its, [h.brlv_norm for h in hist], "o-", label="BRLV norm")
    ax1.plot(its, [h.brlv_max for h in hist], "s--", label="max |BRLV|")
    ax1.axhline(1.0, color="k", lw=0.8, ls=":")
    for h in hist:
        if h.feasible:
            ax1.axvline(h.iteration, color="g", alpha=0.12, lw=6)
    ax1.set_xlabel("iteration")
    ax1.set_ylabel("[-]")
    ax1.set_title("BRLV per iteration (green: feasible)")
    ax1.legend()
    series: dict[str, list[float]] = {}
    for k, h in enumerate(hist):
        for who, comp, v in h.above_one:
            if who in (limb, "joint"):
                series.setdefault(comp, [np.nan] * len(hist))[k] = abs(v)
    if series:
        for comp, vals in sorted(series.items()):
            ax2.plot(its, vals, "o-", label=comp)
        ax2.legend(fontsize=7)
    else:
        ax2.text(0.5, 0.5, "no element above 1.0", ha="center", transform=ax2.transAxes)
    ax2.axhline(1.0, color="k", lw=0.8, ls=":")
    ax2.set_xlabel("iteration")
    ax2.set_title(f"|BRLV| elements > 1.0 ({limb} and joints)")
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_plan_brlv(plan, path: str | Path) -> Path:
    """The paper's Fig. 6: ``max |BRLV_i|`` of every limb over the plan's states.

    A limb's value is the largest absolute element of its BRLV (chain torques, and force and
    moment while in contact); the dotted line is the limit 1.
    """
    path = Path(path)
    fig, ax = plt.subplots(figsize=(10, 3.6), constrained_layout=True)
    xs = np.arange(len(plan.states))
    for limb in plan.robot.limbs:
        ax.plot(xs, [s.brlv.limbs[limb].max_abs for s in plan.states], "o-", ms=3, label=limb)
    ax.axhline(1.0, color="k", lw=0.8, ls=":")
    ax.set_xticks(xs, [s.phase[0] for s in plan.states], fontsize=7)
    ax.set_xlabel("state (i initial, r remove/reach, s suspend)")
    ax.set_ylabel("max |BRLV_i| [-]")
    ax.set_title(f"{plan.robot.name} on {plan.scene_name}: BRLV per limb over {len(xs)} states")
    ax.legend(fontsize=7, ncols=4)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_execution(robot, segments, path: str | Path) -> Path:
    """Planned vs. measured loads of an executed plan (``planner.playback`` segments).

    Top: the measured ``max |BRLV|`` in PyBullet over the executed time (segments end to end,
    each starting from its planned first key pose) with the planned key poses' ``max |BRLV|``
    at the segment ends (markers). Bottom: the measured ``max_j |tau_j| / tau_inst,j`` per
    sample (``tau_inst`` = tau_max / 0.7, the executor's motor limit).
    Segments that could not be built are skipped.
    """
    path = Path(path)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True, constrained_layout=True)
    from planner.connector import instantaneous_robot

    tau_inst = np.asarray(instantaneous_robot(robot).tau_max)
    t0 = 0.0
    for k, seg in enumerate(segments):
        rep = seg.report
        if rep is None:
            continue
        moving = rep.times >= 0
        t = t0 + rep.times[moving]
        color = "tab:green" if seg.success else "tab:red"
        ax1.plot(t, rep.brlv_max[moving], color=color, lw=1)
        ax1.plot([t0, t0 + seg.duration], seg.planned_brlv, "ko", ms=4)
        if rep.tau.size:
            ratio = np.max(np.abs(rep.tau[moving]) / tau_inst, axis=1)
            ax2.plot(t, ratio, color=color, lw=1)
        ax1.axvline(t0, color="0.8", lw=0.6)
        ax1.text(t0, 1.02, f"{k}", fontsize=6, transform=ax1.get_xaxis_transform())
        t0 += seg.duration
    ax1.axhline(1.0, color="k", lw=0.8, ls=":")
    ax1.set_ylabel("max |BRLV| [-]")
    ax1.set_title("measured in PyBullet (lines; red: segment failed) vs. planned key poses (dots)")
    ax2.axhline(1.0, color="k", lw=0.8, ls=":")
    ax2.set_ylabel("max |tau_j| / tau_inst,j [-]")
    ax2.set_xlabel("executed time [s]")
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
