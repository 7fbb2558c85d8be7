"""Numbers for docs/comparison.md: load times and agreement with the second engines.

    python benchmarks/second_opinion.py

Measures, for rsr_single, rsr_double and rsr_double_uncoupled (paper preset):
- load time of rsrkit (URDF + YAML, home closure solved), of Pinocchio's URDF parser
  alone, of Pinocchio's MJCF parser with constraints, and of MuJoCo's compiler;
- rsrkit FK time, MuJoCo settle time (wall and simulated) at a grid of inputs;
- the largest MuJoCo - rsrkit platform pose difference over that grid (zero gravity),
  and the largest knee gap of Pinocchio's MJCF constraints at rsrkit's FK;
- with gravity, the servo sag against the closed-chain statics T^T g / kp (at the target:
  first order in the sag).
Gepetto's toolbox-parallel-robots is tried too and reported as importable or not.
"""

from __future__ import annotations

import itertools
import tempfile
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import rsrkit
from rsrkit.interop.mjcf import MjcfSettings, mjcf_xml, write_mjcf
from rsrkit.interop.second_opinion import agreement


def _best_of(fn, repeat: int = 5) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    import mujoco

    from rsrkit.interop.mujoco_check import load_model, settle

    offsets = np.radians([-10.0, 0.0, 10.0])
    grid = [np.array(c) for c in itertools.product(offsets, repeat=3)]
    print(f"MuJoCo {mujoco.__version__}, Pinocchio {pin.__version__}")
    for name in ("rsr_single", "rsr_double", "rsr_double_uncoupled"):
        folder = rsrkit.models_dir() / name
        mech = rsrkit.load(name)
        design = mech.design
        with tempfile.TemporaryDirectory() as tmp:
            path = write_mjcf(design, Path(tmp) / "m.xml")
            t_mjcf_pin = _best_of(lambda p=path: pin.buildModelAndConstraintsFromMJCF(str(p)))
            t_mj = _best_of(lambda p=path: mujoco.MjModel.from_xml_path(str(p)))
        t_load = _best_of(lambda f=folder: rsrkit.load(f))
        t_urdf = _best_of(lambda f=folder: pin.buildModelFromUrdf(str(f / "robot.urdf")))
        print(
            f"\n{name}: load rsrkit {t_load * 1e3:.1f} ms, Pinocchio URDF only "
            f"{t_urdf * 1e3:.1f} ms, Pinocchio MJCF+constraints {t_mjcf_pin * 1e3:.1f} ms, "
            f"MuJoCo compile {t_mj * 1e3:.1f} ms"
        )
        model = load_model(mjcf_xml(design, MjcfSettings(gravity=False)))
        worst = np.zeros(3)
        t_fk, t_settle, sim = [], [], []
        home = design.layer.home_input
        for off in grid:
            beta = np.resize(home + off, len(mech.actuation.motors))
            t0 = time.perf_counter()
            mech.forward_kinematics(beta)
            t_fk.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            rest = settle(model, beta)
            t_settle.append(time.perf_counter() - t0)
            sim.append(rest.time)
            a = agreement(mech, beta)
            worst = np.maximum(worst, [a.position_error, a.rotation_error, a.mjcf_loop_residual])
        print(
            f"  {len(grid)} inputs (home +- 10 deg per leg): MuJoCo - rsrkit <= {worst[0]:.1e} m, "
            f"{worst[1]:.1e} rad; Pinocchio MJCF knee gap <= {worst[2]:.1e} m"
        )
        print(
            f"  rsrkit FK median {np.median(t_fk) * 1e3:.2f} ms; MuJoCo settle median "
            f"{np.median(t_settle) * 1e3:.0f} ms wall, {np.median(sim):.2f} s simulated"
        )
        settings = MjcfSettings(gravity=True)
        gmodel = load_model(mjcf_xml(design, settings))
        beta = np.resize(home + np.radians([-5.0, 5.0, 0.0]), len(mech.actuation.motors))
        rest = settle(gmodel, beta)
        fk = mech.forward_kinematics(beta)
        g = pin.computeGeneralizedGravity(mech.model, mech.model.createData(), fk.q)
        kp = gmodel.actuator_gainprm[:, 0]  # derived from each motor's reflected inertia
        predicted = fk.tangent.T @ g / kp
        sag = beta - rest.inputs
        pose_off = max(
            np.linalg.norm(a.translation - b.translation)
            for a, b in zip(rest.platforms, fk.platforms, strict=True)
        )
        print(
            f"  gravity, kp {kp.min():.3g}-{kp.max():.3g} N m/rad: sag "
            f"{np.abs(sag).max():.2e} rad, "
            f"statics T^T g/kp off by {np.abs(sag - predicted).max():.1e} rad; pose vs FK(ctrl) "
            f"{pose_off:.1e} m"
        )
    try:
        import toolbox_parallel_robots  # noqa: F401

        print("\ntoolbox-parallel-robots: importable")
    except ImportError as exc:
        print(f"\ntoolbox-parallel-robots: not importable: {type(exc).__name__}: {exc}")


if __name__ == "__main__":
    main()
