"""Load a robot.urdf + robot.yaml pair into a :class:`Mechanism`.

Works for rsrkit's own models and for any folder in the extended-URDF format (the
external robots of Gepetto's example-parallel-robots load with their meshes).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from ...errors import ConvergenceError, ModelFormatError, ParameterError
from ...rsr.layout import stack_names
from ...rsr.parameters import LayerParameters, StackDesign
from ..mechanism import Actuation, LayerIndex, Mechanism
from ..solve.closure import JointCoupling, LoopSolver, make_loop_closures
from .sidecar import LoopSidecar, read_sidecar
from .urdf import ONE_DOF_TYPES, check_urdf, decode_urdf, parse_urdf

URDF_FILE = "robot.urdf"
SIDECAR_FILE = "robot.yaml"

#: Tolerance of the home configuration's loop closure [m].
HOME_TOLERANCE = 1e-12


def load_folder(folder: str | Path) -> Mechanism:
    """Load ``folder/robot.urdf`` with its loops from ``folder/robot.yaml``."""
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
    for path in (urdf_path, yaml_path):
        if not path.is_file():
            raise ModelFormatError(
                f"{path}: missing; a model folder holds {URDF_FILE} and {SIDECAR_FILE}"
            )
    text = decode_urdf(urdf_path.read_bytes(), str(urdf_path))
    sidecar = read_sidecar(yaml_path)
    return load_text(text, sidecar, name=folder.name, package_dir=folder, source=folder)


def load_text(
    urdf_xml: str,
    sidecar: LoopSidecar,
    name: str | None = None,
    package_dir: Path | None = None,
    source: Path | None = None,
) -> Mechanism:
    """Build a Mechanism from URDF text and a parsed sidecar (no files needed)."""
    where = str(source / URDF_FILE) if source is not None else "<urdf>"
    urdf = parse_urdf(urdf_xml, where)
    check_urdf(urdf, where)
    try:
        model = pin.buildModelFromXML(urdf_xml, False)
    except (RuntimeError, ValueError) as exc:
        raise ModelFormatError(f"{where}: Pinocchio cannot build the model: {exc}") from None
    dirs = [str(package_dir)] if package_dir is not None else []
    geoms = []
    for kind in (pin.GeometryType.VISUAL, pin.GeometryType.COLLISION):
        try:
            geoms.append(pin.buildGeomFromUrdfString(model, urdf_xml, kind, package_dirs=dirs))
        except (RuntimeError, ValueError, OSError) as exc:
            raise ModelFormatError(f"{where}: cannot load the {kind} geometry: {exc}") from None
    visual, collision = geoms

    yaml_where = str(source / SIDECAR_FILE) if source is not None else "<robot.yaml>"
    closures = make_loop_closures(model, sidecar.closed_loop, sidecar.types, yaml_where)
    actuation = _actuation(model, sidecar, yaml_where)
    couplings = _couplings(model, urdf, where)
    design = _design(sidecar, yaml_where)
    layers = _layers(model, design) if design is not None else ()
    q_home = _home(model, closures, couplings, actuation, sidecar, yaml_where)
    return Mechanism(
        name=name or urdf.robot.name,
        model=model,
        visual_model=visual,
        collision_model=collision,
        closures=closures,
        actuation=actuation,
        couplings=couplings,
        q_home=q_home,
        design=design,
        layers=layers,
        source=source,
        urdf_xml=urdf_xml,
    )


def _joint(model: pin.Model, name: str, where: str, what: str):
    if not model.existJointName(name):
        names = list(model.names)[1:]
        raise ModelFormatError(
            f"{where}: {what} {name!r} is not a joint of the model; joints: {names}"
        )
    joint = model.joints[model.getJointId(name)]
    if joint.nq != 1 or joint.nv != 1:
        raise ModelFormatError(
            f"{where}: {what} {name!r} is a {joint.shortname()} joint; it must have one degree "
            "of freedom"
        )
    return joint


def _actuation(model: pin.Model, sidecar: LoopSidecar, where: str) -> Actuation:
    joints = [_joint(model, n, where, "motor") for n in sidecar.motors]
    return Actuation(
        motors=tuple(sidecar.motors),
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


def _design(sidecar: LoopSidecar, where: str) -> StackDesign | None:
    record = sidecar.design
    if record is None:
        return None
    try:
        params = LayerParameters.from_dict(dict(record["parameters"]))
        return StackDesign(params, layers=int(record["layers"]), coupled=bool(record["coupled"]))
    except (KeyError, TypeError, ParameterError) as exc:
        raise ModelFormatError(f"{where}: invalid rsrkit.design record: {exc}") from None


def _layers(model: pin.Model, design: StackDesign) -> tuple[LayerIndex, ...]:
    out = []
    for layer in stack_names(design.layers):

        def q_of(name: str) -> int:
            return model.joints[model.getJointId(name)].idx_q

        out.append(
            LayerIndex(
                layer=layer.layer,
                input_q=tuple(q_of(leg.input_joint) for leg in layer.legs),  # type: ignore[arg-type]
                passive_q=tuple(q_of(leg.passive_joint) for leg in layer.legs),  # type: ignore[arg-type]
                platform=layer.platform_link,
                platform_frame=model.getFrameId(layer.platform_link, pin.FrameType.BODY),
            )
        )
    return tuple(out)


def _home(model, closures, couplings, actuation, sidecar, where) -> np.ndarray:
    q = pin.neutral(model)
    if sidecar.home is not None:
        for name, value in sidecar.home.items():
            joint = _joint(model, name, where, "home joint")
            q[joint.idx_q] = value
    solver = LoopSolver(model, closures, couplings)
    result = solver.solve(q, tol=HOME_TOLERANCE, max_iter=200)
    if not result.converged:
        detail = ""
        if closures:  # name the loop with the largest gap (3 rows per 3-row block)
            gaps = np.linalg.norm(solver.loop_residual(result.q).reshape(-1, 3), axis=1)
            owner = np.repeat(np.arange(len(closures)), [c.rows // 3 for c in closures])
            k = int(np.argmax(gaps))
            detail = f"; largest loop gap {gaps[k]:.3g} at {closures[int(owner[k])].name}"
        raise ConvergenceError(
            f"{where}: the loops do not close from the "
            f"{'home' if sidecar.home else 'neutral'} configuration (residual "
            f"{result.residual:.3g} after {result.iterations} iterations{detail})",
            result.residual,
            result.iterations,
        )
    return result.q
