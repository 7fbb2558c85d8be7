"""Load a robot.urdf + robot.yaml pair (or URDF text + a parsed sidecar) into a Mechanism.

Works for rsrkit's own models and for any folder in the extended-URDF format of
Gepetto's example-parallel-robots (``docs/extended_urdf.md``). A family passes its
own ``factory`` to get its Mechanism subclass from the same pieces.

Hostile folders: meshes and textures must lie in the folder or a declared package root
([`rsrkit.core.io.resources`][], ``trust=True`` to lift that), and the sizes of
[`rsrkit.limits`][] hold: robot.urdf <= 32 MiB, robot.yaml <= 1 MiB (depth <= 32, no
aliases), <= 5000 links and joints, a tree <= 500 joints deep, <= 256 attributes per
element, nv <= 200 (Pinocchio's Data takes up to 64 nv^3 bytes), all checked before
Pinocchio parses the file, which is then given the tree rsrkit checked.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import coal
import numpy as np
import pinocchio as pin
from lxml import etree

from ...errors import ConvergenceError, ModelFormatError
from ...limits import MAX_MODEL_MESH_BYTES, MAX_NV, MAX_SIDECAR_BYTES, MAX_URDF_BYTES
from ..loops import Actuation, JointCoupling, LoopClosure, make_loop_closures
from ..mechanism import DEFAULT_TOLERANCE, Mechanism, relative_tolerance, size_of
from ..solve.forward import SINGULAR_RCOND
from ..solve.home import CAD_FLOOR, HomeChoice, HomeProblem, find_home, home_starts
from .files import read_bounded
from .formats import SIDECAR_FILE, URDF_FILE
from .replace import replace_joints
from .resources import ResourceRoots, confine_urdf_resources
from .sidecar import JointValue, LoopSidecar, read_sidecar
from .urdf import ONE_DOF_TYPES, check_urdf, decode_urdf, parse_xml, robot_of

__all__ = [
    "SIDECAR_FILE",
    "URDF_FILE",
    "assemble",
    "load_folder",
    "load_text",
    "motor_actuation",
    "read_folder",
    "set_joint_value",
]

#: Pinocchio joints with one degree of freedom that can be motors (continuous joints,
#: JointModelRUB*, store cos and sin).
_MOTOR_NQ = (1, 2)


def read_folder(folder: str | Path) -> tuple[str, LoopSidecar, Path]:
    """(URDF text, parsed sidecar, folder) of a model folder, checked to exist."""
    try:
        folder = Path(folder)
        is_folder = folder.is_dir()
    except (TypeError, ValueError, OSError) as exc:
        raise ModelFormatError(f"{folder!r}: not a usable folder path ({exc})") from None
    if not is_folder:
        raise ModelFormatError(
            f"{folder}: not a folder; expected a folder with {URDF_FILE} and {SIDECAR_FILE}"
        )
    urdf_path = folder / URDF_FILE
    yaml_path = folder / SIDECAR_FILE
    for path, limit in ((urdf_path, MAX_URDF_BYTES), (yaml_path, MAX_SIDECAR_BYTES)):
        if not path.is_file():
            raise ModelFormatError(
                f"{path}: missing; a model folder holds {URDF_FILE} and {SIDECAR_FILE}"
            )
        size = path.stat().st_size
        if size > limit:
            raise ModelFormatError(
                f"{path}: {size} bytes, above the limit of {limit} (rsrkit.limits)"
            )
    raw = read_bounded(urdf_path, MAX_URDF_BYTES, "URDF")
    text = decode_urdf(raw, str(urdf_path))
    return text, read_sidecar(yaml_path), folder


def load_folder(
    folder: str | Path,
    *,
    tolerance: float = DEFAULT_TOLERANCE,
    respect_limits: bool = True,
    mimic: bool = True,
    factory: Callable[..., Mechanism] = Mechanism,
    trust: bool = False,
    package_dirs: Sequence[str | Path] = (),
) -> Mechanism:
    """Load ``folder/robot.urdf`` with its loops from ``folder/robot.yaml``.

    Args:
        folder: the model folder.
        tolerance: closure tolerance relative to the mechanism's size (CAD-rounded
            models whose loops close only to ~1e-7 of their size need ~1e-6).
        respect_limits: solutions must keep every joint within its URDF limits.
        mimic: honour URDF ``<mimic>`` tags as couplings (Gepetto's loader ignores them);
            a tag on a joint that robot.yaml lists as a motor is ignored either way (the
            motor wins; ``Mechanism.load_notes`` says so).
        factory: the Mechanism class (or a callable with its keyword arguments).
        trust: read meshes and textures from anywhere (default: only from the folder,
            ``package_dirs`` and example-robot-data's robots).
        package_dirs: further folders meshes may come from (``package://`` roots).
    """
    text, sidecar, folder = read_folder(folder)
    return load_text(
        text,
        sidecar,
        name=folder.name,
        package_dir=folder,
        source=folder,
        tolerance=tolerance,
        respect_limits=respect_limits,
        mimic=mimic,
        factory=factory,
        trust=trust,
        package_dirs=package_dirs,
    )


def load_text(
    urdf_xml: str,
    sidecar: LoopSidecar,
    name: str | None = None,
    package_dir: Path | None = None,
    source: Path | None = None,
    *,
    tolerance: float = DEFAULT_TOLERANCE,
    respect_limits: bool = True,
    mimic: bool = True,
    factory: Callable[..., Mechanism] = Mechanism,
    extra: dict[str, Any] | None = None,
    trust: bool = False,
    package_dirs: Sequence[str | Path] = (),
) -> Mechanism:
    """Build a Mechanism from URDF text and a parsed sidecar (no files needed).

    Meshes are resolved from ``package_dir`` and ``package_dirs`` by the rule of
    [`rsrkit.core.io.resources`][] (``trust=True``: from anywhere). The tolerance under
    the sidecar's ``rsrkit`` key stands for a default ``tolerance``, its singularity
    threshold and end effectors for those ``extra`` does not give, and its
    ``respect_limits: false`` lifts the limits (as example-robot-data's cassie_v2 loads).
    """
    if sidecar.tolerance is not None and tolerance == DEFAULT_TOLERANCE:  # the model's own
        tolerance = sidecar.tolerance
    if sidecar.respect_limits is False:  # the model's own poses leave its limits
        respect_limits = False
    tolerance = relative_tolerance(tolerance)  # before the home solve, with the Mechanism's range
    if sidecar.singular_rcond is not None and "singular_rcond" not in (extra or {}):
        extra = {**(extra or {}), "singular_rcond": sidecar.singular_rcond}
    if sidecar.end_effectors and not (extra or {}).get("end_effectors"):
        extra = {**(extra or {}), "end_effectors": sidecar.end_effectors}
    where = str(source / URDF_FILE) if source is not None else "<urdf>"
    roots = ResourceRoots.of_model(package_dir, package_dirs, trust=trust)
    tree = parse_xml(urdf_xml, where)
    urdf = robot_of(tree, where)
    check_urdf(urdf, where)
    confine_urdf_resources(tree, roots, where)
    _check_mesh_bytes(tree, where)
    # Pinocchio reads the tree that was checked, as lxml writes it: attribute values
    # normalised (a tab in an attribute is a space to lxml, not to urdfdom), comments gone.
    checked_xml = etree.tostring(tree, encoding="unicode")
    try:
        model = pin.buildModelFromXML(checked_xml, False)
    except (RuntimeError, ValueError) as exc:
        raise ModelFormatError(f"{where}: Pinocchio cannot build the model: {exc}") from None
    if model.nv > MAX_NV:
        raise ModelFormatError(
            f"{where}: {model.nv} velocity coordinates, above the limit of {MAX_NV} "
            f"(rsrkit.limits.MAX_NV: Pinocchio's Data would take up to "
            f"{64 * model.nv**3 / 2**30:.1f} GiB)"
        )
    dirs = [str(p) for p in roots.packages]
    geoms = []
    # One mesh cache for both geometry models: a mesh that is both visual and collision
    # geometry (the common case) is read and turned into a BVH once, not twice.
    meshes = coal.CachedMeshLoader()
    for kind in (pin.GeometryType.VISUAL, pin.GeometryType.COLLISION):
        try:
            geoms.append(
                pin.buildGeomFromUrdfString(
                    model, checked_xml, kind, package_dirs=dirs, mesh_loader=meshes
                )
            )
        except (RuntimeError, ValueError, OSError) as exc:
            raise ModelFormatError(f"{where}: cannot load the {kind} geometry: {exc}") from None
    visual, collision = geoms
    yaml_where = str(source / SIDECAR_FILE) if source is not None else "<robot.yaml>"
    model, (visual, collision) = replace_joints(
        model, (visual, collision), sidecar.joint_names, sidecar.joint_types, yaml_where
    )
    closures = make_loop_closures(model, sidecar.closed_loop, sidecar.types, yaml_where)
    _name_configurations(model, sidecar.configurations, yaml_where)
    actuation = motor_actuation(model, sidecar.motors, yaml_where)
    couplings, notes = _motors_win(
        _couplings(model, urdf, where) if mimic else (), actuation, yaml_where
    )
    return assemble(
        model,
        (visual, collision),
        closures,
        couplings,
        actuation,
        name=name or urdf.robot.name,
        where=yaml_where,
        home=sidecar.home,
        source=source,
        urdf_xml=urdf_xml,
        tolerance=tolerance,
        respect_limits=respect_limits,
        factory=factory,
        extra=extra,
        resources=roots,
        notes=notes,
    )


def _name_configurations(
    model: pin.Model, configurations: Mapping[str, Mapping[str, JointValue]], where: str
) -> None:
    """robot.yaml's named configurations (joint values over the neutral one) as
    ``model.referenceConfigurations``, where ``--home NAME`` finds them."""
    for name, values in configurations.items():
        q = pin.neutral(model)
        for joint_name, value in values.items():
            set_joint_value(model, q, joint_name, value, where, f"joint of configuration {name!r}")
        model.referenceConfigurations[name] = q


def _motors_win(
    couplings: tuple[JointCoupling, ...], actuation: Actuation, where: str
) -> tuple[tuple[JointCoupling, ...], tuple[str, ...]]:
    """The URDF's couplings without those whose follower robot.yaml lists as a motor, and
    the one line saying so. The sidecar's actuation wins over a ``<mimic>`` tag on the
    same joint, as in Gepetto's loader (which reads no mimic tag): a driven joint
    cannot also follow another."""
    motors = set(actuation.motors)
    dropped = [c for c in couplings if c.follower in motors]
    if not dropped:
        return couplings, ()
    pairs = ", ".join(f"{c.follower} (mimics {c.leader})" for c in dropped[:6])
    more = f" and {len(dropped) - 6} more" if len(dropped) > 6 else ""
    note = (
        f"{where}: name_mot drives joints the URDF marks <mimic>: {pairs}{more}; the "
        "motors win and those mimic tags are ignored (as Gepetto's loader does; "
        "--no-mimic / mimic=False ignores every mimic tag)"
    )
    return tuple(c for c in couplings if c.follower not in motors), (note,)


def assemble(
    model: pin.Model,
    geometry: tuple[pin.GeometryModel, pin.GeometryModel],
    closures: Sequence[LoopClosure],
    couplings: Sequence[JointCoupling],
    actuation: Actuation,
    *,
    name: str,
    where: str,
    home: Mapping[str, JointValue] | None = None,
    source: Path | None = None,
    urdf_xml: str = "",
    tolerance: float = DEFAULT_TOLERANCE,
    respect_limits: bool = True,
    factory: Callable[..., Mechanism] = Mechanism,
    extra: dict[str, Any] | None = None,
    resources: ResourceRoots | None = None,
    notes: Sequence[str] = (),
) -> Mechanism:
    """The one way every reader (URDF, SDF, MJCF) makes a Mechanism from Pinocchio's
    model and rsrkit's loops: motors checked against the couplings, a closed home inside
    the limits found (``home``: joint name -> value [rad or m] to start from, else the
    neutral configuration), then ``factory`` called. ``tolerance`` is relative to the
    mechanism's size; ``where`` names the source in messages."""
    tolerance = relative_tolerance(tolerance)
    visual, collision = geometry
    _check_motors_not_coupled(actuation, couplings, where)
    rcond = (extra or {}).get("singular_rcond", SINGULAR_RCOND)
    q0, choice, tolerance = _home(
        model, closures, couplings, actuation, home, where, tolerance, respect_limits, rcond
    )
    # The Mechanism's scale, measured here while no other pin.Data is alive (the
    # Mechanism would measure it beside its own Data, two at once)
    options = {"scale": size_of(model, q0), **(extra or {})}
    mech = factory(
        name=name,
        model=model,
        visual_model=visual,
        collision_model=collision,
        closures=tuple(closures),
        couplings=tuple(couplings),
        actuation=actuation,
        q0=q0,
        source=source,
        urdf_xml=urdf_xml,
        tolerance=tolerance,
        respect_limits=respect_limits,
        resources=resources,
        **options,
    )
    mech.home_choice = choice
    mech.load_notes = tuple(notes)
    return mech


def _check_mesh_bytes(tree, where: str) -> None:
    """Refuse a model whose distinct mesh files (already resolved to real paths) add up to
    more than [`MAX_MODEL_MESH_BYTES`][]: Pinocchio would build a
    collision tree of each (about 15 bytes of memory per byte of STL)."""
    sizes: dict[Path, int] = {}
    for element in tree.iter("mesh"):
        path = Path(element.get("filename", ""))
        if path not in sizes and path.is_file():
            sizes[path] = path.stat().st_size
    total = sum(sizes.values())
    if total > MAX_MODEL_MESH_BYTES:
        largest = sorted(sizes, key=sizes.__getitem__, reverse=True)[:3]
        shown = ", ".join(f"{p.name} ({sizes[p]} bytes)" for p in largest)
        raise ModelFormatError(
            f"{where}: its {len(sizes)} mesh files hold {total} bytes, above the limit of "
            f"{MAX_MODEL_MESH_BYTES} (rsrkit.limits.MAX_MODEL_MESH_BYTES); the largest: {shown}"
        )


#: How far from unit norm a written quaternion may be (it is written on the 1e-12 grid).
_UNIT_TOLERANCE = 1e-9


def set_joint_value(
    model: pin.Model, q: np.ndarray, name: str, value: JointValue, where: str, what: str
) -> None:
    """Set joint ``name``'s coordinates in q (in place) to a robot.yaml value: a number for
    a one-dof joint [rad or m; a continuous joint's angle], or the joint's nq Pinocchio
    coordinates (quaternions x y z w, normalised when within 1e-9 of unit norm)."""
    if not model.existJointName(name):
        _joint(model, name, where, what)  # raises, listing the joints
    joint = model.joints[model.getJointId(name)]
    iq, nq = joint.idx_q, joint.nq
    if not isinstance(value, tuple) and (joint.nv != 1 or nq not in _MOTOR_NQ):
        raise ModelFormatError(
            f"{where}: {what} {name!r} is a {joint.shortname()} joint of {nq} coordinates; "
            "give them as a list (quaternions x y z w)"
        )
    if not isinstance(value, tuple):
        q[iq : iq + nq] = (value,) if nq == 1 else (np.cos(value), np.sin(value))
        return
    if len(value) != nq:
        raise ModelFormatError(
            f"{where}: {what} {name!r} is a {joint.shortname()} joint of {nq} coordinates; "
            f"it was given {len(value)}"
        )
    given = q.copy()
    given[iq : iq + nq] = value
    unit = pin.normalize(model, given)
    if np.abs(unit - given).max() > _UNIT_TOLERANCE:
        raise ModelFormatError(
            f"{where}: {what} {name!r} = {list(value)} is not a valid {joint.shortname()} "
            "configuration (a quaternion of unit norm, x y z w, is expected)"
        )
    q[iq : iq + nq] = unit[iq : iq + nq]


def _joint(model: pin.Model, name: str, where: str, what: str, nq: tuple[int, ...] = (1,)):
    if not model.existJointName(name):
        names = list(model.names)[1:]
        shown = ", ".join(names[:40]) + (", ..." if len(names) > 40 else "")
        raise ModelFormatError(
            f"{where}: {what} {name!r} is not a joint of the model; joints: {shown}"
        )
    joint = model.joints[model.getJointId(name)]
    if joint.nv != 1 or joint.nq not in nq:
        kinds = "revolute, continuous or prismatic" if 2 in nq else "revolute or prismatic"
        raise ModelFormatError(
            f"{where}: {what} {name!r} is a {joint.shortname()} joint; it must have one degree "
            f"of freedom ({kinds})"
        )
    return joint


def motor_actuation(model: pin.Model, motors: Sequence[str], where: str) -> Actuation:
    """The Actuation of the named motor joints (each one degree of freedom), in that order."""
    joints = [_joint(model, n, where, "motor", _MOTOR_NQ) for n in motors]
    return Actuation(
        motors=tuple(motors),
        idx_q=tuple(j.idx_q for j in joints),
        idx_v=tuple(j.idx_v for j in joints),
    )


def _couplings(model: pin.Model, urdf, where: str) -> tuple[JointCoupling, ...]:
    out = []
    for j in urdf.robot.joints:
        if j.mimic is None:
            continue
        if j.type not in ONE_DOF_TYPES:
            raise ModelFormatError(f"{where}: mimic joint {j.name!r} must have one DOF")
        follower = _joint(model, j.name, where, "mimic joint")
        leader = _joint(model, j.mimic.joint, where, f"joint mimicked by {j.name!r}")
        out.append(
            JointCoupling(
                follower=j.name,
                leader=j.mimic.joint,
                multiplier=1.0 if j.mimic.multiplier is None else float(j.mimic.multiplier),
                offset=0.0 if j.mimic.offset is None else float(j.mimic.offset),
                follower_q=follower.idx_q,
                follower_v=follower.idx_v,
                leader_q=leader.idx_q,
                leader_v=leader.idx_v,
            )
        )
    return tuple(out)


def _check_motors_not_coupled(actuation: Actuation, couplings, where: str) -> None:
    followers = {c.follower: c.leader for c in couplings}
    both = [m for m in actuation.motors if m in followers]
    if both:
        pairs = ", ".join(f"{m} (mimics {followers[m]})" for m in both[:6])
        raise ModelFormatError(
            f"{where}: name_mot lists joints that the URDF couples to others by <mimic>: "
            f"{pairs}; a joint cannot be both driven and coupled. Remove them from "
            "name_mot, or load with mimic=False to ignore the URDF's mimic tags (as "
            "Gepetto's loader does)"
        )


def _home(
    model: pin.Model,
    closures: Sequence[LoopClosure],
    couplings: Sequence[JointCoupling],
    actuation: Actuation,
    home: Mapping[str, JointValue] | None,
    where: str,
    tolerance: float,
    respect_limits: bool,
    singular_rcond: float,
) -> tuple[np.ndarray, HomeChoice, float]:
    """A closed, regular configuration within the joint limits, which start gave it
    ([`rsrkit.core.solve.home`][]): from the sidecar's home (or the neutral
    configuration), the neutral, clipped and mid-range starts, then a seeded multi-start;
    and the closure tolerance it holds to: ``tolerance``, or for a CAD-rounded model
    loaded at the default one whose loops close from no start, the one
    [`_cad_tolerance`][] gives (the choice says so)."""
    first = pin.neutral(model)
    for name, value in (home or {}).items():
        set_joint_value(model, first, name, value, where, "home joint")
    # size_of builds a pin.Data of its own (32 nv^3 bytes: 0.26 GB at nv 199): before
    # the solver's, so that the two are never alive at once
    scale = size_of(model, first)
    problem = HomeProblem(
        model,
        tuple(closures),
        tuple(couplings),
        actuation,
        scale,
        tolerance,
        respect_limits,
        singular_rcond,
    )
    starts = home_starts(model, first, "home" if home else "neutral")
    try:
        q, choice = find_home(problem, starts, where)
        return q, choice, tolerance
    except ConvergenceError as exc:
        loose = _cad_tolerance(exc, scale, tolerance)
        if loose is None:
            raise
        floor = exc.residual
    # CAD rounding: the loops close to the same small floor from every start
    q, choice = find_home(
        replace(problem, tolerance=loose),
        home_starts(model, first, "home" if home else "neutral"),
        where,
    )
    note = (
        f"the loops close only to {floor:.3g} m from every start at the default "
        f"tolerance (CAD-rounded coordinates): closure tolerance {loose:g} of the size "
        "used (--tolerance to choose another)"
    )
    return q, replace(choice, default=False, loosened=note), loose


def _cad_tolerance(exc: ConvergenceError, scale: float, tolerance: float) -> float | None:
    """The closure tolerance a home search that failed with ``exc`` at the default
    ``tolerance`` is retried with: a decade above the residual floor's decade, when the
    floor (the smallest residual any start reached) is at most CAD_FLOOR of the size;
    None otherwise (another tolerance was asked for, the starts closed outside the
    limits, or the floor is too large to be rounding)."""
    if tolerance != DEFAULT_TOLERANCE or not exc.residual > 0.0 or not scale > 0.0:
        return None
    floor = exc.residual / scale
    if not floor <= CAD_FLOOR:
        return None
    return float(10.0 ** (math.ceil(math.log10(floor)) + 1))
