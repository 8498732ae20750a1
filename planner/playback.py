"""Playing key-pose sequences in PyBullet: connect, time and execute consecutive key poses.

For each pair of consecutive key poses ``(a, b)`` of a plan: the collision-free whole-body
path (:func:`planner.connector.connect`), its feasible duration window under the
instantaneous and 3 s average torque limits (:func:`planner.connector.segment_timing`), and
its execution in PyBullet (:class:`planner.executor.Executor`) at the window's middle (or at
``fallback_duration`` [s] when no window exists, so that PyBullet shows what happens). Each
segment starts from its planned first configuration (the executor resets the robot, its
grasps and collision filters), so a segment's failure does not hide the next one's result.
A segment succeeds when it has a window and its execution has no fall, no lost grasp, no
contact slipping ``slip_limit`` or more and its swing limb at its target at the end (a hand's
grasp made).

The duration window is searched with the contact wrenches of the BRLV QP under the
instantaneous limits; for a transition without a window that way, with wrenches within the
sustainable ``tau_max`` where they exist (``sustained`` timing of
:func:`~planner.connector.time_trajectory`: that QP lets torques reach 1.43 ``tau_max`` where
a distribution within ``tau_max`` exists, and the 3 s average then fails at every duration;
but its distributions execute better in PyBullet, so it stays the first choice). A segment
timed that way is executed near the short end of its window, ``(1 + sustained_margin)
t_min``: its joints sit at ``tau_max`` along the whole motion and the executor's feedback
saturates there, so the contacts' slip grows with the duration (step ladder, torque scale
0.6, CoP half size 3.5 cm, a left-hand swing on a one-hand stance, window [2.28, 8.0] s: left
foot slip 19.4 mm at 2.3 s, 19.7 mm at 2.4 s, 22 mm and the grasp missed by 41 mm at 3.5 s, a
fall at the window's middle 5.14 s).

A remove whose limb lifts off and that has no window either way (or whose joint spline goes
deeper than :data:`~planner.connector.SPLINE_PENETRATION` into a body between its IK samples)
is connected again
(:func:`~planner.connector.lift_off_retry`: the lift-off beyond the end key pose's CoM where
it holds within ``tau_max``, the CoM height after it a smoothstep; else the lift-off at the
end key pose's CoM with 41 IK samples), refusing paths that move a joint more than
:data:`~planner.connector.RETRY_MAX_JOINT_STEP` between two IK samples or whose joint spline
goes deeper than :data:`~planner.connector.SPLINE_PENETRATION` into a body or the robot
between them (:func:`~planner.connector.path_defect`), as the sequencer's ``connect_check``
does. Measured on Talos' step-ladder plan at 1.0 x with the ladder at
0.35 m, segment 21 (the left foot leaving step 1): the second try's path jumps 1.34 rad
(``arm_left_2_joint``) between two samples, and the spline between them puts the head
48.6 mm into the right rail; PyBullet's head hits the rail with ~2 kN at 4.47 s, the left
grasp's constraint saturates at its 156 N, the grasp is lost at 4.55 s and the robot falls
at 5.2 s (the same trajectory executes with only the head-rail collision filtered out of
PyBullet). The third try jumps 0.29 rad at most, its window is [6.81, 8.0] s and it
executes (7.15 s: slip 2.0-2.2 mm, peak 0.93 of the instantaneous limit, 3 s mean
0.97-0.98 ``tau_max``): that plan executes 27 of 27 segments (segments 0-20 bit for bit as
with the second try alone; 22-26 with the same outcomes, PyBullet's state carrying over from
segment 21: segment 25's slip 8.8 instead of 9.0 mm). No other segment of that plan reaches
these tries; the 0.6 x plan's two foot removes and the car entry's left-foot remove
(without ``connect_check``) reach them and get no window from either.

``connect_options`` are passed to :func:`~planner.connector.connect` (e.g. its
``approach_distance``); the defaults are the connector's (with ``connect_options``, no second
try).

Used by :mod:`brlv_gym` (``execute="pybullet"``) and ``brlv-plan --execute``.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from planner.connector import (
    RETRY_MAX_JOINT_STEP,
    SPLINE_PENETRATION,
    MotionPath,
    TimedPath,
    TimingResult,
    connect,
    lift_off_retry,
    path_defect,
    segment_timing,
    time_trajectory,
    transition_key,
)
from planner.exceptions import InvalidInput, PlannerError
from planner.executor import ExecutionReport, Executor
from planner.robot import Robot
from planner.state import RobotState


@dataclass(frozen=True)
class SegmentResult:
    """One executed segment between two key poses.

    Attributes:
        start_phase, end_phase: phases of the two key poses (e.g. ``"reach" -> "suspend"``).
        limb: the limb moved by the transition (``end``'s target limb).
        window: feasible duration window ``(t_min, t_max)`` [s], ``None`` if none exists.
        duration: duration executed [s].
        success: timed feasibly and executed without fall, lost grasp or excess slip.
        reason: what failed ("" on success).
        planned_brlv: ``max |BRLV|`` of the start and end key poses [-].
        report: the executor's report (``None`` if the path could not be built).
        path: the whole-body path (``None`` if it could not be built).
        timing: the duration search on it (``None`` if the path could not be built).
        spline_clearance: the smallest distance [m] of the path's joint spline between
            its IK samples to the bodies and the robot itself
            (:meth:`~planner.connector.MotionPath.spline_clearance`; negative: the executed
            path goes into a body there), ``None`` without a path.
    """

    start_phase: str
    end_phase: str
    limb: str | None
    window: tuple[float, float] | None
    duration: float
    success: bool
    reason: str
    planned_brlv: tuple[float, float] = (0.0, 0.0)
    report: ExecutionReport | None = field(default=None, repr=False)
    path: MotionPath | None = field(default=None, repr=False)
    timing: TimingResult | None = field(default=None, repr=False)
    spline_clearance: float | None = None

    def to_dict(self) -> dict:
        """Plain data (the executor report without its time series)."""
        return {
            "transition": f"{self.start_phase}->{self.end_phase}",
            "limb": self.limb,
            "window": list(self.window) if self.window else None,
            "duration": self.duration,
            "success": self.success,
            "reason": self.reason,
            "planned_brlv": list(self.planned_brlv),
            "spline_clearance": self.spline_clearance,
            "execution": self.report.to_dict(series=False) if self.report else None,
        }


def execute_segment(
    executor: Executor,
    robot: Robot,
    a: RobotState,
    b: RobotState,
    bodies: Sequence = (),
    *,
    fallback_duration: float = 2.0,
    dt: float = 0.01,
    slip_limit: float = 0.02,
    connect_options: Mapping | None = None,
    sustained_margin: float = 0.05,
    timed: TimedPath | None = None,
) -> SegmentResult:
    """Connect, time and execute the motion from key pose ``a`` to ``b`` (module docstring).

    Args:
        executor: the PyBullet executor (its world holds ``bodies``).
        robot: robot profile.
        a, b: consecutive key poses.
        bodies: scene bodies.
        fallback_duration: duration [s] executed when no timing window exists.
        dt: sample spacing [s] of the timed trajectory.
        slip_limit: largest contact slip [m] of a successful execution.
        connect_options: keyword arguments of :func:`~planner.connector.connect`.
        sustained_margin: a segment timed with the ``sustained`` fallback (module docstring)
            is executed at ``(1 + sustained_margin) t_min`` (or the window's middle if
            shorter) [-].
        timed: this transition already connected and timed with the connector's defaults
            (:class:`~planner.connector.TimedPath`, the sequencer's ``connect_check``):
            used instead of connecting and timing it again. It cannot be combined with
            ``connect_options`` (its path was made without them).

    Raises:
        InvalidInput: both ``timed`` and ``connect_options`` are given.
    """
    if timed is not None:
        _no_connect_options(connect_options)  # before reading the states
    planned = (float(a.brlv_max), float(b.brlv_max))
    if timed is not None:
        path, timing, sustained = timed.path, timed.timing, timed.sustained
    else:
        try:
            path = connect(robot, a, b, bodies, **dict(connect_options or {}))
        except PlannerError as e:
            msg = f"connect: {e}"
            return SegmentResult(a.phase, b.phase, b.target_limb, None, 0.0, False, msg, planned)
        timing, sustained = segment_timing(robot, path)
        # a lifted remove without a window, or whose spline goes into a body: more tries
        if (
            path.lifted
            and not connect_options
            and (
                not timing.feasible or path_defect(path, bodies, max_penetration=SPLINE_PENETRATION)
            )
        ):
            again = lift_off_retry(
                robot, a, b, bodies, path, RETRY_MAX_JOINT_STEP, SPLINE_PENETRATION
            )
            if again is not None:
                path, timing, sustained = again
    window = (float(timing.t_min), float(timing.t_max)) if timing.feasible else None
    duration = 0.5 * (window[0] + window[1]) if window else float(fallback_duration)
    if sustained:  # its joints sit at tau_max all along: as short as the window allows
        duration = min(duration, (1.0 + sustained_margin) * window[0])
    traj = time_trajectory(robot, path, duration, dt=dt, sustained=sustained)
    report = executor.execute(traj, slip_limit=slip_limit)
    ok = window is not None and report.success
    reason = "" if ok else (_no_window(timing) if window is None else report.reason)
    gap = path.spline_clearance(bodies).value
    return SegmentResult(
        a.phase, b.phase, b.target_limb, window, duration, ok, reason, planned, report, path,
        timing, None if not np.isfinite(gap) else float(gap),
    )  # fmt: skip


def _no_connect_options(connect_options: Mapping | None) -> None:
    """Stored connections were made with the connector's defaults: no ``connect_options``.

    Raises:
        InvalidInput: ``connect_options`` is not empty.
    """
    if connect_options:
        raise InvalidInput(
            "connect_options",
            dict(connect_options),
            "a stored connection was made with the connector's defaults; pass one or the other",
        )


def _no_window(timing: TimingResult) -> str:
    """``"no feasible duration"`` with what binds at the longest duration tried (the most
    quasi-static one): e.g. ``"... (8.00 s: instantaneous 1.59 leg_right_3_joint)"``."""
    p = max(timing.peaks, key=lambda x: x.duration)
    if not p.contact_ok:
        what = "no wrenches within the contact limits"
    elif p.instantaneous > p.average:
        what = f"instantaneous {p.instantaneous:.2f} {p.joint_instantaneous}"
    else:
        what = f"3 s average {p.average:.2f} {p.joint_average}"
    return f"no feasible duration ({p.duration:.2f} s: {what})"


def execute_states(
    executor: Executor,
    robot: Robot,
    states: Sequence[RobotState],
    bodies: Sequence = (),
    *,
    stop_on_failure: bool = False,
    connections: Mapping[tuple, TimedPath] | None = None,
    **kwargs,
) -> tuple[SegmentResult, ...]:
    """:func:`execute_segment` on every consecutive pair of ``states``; a transition found in
    ``connections`` (:attr:`planner.sequencer.PlanResult.connections`, keyed by
    :func:`~planner.connector.transition_key`) is executed on its stored path and window.

    Raises:
        InvalidInput: ``connections`` and ``connect_options`` are both given.
    """
    if connections:  # before executing anything, not at the first stored transition
        _no_connect_options(kwargs.get("connect_options"))
    out = []
    connections = connections or {}
    for a, b in itertools.pairwise(states):
        timed = connections.get(transition_key(a, b))
        seg = execute_segment(executor, robot, a, b, bodies, timed=timed, **kwargs)
        out.append(seg)
        if stop_on_failure and not seg.success:
            break
    return tuple(out)


__all__ = ["SegmentResult", "execute_segment", "execute_states"]
