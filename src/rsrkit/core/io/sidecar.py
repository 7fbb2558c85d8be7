"""The loop sidecar: ``robot.yaml`` beside ``robot.urdf``.

The format is the "extended URDF" of Gepetto's example-parallel-robots (Batto, De
Matteis, Mansard, 2025), so their loader and ours read the same folder:

    closed_loop: [[frameA, frameB], ...]   # frames brought together by each loop
    type: ['3d', ...]                      # 3d: point coincidence, 6d: frames coincide
    name_mot: [joint, ...]                 # actuated joints

rsrkit adds one key of its own, ``rsrkit``, holding the family's design record
(its parameters) and the designed home configuration; other tools ignore it.

Numbers (``rsrkit._canonical``): the design record holds the parameters exactly as
given (their ``repr`` is the same on every platform, and the folder reproduces its design
bit for bit); the home configuration is computed, and is written on the 1e-12 grid.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ..._canonical import canonical_angle
from ..._validate import brief
from ...errors import ModelFormatError, RsrkitError
from ...limits import MAX_SIDECAR_BYTES, MAX_YAML_DEPTH, MAX_YAML_NODES
from .files import read_bounded

__all__ = [
    "LOOP_TYPES",
    "JointValue",
    "LoopSidecar",
    "parse_sidecar",
    "read_sidecar",
    "safe_yaml",
]


#: A joint's value in robot.yaml: one number, or the joint's Pinocchio coordinates.
JointValue = float | tuple[float, ...]


def _canonical_value(value: JointValue) -> float | list[float]:
    """A joint value on the written grid ([`canonical_angle`][])."""
    if isinstance(value, tuple):
        return [canonical_angle(v) for v in value]
    return canonical_angle(value)


#: Loop types and the constraint each one means.
LOOP_TYPES = ("3d", "6d")


@dataclass(frozen=True)
class LoopSidecar:
    """Contents of a robot.yaml.

    Attributes:
        closed_loop: pairs (frame A, frame B) of frame names, one per loop.
        types: "3d" or "6d" per loop (lower case).
        motors: names of the actuated joints (``name_mot``).
        design: rsrkit's design record (``rsrkit.design``), None for other robots.
        home: designed home configuration, joint name -> value: a number for a
            one-dof joint [rad or m; a continuous joint's angle], the joint's Pinocchio
            coordinates for any other (a spherical joint's quaternion x y z w, a free
            flyer's position [m] and quaternion); None when the file does not give one.
        joint_names, joint_types: URDF joints to replace and by what (``joint_name`` /
            ``joint_type``: SPHERICAL, FIXED, UJOINT_AB; see rsrkit.core.io.replace).
        configurations: named configurations (``configurations`` under the ``rsrkit`` key), name ->
            joint name -> value as in ``home``, the others at neutral: starts the command
            line's ``--home NAME`` closes (the loader puts them in
            ``model.referenceConfigurations``).
        tolerance: the closure tolerance the model needs, relative to its size
            (``tolerance`` under the ``rsrkit`` key; None: the loader's default), e.g. a converted
            example-robot-data robot's.
        singular_rcond: its singularity threshold (``singular_rcond`` under ``rsrkit``; None: the
            default).
        respect_limits: False when the model's own poses leave its URDF limits (under
            ``rsrkit``: a converted cassie_v2's reference pose); None: the loader's choice.
        end_effectors: the frames forward kinematics reports and the DOF analysis takes
            as the platform, last (``end_effectors`` under ``rsrkit``: a converted
            example robot's, e.g. Cassie's feet); empty: the loader's rule.
    """

    closed_loop: tuple[tuple[str, str], ...]
    types: tuple[str, ...]
    motors: tuple[str, ...]
    design: dict | None = None
    home: Mapping[str, JointValue] | None = field(default=None)
    joint_names: tuple[str, ...] = ()
    joint_types: tuple[str, ...] = ()
    configurations: Mapping[str, Mapping[str, JointValue]] = field(default_factory=dict)
    tolerance: float | None = None
    singular_rcond: float | None = None
    respect_limits: bool | None = None
    end_effectors: tuple[str, ...] = ()

    def to_yaml(self) -> str:
        """The YAML text, deterministic (same sidecar, same bytes)."""
        lines = [
            "closed_loop: " + _flow([list(p) for p in self.closed_loop]),
            "type: " + _flow(list(self.types)),
            "name_mot: " + _flow(list(self.motors)),
        ]
        if self.joint_names:
            lines.append("joint_name: " + _flow(list(self.joint_names)))
            lines.append("joint_type: " + _flow(list(self.joint_types)))
        text = "\n".join(lines) + "\n"
        extra = {}
        if self.design is not None:
            extra["design"] = _exact(self.design)
        if self.home is not None:
            extra["home"] = {k: _canonical_value(v) for k, v in self.home.items()}
        for key in ("tolerance", "singular_rcond"):
            value = getattr(self, key)
            if value is not None:
                extra[key] = float(f"{value:.12g}")
        if self.respect_limits is not None:
            extra["respect_limits"] = bool(self.respect_limits)
        if self.end_effectors:
            extra["end_effectors"] = list(self.end_effectors)
        if self.configurations:
            extra["configurations"] = {
                name: {k: _canonical_value(v) for k, v in values.items()}
                for name, values in self.configurations.items()
            }
        if extra:
            text += yaml.safe_dump({"rsrkit": extra}, sort_keys=False, default_flow_style=False)
        return text


def _exact(value):
    """The design record as given, floats exact, -0 written as 0."""
    if isinstance(value, dict):
        return {k: _exact(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_exact(v) for v in value]
    if isinstance(value, float):
        return float(value) + 0.0  # -0.0 + 0.0 is +0.0; every other float is unchanged
    return value


def _yaml_problem(exc: yaml.YAMLError) -> str:
    """PyYAML's error in one line: the problem, where it is, and what it was parsing."""
    problem = getattr(exc, "problem", None)
    mark = getattr(exc, "problem_mark", None)
    if problem is None or mark is None:
        return " ".join(str(exc).split())
    text = f"{problem} at line {mark.line + 1}, column {mark.column + 1}"
    context = getattr(exc, "context", None)
    return f"{text} ({context})" if context else text


def _flow_depth(text: str) -> int:
    """Deepest nesting of flow brackets ([ and {) outside quotes and comments, in one pass:
    PyYAML's scanner is quadratic in that depth, so it is checked before PyYAML runs."""
    depth = deepest = 0
    quote = ""
    comment = False
    for ch in text:
        if comment:
            comment = ch != "\n"
        elif quote:
            quote = "" if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch == "#":
            comment = True
        elif ch in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif ch in "]}":
            depth = max(depth - 1, 0)
    return deepest


def safe_yaml(text: str, source: str):
    """``yaml.safe_load`` that refuses aliases (an alias bomb expands a few hundred bytes
    into gigabytes of messages), nesting deeper than MAX_YAML_DEPTH and more than
    MAX_YAML_NODES nodes, checked on the node graph before anything is built."""
    if len(text) > MAX_SIDECAR_BYTES:
        raise ModelFormatError(
            f"{source}: {len(text)} characters, above the limit of {MAX_SIDECAR_BYTES} "
            "(rsrkit.limits.MAX_SIDECAR_BYTES)"
        )
    depth = _flow_depth(text)
    if depth > MAX_YAML_DEPTH:
        raise ModelFormatError(
            f"{source}: nested deeper than {MAX_YAML_DEPTH} levels ({depth} brackets; "
            "rsrkit.limits.MAX_YAML_DEPTH)"
        )
    loader = yaml.SafeLoader(text)
    try:
        try:
            node = loader.get_single_node()
        except RecursionError:
            raise ModelFormatError(
                f"{source}: nested deeper than {MAX_YAML_DEPTH} levels (rsrkit.limits)"
            ) from None
        if node is None:
            return None
        seen: set[int] = set()
        stack = [(node, 1)]
        while stack:
            current, depth = stack.pop()
            if id(current) in seen:
                raise ModelFormatError(
                    f"{source}: uses a YAML alias (*name); robot.yaml must spell every value "
                    "out (aliases are refused: a few of them can expand without bound)"
                )
            seen.add(id(current))
            if len(seen) > MAX_YAML_NODES:
                raise ModelFormatError(
                    f"{source}: more than {MAX_YAML_NODES} YAML nodes (rsrkit.limits)"
                )
            if depth > MAX_YAML_DEPTH:
                raise ModelFormatError(
                    f"{source}: nested deeper than {MAX_YAML_DEPTH} levels (rsrkit.limits)"
                )
            if isinstance(current, yaml.SequenceNode):
                stack.extend((child, depth + 1) for child in current.value)
            elif isinstance(current, yaml.MappingNode):
                for key, value in current.value:
                    stack.extend(((key, depth + 1), (value, depth + 1)))
        return loader.construct_document(node)
    finally:
        loader.dispose()


def _flow(value: list) -> str:
    return yaml.safe_dump(value, default_flow_style=True, width=10**6).strip()


def parse_sidecar(text: str, source: str = "<string>") -> LoopSidecar:
    """Parse robot.yaml text; ``source`` names the file in error messages."""
    try:
        content = safe_yaml(text, source)
    except yaml.YAMLError as exc:
        raise ModelFormatError(f"{source}: not valid YAML: {_yaml_problem(exc)}") from None
    if content is None:
        raise ModelFormatError(f"{source}: empty file; expected keys closed_loop, type, name_mot")
    if not isinstance(content, dict):
        raise ModelFormatError(
            f"{source}: expected a mapping with keys closed_loop, type, name_mot, got "
            f"{type(content).__name__}"
        )
    loops_raw = content.get("closed_loop", [])
    if loops_raw is None:
        loops_raw = []
    if not isinstance(loops_raw, list):
        raise ModelFormatError(f"{source}: closed_loop must be a list of [frameA, frameB] pairs")
    loops: list[tuple[str, str]] = []
    for k, pair in enumerate(loops_raw):
        if (
            not isinstance(pair, list)
            or len(pair) != 2
            or not all(isinstance(n, str) and n for n in pair)
        ):
            raise ModelFormatError(
                f"{source}: closed_loop[{k}] = {brief(pair)} must be a pair of frame names"
            )
        if pair[0] == pair[1]:
            raise ModelFormatError(f"{source}: closed_loop[{k}] joins frame {pair[0]!r} to itself")
        loops.append((pair[0], pair[1]))
    types_raw = content.get("type")
    if types_raw is None:
        types_raw = ["6d"] * len(loops)  # the format's default
    if not isinstance(types_raw, list):
        raise ModelFormatError(f"{source}: type must be a list, one of {LOOP_TYPES} per loop")
    if len(types_raw) != len(loops):
        raise ModelFormatError(
            f"{source}: {len(loops)} loop(s) in closed_loop but {len(types_raw)} in type; "
            "give one type per loop"
        )
    types = []
    for k, t in enumerate(types_raw):
        low = str(t).lower()
        if low not in LOOP_TYPES:
            raise ModelFormatError(
                f"{source}: type[{k}] = {brief(t)} is not a loop type; valid: "
                f"{', '.join(LOOP_TYPES)}"
            )
        types.append(low)
    motors_raw = content.get("name_mot", [])
    if motors_raw is None:
        motors_raw = []
    if not isinstance(motors_raw, list) or not all(isinstance(m, str) for m in motors_raw):
        raise ModelFormatError(f"{source}: name_mot must be a list of joint names")
    if len(set(motors_raw)) != len(motors_raw):
        raise ModelFormatError(f"{source}: name_mot lists a joint twice: {brief(motors_raw)}")
    design = home = None
    configurations: dict[str, dict[str, JointValue]] = {}
    settings: dict[str, float | None] = {"tolerance": None, "singular_rcond": None}
    limits: bool | None = None
    effectors: tuple[str, ...] = ()
    ours = content.get("rsrkit")
    if ours is not None:
        if not isinstance(ours, dict):
            raise ModelFormatError(f"{source}: the rsrkit key must be a mapping")
        design = ours.get("design")
        home_raw = ours.get("home")
        if home_raw is not None:
            home = _joint_values(home_raw, source, "rsrkit.home")
        configurations = _configurations(ours.get("configurations"), source)
        settings = {key: _setting(ours, key, source) for key in settings}
        limits = ours.get("respect_limits")
        if limits is not None and not isinstance(limits, bool):
            raise ModelFormatError(
                f"{source}: rsrkit.respect_limits must be true or false, got {brief(limits)}"
            )
        raw = ours.get("end_effectors", [])
        if not isinstance(raw, list) or not all(isinstance(f, str) and f for f in raw):
            raise ModelFormatError(
                f"{source}: rsrkit.end_effectors must be a list of frame names, got {brief(raw)}"
            )
        effectors = tuple(raw)
    names, kinds = _replacements(content, source)
    return LoopSidecar(
        tuple(loops),
        tuple(types),
        tuple(motors_raw),
        design,
        home,
        names,
        kinds,
        configurations,
        **settings,
        respect_limits=limits,
        end_effectors=effectors,
    )


def _setting(ours: dict, key: str, source: str) -> float | None:
    """``tolerance`` or ``singular_rcond`` under the ``rsrkit`` key, checked by the rule the loader
    applies to the same argument (None when absent)."""
    from ..model.configuration import check_singular_rcond, relative_tolerance

    value = ours.get(key)
    if value is None:
        return None
    check = relative_tolerance if key == "tolerance" else check_singular_rcond
    try:
        return check(value)
    except RsrkitError as exc:
        raise ModelFormatError(f"{source}: rsrkit.{key}: {exc}") from None


#: Configuration names the command line gives a meaning of its own.
_RESERVED = ("home", "neutral")


def _joint_values(raw, source: str, key: str) -> dict[str, JointValue]:
    """joint name -> value of a mapping of robot.yaml (``key`` names it): a finite number,
    or a list of finite numbers (a multi-coordinate joint's Pinocchio coordinates)."""
    if not isinstance(raw, dict):
        raise ModelFormatError(f"{source}: {key} must map joint names to values")
    values: dict[str, JointValue] = {}
    for name, value in raw.items():
        items = value if isinstance(value, list) and value else [value]
        if not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
            for v in items
        ):
            raise ModelFormatError(
                f"{source}: {key}[{brief(name)}] = {brief(value)} is not a finite number "
                "or a list of them"
            )
        values[str(name)] = tuple(map(float, items)) if isinstance(value, list) else float(value)
    return values


def _configurations(raw, source: str) -> dict[str, dict[str, JointValue]]:
    """The ``configurations`` of the ``rsrkit`` key: name -> joint values (none when absent)."""
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise ModelFormatError(f"{source}: rsrkit.configurations must map names to joint values")
    out = {}
    for name, values in raw.items():
        if not isinstance(name, str) or not name or name in _RESERVED:
            raise ModelFormatError(
                f"{source}: rsrkit.configurations has the name {brief(name)}; give a "
                f"non-empty name other than {', '.join(_RESERVED)}"
            )
        out[name] = _joint_values(values, source, f"rsrkit.configurations.{name}")
    return out


def _replacements(content: dict, source: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """``joint_name`` / ``joint_type``: two lists of strings of the same length."""
    names = content.get("joint_name") or []
    kinds = content.get("joint_type") or []
    for key, value in (("joint_name", names), ("joint_type", kinds)):
        if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
            raise ModelFormatError(f"{source}: {key} must be a list of names")
    if len(names) != len(kinds):
        raise ModelFormatError(
            f"{source}: {len(names)} joint_name entries but {len(kinds)} joint_type entries; "
            "give one type per replaced joint"
        )
    if len(set(names)) != len(names):
        raise ModelFormatError(f"{source}: joint_name lists a joint twice")
    return tuple(names), tuple(kinds)


def read_sidecar(path: str | Path) -> LoopSidecar:
    """Read and parse a robot.yaml file."""
    path = Path(path)
    raw = read_bounded(path, MAX_SIDECAR_BYTES, "loop sidecar")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelFormatError(
            f"{path}: not UTF-8 text (byte {exc.start}); a robot.yaml must be UTF-8"
        ) from None
    return parse_sidecar(text, str(path))
