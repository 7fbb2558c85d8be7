"""A solver's refusal said in the explorer page's words: what happened, and what the user
can do there.

The solvers' errors end with advice in the Python API's words (``pass mode='any'``,
``respect_limits=False``, ``check_singularity=False``); ``rsrkit.cli.advice`` says the
same advice for the command line. Here each kind of refusal is said once for the page:
a one-line summary, the page control that does what the API advice says (the "assembly
mode: any" and "respect joint limits" toggles), and the full error kept as the details.
The rule for each error class lives in ``_RULES``, most specific class first.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from ...errors import (
    AssemblyModeError,
    ConvergenceError,
    JointLimitError,
    LimitError,
    ParameterError,
    RsrkitError,
    SingularityError,
    UnknownNameError,
    UnreachableError,
)

__all__ = [
    "ANY_MODE",
    "LIMITS",
    "SINGULAR_MEANING",
    "Refusal",
    "for_page",
    "singularity_note",
]

#: The page's toggles that do what the API advice says.
ANY_MODE = "any_mode"
LIMITS = "limits"

#: What each singularity flag of the analysis means, in the page's words.
SINGULAR_MEANING = {
    "constraint": "the loops' Jacobian loses rank (the loop constraints are "
    "dependent, and the loops may let the mechanism move)",
    "forward": "the passive block loses rank (with the motors held, the passive "
    "joints are not held: the forward kinematics may branch)",
    "inverse": "the end effector's velocity map loses rank (some motor motion "
    "leaves the end effector still)",
}


def singularity_note(
    band: str,
    kinds: tuple[str, ...],
    ratio: float,
    threshold: float,
    *,
    at_home: bool,
    near_factor: float,
    moving: tuple[str, ...] = (),
) -> str:
    """A ``near`` or ``singular`` band of the analysis in the page's words: what it means,
    whether the pose is the robot's own home, and what the user can do (empty when
    ``regular``).

    Args:
        band: ``regular``, ``near`` or ``singular``.
        kinds: the measures flagged (``constraint``, ``forward``, ``inverse``).
        ratio: the smallest of their ratios sigma_r / generic sigma_1.
        threshold: the model's singularity threshold (its ``singular_rcond``).
        near_factor: ``near`` is a ratio below ``near_factor * threshold``.
        at_home: the pose is the robot's home (its model's own pose).
        moving: the joints of the nearly lost motions, smallest singular value first.
    """
    if band == "regular" or not kinds:
        return ""
    which = "; ".join(f"{k}: {SINGULAR_MEANING[k]}" for k in kinds)
    if band == "singular":
        said = (
            f"Singular ({', '.join(kinds)}): the smallest ratio is {ratio:.1e}, below this "
            f"model's threshold {threshold:.0e} ({which})."
        )
    else:
        said = (
            f"Near a singularity ({', '.join(kinds)}): the smallest ratio is {ratio:.1e}, "
            f"within a factor {near_factor:.0f} of this model's threshold {threshold:.0e} "
            f"(at the singularity itself, {which})."
        )
    if moving:
        said += f" The joints in the near-singular motion: {', '.join(moving)}."
    if at_home:
        return (
            f"{said} This is the robot's home, the pose its model gives: the flag comes "
            "with the model, not from a request. Move the motors to see whether it lifts; "
            "if it stays at every pose, the model is built this way, and the explorer "
            "goes on solving (it refuses a pose only below the threshold)."
        )
    if band == "singular":
        return f"{said} Move the motors back a little to leave it."
    return f"{said} The solver refuses a pose only below the threshold; move away to lift it."


@dataclass(frozen=True)
class Refusal:
    """A refusal for the page.

    Attributes:
        summary: what happened and what to do, in the page's words (one or two sentences).
        actions: the page's toggles that would let the request through (``any_mode``,
            ``limits``); offered only when the session has them.
        details: the full error, ``ErrorClass: message``.
    """

    summary: str
    actions: tuple[str, ...]
    details: str


def _angle(value: float, prismatic: bool) -> str:
    return f"{1000.0 * value:.2f} mm" if prismatic else f"{math.degrees(value):.2f}°"


def for_page(
    exc: RsrkitError, request: str, *, any_mode: bool, limits: bool, prismatic=frozenset()
) -> Refusal:
    """``exc`` (refusing a ``motors``, ``task`` or ``target`` request) for the page.

    Args:
        any_mode: the session follows any assembly mode already (the toggle is on).
        limits: the session respects the joint limits (the toggle is on).
        prismatic: names of the prismatic joints (their values shown in mm, others in
            degrees).
    """
    details = f"{type(exc).__name__}: {exc}"
    for kind, rule in _RULES:
        if isinstance(exc, kind):
            summary, actions = rule(exc, request, any_mode, limits, prismatic)
            return Refusal(summary, actions, details)
    return Refusal(f"Refused: {_first_clause(str(exc))}.", (), details)


def _first_clause(text: str) -> str:
    return text.split(" (", 1)[0].split("; ", 1)[0].rstrip(".")


def _joint_limit(exc: JointLimitError, _request, _any, limits, prismatic):
    value = _angle(exc.value, exc.joint in prismatic)
    low, high = (_angle(v, exc.joint in prismatic) for v in (exc.lower, exc.upper))
    summary = (
        f"The loops close there only with joint {exc.joint} at {value}, outside its "
        f"limits [{low}, {high}]."
    )
    if limits:
        return f"{summary} Untick \u201crespect joint limits\u201d to go there anyway.", (LIMITS,)
    return summary, ()


def _motor_limit(exc: LimitError, _request, _any, limits, prismatic):
    value = _angle(exc.value, exc.joint in prismatic)
    low, high = (_angle(v, exc.joint in prismatic) for v in (exc.lower, exc.upper))
    summary = f"Motor {exc.joint} at {value} is outside its limits [{low}, {high}]."
    if limits:
        return f"{summary} Untick \u201crespect joint limits\u201d to go there anyway.", (LIMITS,)
    return summary, ()


def _assembly_mode(exc: AssemblyModeError, _request, any_mode, _limits, _prismatic):
    if exc.requested == "branch":
        summary = (
            "These values close the loops only on another branch than the one the view "
            "follows (no path from the current pose stays on it)."
        )
    else:
        summary = (
            f"These values close the loops only in the {exc.reached} assembly mode, not "
            f"the {exc.requested} one the view follows."
        )
    if not any_mode:
        return f"{summary} Tick \u201cassembly mode: any\u201d to follow it there.", (ANY_MODE,)
    return summary, ()


def _singular(_exc, request, _any, _limits, _prismatic):
    what = "motors" if request == "motors" else "target"
    return (
        f"The pose at these {what} is singular: the motors no longer hold the passive "
        "joints. Move back a little (the conditioning readout shows how near the "
        "singularity is).",
        (),
    )


def _unreachable(_exc, request, _any, _limits, _prismatic):
    if request == "task":
        return (
            "The top platform cannot reach that height and tilt. Move the task slider back "
            "towards the current pose.",
            (),
        )
    return (
        "That target is out of reach. Choose one nearer the frame's current place.",
        (),
    )


def _convergence(_exc, request, _any, _limits, _prismatic):
    if request == "motors":
        return (
            "The loops do not close at these motor values (outside the workspace, or too "
            "far from the current pose). Move the slider back, or in smaller steps.",
            (),
        )
    return ("The solver found no closed pose for this request. Try a nearer one.", ())


def _parameter(exc, _request, _any, _limits, _prismatic):
    return (f"Refused: {_first_clause(str(exc))}.", ())


#: (error class, rule), most specific class first.
#: (error class, its rule): the rule is called only with an instance of its class.
_RULES: tuple[tuple[type[RsrkitError], Callable[..., tuple[str, tuple[str, ...]]]], ...] = (
    (JointLimitError, _joint_limit),
    (LimitError, _motor_limit),
    (AssemblyModeError, _assembly_mode),
    (SingularityError, _singular),
    (UnreachableError, _unreachable),
    (ConvergenceError, _convergence),
    (ParameterError, _parameter),
    (UnknownNameError, _parameter),
)
