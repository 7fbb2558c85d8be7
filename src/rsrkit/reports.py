"""Every text report and summary rsrkit prints: DOF, workspace, trajectory, second opinion.

Algorithms return dataclasses; this module turns them into the lines that ``rsrkit
demo`` and the command line print. Lengths in mm and angles in degrees here, for people.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .core.analysis.mobility import MobilityReport
from .core.dynamics.inverse_dynamics import ClosedChainForces
from .core.dynamics.simulation import SimulationSettings
from .core.dynamics.tracking import TrackingReport
from .core.loops import angular_motors
from .core.mechanism import Mechanism
from .errors import ModelFormatError
from .interop.second_opinion import agreement
from .rsr.design.search import SearchResult
from .rsr.dof import StackDof
from .rsr.experiment import SimulationResult, run_experiment
from .rsr.parameters import PAPER, LayerParameters
from .rsr.registry import load
from .rsr.stack import Stack
from .rsr.trajectory import TrajectoryReading
from .rsr.workspace import WorkspaceReport, workspace_by_layers

__all__ = [
    "design_report",
    "dof_report",
    "format_dof_by_layers",
    "format_reports",
    "second_opinion_report",
    "torques_report",
    "tracking_summary",
    "trajectory_summary",
    "workspace_comparison",
]


def _vec(x: np.ndarray, digits: int = 4) -> str:
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in x) + ")"


def dof_report(report: MobilityReport) -> str:
    """The report as a few lines of text (lengths in mm, angles in rad)."""
    r = report
    lines = [
        f"{r.name}: platform {r.platform.name!r} ({r.platform.rule})",
        f"  nv {r.nv}, constraint rows {r.constraint_rows} ({r.couplings} coupling), rank "
        f"{r.constraint_rank} (relative tolerance {r.rank_tolerance:.3g}), redundant "
        f"{r.redundant_constraints}",
        f"  mobility {r.mobility}, platform DOF {r.platform_dof} ({r.motion_type}), motors "
        f"{r.motors} (independent {r.independent_motors}), idle motions {r.idle_motions}",
        f"  actuation {'ok' if r.actuation_ok else 'NOT ok'}: with the motors held the "
        f"platform keeps {r.motor_locked_dof} DOF",
    ]
    if r.end_effectors:
        lines.insert(1, f"  end effectors: {', '.join(r.end_effectors)}")
    if r.near is not None:
        lines.append(
            f"  mobility within the relative tolerance {r.near.tolerance:.3g}: "
            f"{r.near.mobility}" + (" (the same)" if r.near.mobility == r.mobility else "")
        )
    lines += [f"  WARNING: {w}" for w in r.warnings]
    for m in r.free_motions:
        if m.point is None:  # a translation
            lines.append(f"    translation along {_vec(m.axis)}")
        else:
            pitch = "" if m.kind == "rotation" else f", pitch {m.pitch * 1e3:.4g} mm/rad"
            lines.append(
                f"    {m.kind} about {_vec(m.axis)} through {_vec(m.point * 1e3, 3)} mm{pitch}"
            )
    g = r.grubler
    lines.append(
        f"  Grübler-Kutzbach: 6 (n - g - 1) + sum f - couplings = 6 ({g.bodies} - {g.joints} - "
        f"1) + {g.freedoms} - {g.couplings} = {g.spatial}" + (" (agrees)" if not g.reason else "")
    )
    if g.reason:
        lines.append(f"    differs: {g.reason}")
    s = r.singularity
    lines.append(
        "  sigma_min: "
        + ", ".join(f"{k} {s[k].sigma_min:.3g} (cond {s[k].condition:.3g})" for k in s.sigma_min)
        + (f"; SINGULAR: {', '.join(s.types)}" if s.types else "; regular")
    )
    p = r.parasitic
    lines.append(
        f"  parasitic since home: translation {np.linalg.norm(p.translation) * 1e3:.4g} mm, "
        f"rotation {np.linalg.norm(p.rotation):.3g} rad; rate {p.rate * 1e3:.4g} mm/rad"
    )
    return "\n".join(lines)


def format_dof_by_layers(rows: Sequence[StackDof]) -> str:
    """One line per stack: layers, coupling, mobility, platform DOF, motion type."""
    lines = ["layers  coupling    mobility  platform DOF  motion  Grubler"]
    for r in rows:
        kind = "coupled" if r.coupled else "uncoupled"
        lines.append(
            f"{r.layers:6d}  {kind:10s}  {r.mobility:8d}  {r.platform_dof:12d}  "
            f"{r.motion_type:6s}  {r.grubler:7d}"
        )
    return "\n".join(lines)


def format_reports(reports: Sequence[WorkspaceReport]) -> str:
    """A table: one line per stack."""
    lines = [
        f"{'mechanism':13s} {'reach':>6s} {'height range [mm]':>19s} {'max tilt':>9s} "
        f"{'volume [mm deg^2]':>22s} {'parasitic':>10s}"
    ]
    to_mm_deg2 = 1e3 * math.degrees(1.0) ** 2
    for r in reports:
        z0, z1 = (v * 1e3 for v in r.height_range)
        vol, err = r.volume.volume * to_mm_deg2, r.volume.error * to_mm_deg2
        volume = f"{vol:13.4g} +- {err:6.2g}" if r.volume.points else f"{'skipped':>22s}"
        lines.append(
            f"{r.mechanism:13s} {r.reachable_fraction:6.1%} {z0:8.2f} - {z1:8.2f} "
            f"{math.degrees(r.max_tilt):7.2f}deg {volume} {r.max_parasitic * 1e3:7.2f} mm"
        )
    return "\n".join(lines)


def workspace_comparison(
    params: LayerParameters | None = None,
    samples: int = 20_000,
    layers: Sequence[int] = (1, 2, 3, 4),
    volume_points: int = 10_000,
) -> str:
    """A few lines for ``rsrkit demo``: single vs double (and N layers) in numbers."""
    params = params or PAPER
    reports = workspace_by_layers(params, layers, samples, volume_points=volume_points)
    by_n = {r.layers: r for r in reports}
    lines = [
        f"Workspace of coupled stacks (R = {params.base_radius * 1e3:g} mm, l = "
        f"{params.link_length * 1e3:g} mm; {samples} random inputs each, closed form; volume "
        f"by Monte Carlo in (z, rx, ry), {volume_points} points)",
        format_reports(reports),
    ]
    if 1 in by_n and 2 in by_n:
        s, d = by_n[1], by_n[2]
        lines.append(
            f"double vs single: height span x{_span(d) / _span(s):.2f}, largest tilt "
            f"x{d.max_tilt / s.max_tilt:.2f}, (z, rx, ry) volume "
            f"x{d.volume.volume / s.volume.volume:.2f}"
        )
    return "\n".join(lines)


def _span(report: WorkspaceReport) -> float:
    return report.height_range[1] - report.height_range[0]


def second_opinion_report(mechanisms: dict[str, Stack], inputs) -> str:
    """The demo's section: one line per mechanism and input (text, no trailing newline).

    ``inputs`` are bottom-layer inputs [rad]; an uncoupled stack repeats them per layer.
    Without MuJoCo installed the section says how to get it.
    """
    try:
        import mujoco  # noqa: F401
    except ImportError:
        return "MuJoCo is not installed: pip install 'rsrkit[mujoco]' for this section"
    lines = []
    for name, mech in mechanisms.items():
        for beta in inputs:
            b = np.resize(np.asarray(beta, dtype=float), len(mech.actuation.motors))
            a = agreement(mech, b)
            deg = ", ".join(f"{np.degrees(v):.1f}" for v in b[:3])
            lines.append(
                f"{name} beta=({deg}) deg: MuJoCo - rsrkit {a.position_error:.1e} m, "
                f"{a.rotation_error:.1e} rad (rest after {a.settle_time:.1f} s); "
                f"Pinocchio MJCF knee gap {a.mjcf_loop_residual:.1e} m"
            )
    return "\n".join(lines)


def trajectory_summary(
    mech: Stack | None = None,
    reading: TrajectoryReading | None = None,
    settings: SimulationSettings | None = None,
    *,
    result: SimulationResult | None = None,
) -> str:
    """A few lines for ``rsrkit demo``: theory against simulation on the paper's trajectory.

    Args:
        mech: default the paper's double layer (``rsr_double``).
        reading, settings: see [`run_experiment`][].
        result: an already computed result to describe instead.
    """
    if result is None:
        if mech is None:
            loaded = load("rsr_double")
            if not isinstance(loaded, Stack):  # the registered folder lost its design record
                raise ModelFormatError("urdf/rsr_double/robot.yaml has no rsrkit.design record")
            mech = loaded
        result = run_experiment(mech, reading, settings)
    r = result
    s = r.settings
    torques = ", ".join(f"{t * 1e3:.2f}" for t in r.max_torque)
    return "\n".join(
        [
            f"{r.mechanism}: {r.inputs.reading.describe()}",
            f"  inputs {_ik_method(r.inputs)} on {r.inputs.knot_time.size} knots "
            f"({r.inputs.solve_time:.2f} s), each checked by forward kinematics: task error "
            f"{r.inputs.task_error:.1e}",
            f"  simulated {r.duration:g} s in {r.steps} steps of {s.dt * 1e3:g} ms "
            f"({s.stabilization} drift handling, {s.feedforward} feedforward): "
            f"{r.wall_time:.2f} s wall clock, {r.real_time_factor:.1f}x real time",
            f"  theory vs simulation: position {r.max_position_error * 1e3:.2e} mm, tilt "
            f"{math.degrees(r.max_tilt_error):.2e} deg (paper: < 0.1 mm; target < 1e-3 mm)",
            f"  loop drift per step {r.max_loop_drift:.1e} m (after projection "
            f"{r.loop_residual.max():.1e} m); largest motor torques ({torques}) mN m"
            + (f"; {r.saturated_steps} steps saturated" if r.saturated_steps else ""),
        ]
    )


def _ik_method(inputs) -> str:
    """How the knots' inputs were found: the closed form (Newton steps 0), Newton from it
    at some knots, or numerical IK, with its deviation from the closed form."""
    refined = int(np.count_nonzero(inputs.iterations))
    if refined == 0:
        return "by closed-form IK"
    if refined < inputs.iterations.size:
        return f"by closed-form IK ({refined} refined by Newton steps)"
    return f"by numerical IK (vs closed-form IK {inputs.closed_form_deviation:.1e} rad)"


def torques_report(
    mech: Mechanism,
    motors: Sequence[np.ndarray],
    forces: Sequence[ClosedChainForces],
    *,
    moving: bool = False,
    payload: str = "",
) -> str:
    """``rsrkit torques``: per pose, the motor values, torques and the loop forces (SI)."""
    names = mech.actuation.motors
    angular = angular_motors(mech.model, mech.actuation)
    effort = ["torque {:+.6e} N m" if a else "force {:+.6e} N" for a in angular]
    position = ["rad" if a else "m" for a in angular]  # SI, whatever units were typed
    what = "torques along the motion" if moving else "gravity compensation"
    lines = [f"{mech.name}: {what}" + (f", payload {payload}" if payload else "")]
    width = max(len(n) for n in names)
    for k, (m, f) in enumerate(zip(motors, forces, strict=True)):
        if len(motors) > 1:
            lines.append(f"  pose {k}:")
        for name, value, at, tau, unit in zip(names, m, position, f.torque, effort, strict=True):
            lines.append(f"    {name:<{width}}  {value:+.6f} {at:<3}  " + unit.format(tau))
        loads = [float(np.linalg.norm(v[:3])) for v in f.loop_forces]
        # a 6d loop transmits a wrench: its last three rows are a moment [N m]
        moments = [
            (float(np.linalg.norm(v[3:6])), k)
            for k, (v, c) in enumerate(zip(f.loop_forces, mech.closures, strict=True))
            if c.type == "6d"
        ]
        if loads:
            k_max = int(np.argmax(loads))
            moment = ""
            if moments:
                m_max, k_m = max(moments)
                moment = f", largest moment {m_max:.4e} N m at {mech.closures[k_m].name}"
            lines.append(
                f"    loops: largest force {loads[k_max]:.4e} N at {mech.closures[k_max].name}"
                + moment
                + (
                    f" ({f.indeterminate} indeterminate combination(s), minimum norm)"
                    if f.indeterminate
                    else ""
                )
            )
        if f.idle_acceleration.size:
            lines.append(
                f"    idle freedoms accelerate at up to "
                f"{float(np.abs(f.idle_acceleration).max()):.3e} rad/s^2"
            )
        if not f.torque_unique:
            lines.append("    the motors are redundant: minimum-norm torques")
    return "\n".join(lines)


def tracking_summary(report: TrackingReport, source: str = "") -> str:
    """A few lines on a simulated run of any mechanism against its motor reference."""
    r = report
    j = r.to_json()
    s = r.settings
    lines = [
        f"{r.mechanism}: {source + ': ' if source else ''}simulated {r.duration:g} s in "
        f"{r.steps} steps of {s.dt * 1e3:g} ms ({s.stabilization} drift handling, "
        f"{s.feedforward} feedforward), {j['wall_time']:.2f} s wall clock",
        f"  motor tracking error {j['max_motor_error']:.2e} rad or m; loop drift per step "
        f"{j['max_loop_drift']:.2e} m, after projection {j['max_loop_residual']:.2e} m",
    ]
    if r.frame is not None:
        rot = j["max_rotation_error"]
        tail = "" if rot is None else f", rotation {rot:.2e} rad"
        lines.append(
            f"  {r.frame} to its target: {j['max_frame_error'] * 1e3:.3e} mm at most{tail}"
        )
    torques = ", ".join(f"{t:.3g}" for t in j["max_torque"])
    lines.append(
        f"  largest motor efforts [N m or N]: {torques}; saturated steps {j['saturated_steps']}"
    )
    return "\n".join(lines)


def _design_value(value: float, unit: str) -> str:
    """An objective value for people: angles in deg, lengths in mm, volumes in mm deg^2."""
    if unit == "rad":
        return f"{math.degrees(value):8.2f} deg"
    if unit == "m":
        return f"{value * 1e3:8.2f} mm"
    if unit == "m rad^2":
        return f"{value * 1e3 * math.degrees(1.0) ** 2:9.4g} mm deg^2"
    if unit == "m^3":
        return f"{value * 1e6:8.2f} cm^3"
    return f"{value:9.4g} {unit}"


def design_report(result: SearchResult, rows: int = 20) -> str:
    """The Pareto front as a table (best first on the first objective) and the paper's
    designs on the same objectives; dimensions in mm, angles in deg."""
    specs = result.settings.objectives
    head = f"{'':16s} {'layers':>6s} {'R [mm]':>8s} {'l [mm]':>8s}  " + "  ".join(
        f"{o.key} ({'max' if o.maximise else 'min'})" for o in specs
    )
    feasible = sum(e.feasible for e in result.evaluations)
    lines = [
        f"design search: {len(result.evaluations)} designs evaluated ({feasible} feasible), "
        f"{result.settings.samples} Monte Carlo samples each, margin {result.settings.margin:g}, "
        f"seed {result.seed}, {result.runner}, {result.seconds:.1f} s",
        f"Pareto front ({len(result.front)} designs):",
        head,
    ]

    def row(name, e):
        c = e.candidate
        start = f"{name:16s} {c.layers:6d} {c.base_radius * 1e3:8.2f} {c.link_length * 1e3:8.2f}  "
        if not e.feasible:
            return start + e.reason
        return start + "  ".join(_design_value(e.values[o.key], o.unit) for o in specs)

    for k, e in enumerate(result.front[:rows]):
        lines.append(row(f"#{k + 1}", e))
    if len(result.front) > rows:
        lines.append(f"... {len(result.front) - rows} more")
    if result.baselines:
        lines.append("the paper's designs, candidates of the search (or why not):")
        lines += [row(name, e) for name, e in result.baselines]
    return "\n".join(lines)
