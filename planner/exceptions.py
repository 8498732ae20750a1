"""Exception types of the planner.

Every exception says what failed and keeps the evidence (the problem, the offending name or
value) as attributes, so that a failure can be investigated after the fact.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any


class PlannerError(Exception):
    """Base class of every error raised by the planner."""


class NameNotFound(PlannerError, KeyError):
    """A name was asked for that is not among the valid ones (which the message lists).

    Attributes:
        name: the unknown name.
        valid: the valid names.
    """

    kind = "name"

    def __init__(self, name: str, valid: Iterable[str]):
        self.name = name
        self.valid = tuple(valid)
        super().__init__(
            f"unknown {self.kind} {name!r}; valid {self.kind}s: {', '.join(self.valid)}"
        )

    def __str__(self) -> str:  # KeyError would quote the message
        return self.args[0]

    def __reduce__(self):  # pickling (a worker process's error) rebuilds from the fields
        return type(self), (self.name, self.valid), self.__dict__


class RobotNotFound(NameNotFound):
    """An unknown robot name was asked for."""

    kind = "robot"


class LimbNotFound(NameNotFound):
    """An unknown limb name was asked for."""

    kind = "limb"


class FrameNotFound(NameNotFound):
    """An unknown frame (URDF link, Pinocchio frame or joint) was asked for."""

    kind = "frame"


class SolverNotFound(PlannerError, ValueError):
    """A QP solver that is unknown or not installed was named."""

    def __init__(self, name: str, available: Iterable[str]):
        self.name = name
        self.available = tuple(available)
        super().__init__(
            f"QP solver {name!r} is not available; installed solvers: {', '.join(self.available)}"
        )

    def __reduce__(self):
        return type(self), (self.name, self.available), self.__dict__


class InvalidInput(PlannerError, ValueError):
    """An argument is malformed: wrong shape, NaN or infinite, out of range."""

    def __init__(self, field: str, value: Any, reason: str):
        self.field = field
        self.value = value
        self.reason = reason
        super().__init__(f"invalid {field}: {reason} (got {value!r})")

    def __reduce__(self):
        return type(self), (self.field, self.value, self.reason), self.__dict__


class NoSolutionFound(PlannerError):
    """A QP had no solution, or its solution failed the residual checks.

    Attributes:
        problem: the ``qpsolvers.Problem`` that was solved, for investigation.
        solution: the ``qpsolvers.Solution`` (may be ``None``).
        reason: what failed.
    """

    def __init__(self, reason: str, problem: Any = None, solution: Any = None):
        self.reason = reason
        self.problem = problem
        self.solution = solution
        super().__init__(reason)


class InfeasibleStance(NoSolutionFound):
    """No contact wrenches hold the robot in static equilibrium within the contact limits."""


class IKNotConverged(PlannerError):
    """Inverse kinematics did not reach its targets.

    Attributes:
        q: the last configuration reached [Pinocchio configuration].
        errors: remaining task errors by task name ([m] for positions, [rad] for rotations).
        iterations: iterations spent.
    """

    def __init__(self, message: str, q: Any = None, errors: dict | None = None, iterations=0):
        self.q = q
        self.errors = dict(errors or {})
        self.iterations = iterations
        super().__init__(message)


class UnreachableContact(IKNotConverged):
    """A contact target lies beyond what the limb can reach."""


class BacktrackingExhausted(PlannerError):
    """The motion sequencer ran out of candidates or budget."""


class FieldError(PlannerError, ValueError):
    """A file or description is malformed at one field.

    Attributes:
        field: the dotted path of the offending field, e.g. ``bodies[3].size``.
        reason: what is wrong with it.
        path: the file it came from (or ``None`` for in-memory data).
    """

    def __init__(self, field: str, reason: str, path: str | None = None):
        self.field = field
        self.reason = reason
        self.path = path
        where = f"{path}: " if path else ""
        super().__init__(f"{where}{field}: {reason}")

    def __reduce__(self):
        return type(self), (self.field, self.reason, self.path), self.__dict__


class SceneError(FieldError):
    """A scene description (YAML file or dict) is malformed."""


class PlanFormatError(FieldError):
    """A plan file (brlv-plan/1) is malformed."""
