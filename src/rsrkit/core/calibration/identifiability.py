"""Identifiability: which parameter combinations the identification Jacobian cannot see.

The Jacobian's columns are scaled to unit norm (so metres and radians compare), its
singular values taken relative to the largest; each right singular vector below
``rcond`` is a combination the data do not determine, and the parameters that carry it
(at least a tenth of its largest entry) are named together, overlapping groups merged.
A column whose effect is below ``rcond`` of the largest one's (per metre, or per radian
at the model's size) is a group of its own: the measured frame does not feel it at all.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ...errors import UnidentifiableError

__all__ = ["Identifiability", "identifiability", "refuse"]

#: Share of a null direction above which a parameter belongs to its group.
GROUP_SHARE = 0.1


def _groups(
    vt: np.ndarray, null: np.ndarray, names: tuple[str, ...]
) -> tuple[tuple[str, ...], ...]:
    """Parameter groups of the null directions (rows of vt), overlapping ones merged."""
    sets: list[set[int]] = []
    for k in null:
        v = np.abs(vt[k]) / np.abs(vt[k]).max()
        members = set(int(i) for i in np.flatnonzero(v >= GROUP_SHARE))
        for s in [s for s in sets if s & members]:
            members |= s
            sets.remove(s)
        sets.append(members)
    return tuple(tuple(names[i] for i in sorted(s)) for s in sorted(sets, key=min))


class Identifiability(NamedTuple):
    singular: np.ndarray  # of the column-scaled Jacobian, unseen columns zeroed
    relative: np.ndarray  # singular / its largest
    groups: tuple[tuple[str, ...], ...]
    norms: np.ndarray  # column norms of the Jacobian
    vt: np.ndarray  # right singular vectors (rows)
    null: np.ndarray  # rows of vt the data do not see


def identifiability(jac: np.ndarray, names, units: np.ndarray, rcond: float) -> Identifiability:
    """The singular values and vectors of the column-scaled Jacobian, and the groups of
    parameters its null directions name. A column whose effect (per metre, or per radian at the
    model's size ``units``) is below ``rcond`` of the largest one's is a group of its own:
    the data do not see that parameter (its scaled column would be rounding noise)."""
    norms = np.linalg.norm(jac, axis=0)
    effect = norms / units
    dead = (
        np.flatnonzero(effect <= rcond * effect.max())
        if effect.max() > 0
        else np.arange(norms.size)
    )
    safe = np.where(norms > 0.0, norms, 1.0)
    scaled = jac / safe
    scaled[:, dead] = 0.0
    _, s, vt = np.linalg.svd(scaled, full_matrices=False)
    relative = s / s[0] if s.size and s[0] > 0 else np.zeros_like(s)
    null = np.flatnonzero(relative < rcond)
    seen = np.ones(norms.size, dtype=bool)
    seen[dead] = False
    # null directions of the seen parameters (the dead ones have null directions of their own)
    live = np.array([k for k in null if np.abs(vt[k][seen]).sum() > 0.5], dtype=int)
    groups = [tuple(n for n in g if seen[names.index(n)]) for g in _groups(vt, live, names)]
    groups = [g for g in groups if g] + [(names[i],) for i in dead]
    return Identifiability(s, relative, tuple(groups), norms, vt, null)


def refuse(cl, groups, relative, rcond: float) -> None:
    shown = "; ".join("{" + ", ".join(g) + "}" for g in groups)
    raise UnidentifiableError(
        f"calibration of {cl.name}: the measurements cannot tell these parameters apart: "
        f"{shown} (singular values of the scaled identification Jacobian below {rcond:g} of "
        "the largest); leave one parameter of each group out, measure more varied poses, or "
        "fit only what the data determine (unidentifiable='project', --project)",
        groups,
        tuple(float(v) for v in relative),
    )
