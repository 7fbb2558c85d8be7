"""Forward-kinematics speed, side by side in one run (issue 15; not a test).

Run: python benchmarks/fk_speed.py [--samples N] [--steps N] [--rounds N]

Prints the median time per solve of
- rsrkit (the native engine, through the public ``forward_kinematics``),
- the C++ limit: the same engine (``fk_engine.hpp``) in a standalone program with no
  Python in the loop (benchmarks/native/fk_limit.cpp, built here with CMake against the pip
  wheels; skipped with a message when it cannot be built),
- MuJoCo's projection: ``mj_kinematics`` + ``mj_makeConstraint`` and a Newton step on the
  equality constraints of rsrkit's MJCF export, from Python (no mode control; 3-RSR only),
- rsrkit's pure-Python path (``native.python_only()``),
for the single and double layer, cold (from home: with the family's closed-form
prediction, and without it along the home tangent) and warm (along a Lissajous path, the
previous solution as warm start), and for a 12-motor legged robot near home
(digit_like_2legs); then the batched throughput. Ratios are against the C++ limit. Each
figure is the smallest median over ``--rounds`` interleaved rounds (contention only adds).
Cold, predicted: the 3-RSR family's closed-form prediction, which both run in C++
(rsrkit/rsr/native/stack_kernels.hpp, through the engine's predictor.hpp); the Python
path runs it too when the family's kernels are loaded (else rsrkit.rsr.closed_form).
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _timing import fk_engine_header, median_us

import rsrkit
from rsrkit.core.solve import native
from rsrkit.rsr import native as rsr_native

ROOT = Path(__file__).resolve().parents[1]
LIMIT_SOURCE = ROOT / "benchmarks" / "native" / "fk_limit.cpp"
ENGINE_DIR = ROOT / "src" / "rsrkit" / "core" / "solve" / "native"
FAMILY_DIR = ROOT / "src" / "rsrkit" / "rsr" / "native"
DIGIT = ROOT / "tests" / "data" / "robots" / "digit_like_2legs"


# -- the C++ limit --------------------------------------------------------------------------
def build_limit(out_dir: Path) -> tuple[Path | None, str]:
    """Build fk_limit.cpp with CMake like the extension (CMakeLists.txt's fk_limit target:
    the same flags, plus Boost.Serialization to load the model), unless a build newer than
    its sources is there; (program, '') or (None, why not)."""
    program = out_dir / "fk_limit"
    sources = (
        LIMIT_SOURCE,
        *ENGINE_DIR.glob("*.hpp"),
        FAMILY_DIR / "stack_kernels.hpp",
        ROOT / "CMakeLists.txt",  # its flags
    )
    if program.exists() and all(program.stat().st_mtime > s.stat().st_mtime for s in sources):
        return program, ""
    configure = ["cmake", "-S", str(ROOT), "-B", str(out_dir), "-DRSRKIT_FK_LIMIT=ON"]
    configure.append(f"-DPython_EXECUTABLE={sys.executable}")
    build = ["cmake", "--build", str(out_dir), "--target", "fk_limit", "--parallel", "2"]
    for step, command in (("configure", configure), ("build", build)):
        done = subprocess.run(command, capture_output=True, text=True, check=False)
        if done.returncode != 0:
            text = done.stdout + done.stderr
            first = next((ln for ln in text.splitlines() if "error" in ln.lower()), text[-200:])
            return None, f"cmake {step} failed: {first.strip()}"
    return program, ""


def _spec_lines(mech) -> list[str]:
    engine = native.engine_of(mech)
    assert engine is not None
    spec = native._spec(mech)
    lines = []
    for ja, A, jb, B, six in spec.loops:
        a, b = " ".join(map(repr, A.ravel().tolist())), " ".join(map(repr, B.ravel().tolist()))
        lines.append(f"loop {ja} {a} {jb} {b} {int(six)}")
    for c in spec.couplings:
        lines.append("coupling " + " ".join(repr(float(x)) for x in c))
    for rows, cols in spec.blocks:  # the passive block's independent blocks
        lines.append(f"block {len(rows)} " + " ".join(str(i) for i in [*rows, *cols]))
    if spec.predictor is not None:  # the 3-RSR family's compiled prediction
        p = rsr_native.prediction_arguments(mech)
        numbers = [p["R"], p["l"], p["triangle"], int(p["coupled"]), *p["U"].ravel()]
        numbers += [p["motors"], p["nq"]]
        lines.append("predictor " + " ".join(repr(float(x)) for x in numbers))
        for inputs, passive, joint, parent, idx_q, frame, placement in p["layers"]:
            numbers = [*inputs, *passive, joint, parent, idx_q, *frame.ravel(), *placement.ravel()]
            lines.append("predictor_layer " + " ".join(repr(float(x)) for x in numbers))
    for key in type(spec).FIELDS:
        if key in ("loops", "couplings", "blocks", "predictor"):
            continue
        # C++ streams do not read "inf": the largest double stands for it
        flat = np.clip(np.asarray(getattr(spec, key), dtype=float).ravel(), -1.0e308, 1.0e308)
        lines.append(f"{key} " + " ".join(repr(float(x)) for x in flat))
    return lines


def run_limit(program: Path, mech, cases: dict[str, dict], rounds: int, work: Path):
    """{case: (us per solve, mean iterations, finished, rows)} from the C++ program."""
    model_file, spec_file, case_file = work / "model.bin", work / "spec.txt", work / "cases.txt"
    mech.model.saveToBinary(str(model_file))
    spec_file.write_text("\n".join(_spec_lines(mech)) + "\n")
    engine = native.engine_of(mech)
    relative = mech.tolerance
    lines = []
    for name, case in cases.items():
        code = engine.requested[None]
        lines.append(
            f"case {name} {int(case['warm'])} {code} {relative * mech.scale!r} {relative!r} "
            f"{int(case.get('predict', False))}"
        )
        for motors in case["motors"]:
            lines.append("m " + " ".join(map(repr, motors.tolist())))

    case_file.write_text("\n".join(lines) + "\n")
    done = subprocess.run(
        [str(program), str(model_file), str(spec_file), str(case_file), str(rounds)],
        capture_output=True,
        text=True,
        check=True,
    )
    out = {}
    for line in done.stdout.splitlines():
        name, us, its, finished, rows = line.split()
        out[name] = (float(us), float(its), int(finished), int(rows))
    return out


# -- MuJoCo's projection ------------------------------------------------------------------------
class MujocoProjection:
    """Newton on the equality constraints of rsrkit's MJCF export, motors held."""

    def __init__(self, mech):
        import mujoco

        from rsrkit.interop.mjcf import mjcf_xml, motor_joints

        self.mj = mujoco
        self.m = mujoco.MjModel.from_xml_string(mjcf_xml(mech.design))
        self.m.opt.jacobian = mujoco.mjtJacobian.mjJAC_DENSE
        self.m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        self.m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_LIMIT)
        self.d = mujoco.MjData(self.m)
        ids = [
            mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_JOINT, n)
            for n in motor_joints(mech.design)
        ]
        self.motor_q = np.array([self.m.jnt_qposadr[j] for j in ids])
        motor_v = [self.m.jnt_dofadr[j] for j in ids]
        self.passive = np.setdiff1d(np.arange(self.m.nv), motor_v)
        self.home = self.m.key_qpos[0].copy() if self.m.nkey else self.m.qpos0.copy()
        self.tol = mech.tolerance * mech.scale
        self.dv = np.zeros(self.m.nv)

    def solve(self, motors, qpos=None, max_iter=30) -> tuple[np.ndarray, int]:
        mj, m, d = self.mj, self.m, self.d
        d.qpos[:] = self.home if qpos is None else qpos
        d.qpos[self.motor_q] = motors
        for it in range(max_iter + 1):
            mj.mj_kinematics(m, d)
            mj.mj_comPos(m, d)
            mj.mj_makeConstraint(m, d)
            r = d.efc_pos[: d.nefc]
            if np.max(np.abs(r)) <= self.tol or it == max_iter:
                return d.qpos.copy(), it
            J = d.efc_J[: d.nefc * m.nv].reshape(d.nefc, m.nv)[:, self.passive]
            if J.shape[0] == J.shape[1]:
                self.dv[self.passive] = -np.linalg.solve(J, r)
            else:
                self.dv[self.passive] = -np.linalg.lstsq(J, r, rcond=None)[0]
            mj.mj_integratePos(m, d.qpos, self.dv, 1.0)
        return d.qpos.copy(), max_iter


# -- timing ----------------------------------------------------------------------------------


def _warm_us(solve, path) -> float:
    state = solve(path[0], None)
    times = []
    for motors in path[1:]:
        start = time.perf_counter()
        state = solve(motors, state)
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e6


def _lissajous(home: np.ndarray, steps: int, amplitude: float) -> np.ndarray:
    t = np.linspace(0.0, 2.0 * math.pi, steps)[:, None]
    k = np.arange(home.size)[None, :]
    return home + amplitude * np.sin((1 + k % 3) * t + 0.7 * k)


def _cases(mech, samples: int, steps: int, spread: float, amplitude: float, seed: int):
    rng = np.random.default_rng(seed)
    home = mech.motor_values(mech.q0)
    lo, hi = mech.motor_bounds
    cold = np.clip(home + rng.uniform(-spread, spread, (samples, home.size)), lo, hi)
    path = np.clip(_lissajous(home, steps, amplitude), lo, hi)
    return cold, path


def _time_rounds(mech, mj, cases, cold, path, args, limit) -> dict[str, dict[str, list[float]]]:
    """{case: {solver: [median us of each round]}} for rsrkit, Python, MuJoCo and the C++
    limit (``limit()``: one round of the C++ program), the rounds interleaved."""
    rows: dict[str, dict[str, list[float]]] = {c: {} for c in cases}
    few = max(20, args.samples // 4)

    def fk(motors, state=None, **options):
        return mech.forward_kinematics(motors, q0=state, **options)

    for _ in range(args.rounds):
        for case, (us, iterations, finished, n) in limit().items():
            rows[case].setdefault("limit", []).append(us)
            rows[case]["iterations"] = [iterations]
            rows[case]["finished"] = [finished / n]
        for case in cases:
            r = rows[case]
            if case == "warm":
                r.setdefault("rsrkit", []).append(_warm_us(fk, path))
                with native.python_only():
                    r.setdefault("python", []).append(_warm_us(fk, path[:few]))
                if mj is not None:
                    r.setdefault("mujoco", []).append(
                        _warm_us(lambda m, s: mj.solve(m, s)[0], path)
                    )
                continue
            predict = case == "cold_predicted"
            r.setdefault("rsrkit", []).append(
                median_us(lambda m, p=predict: fk(m, predict=p), cold)
            )
            with native.python_only():
                r.setdefault("python", []).append(
                    median_us(lambda m, p=predict: fk(m, predict=p), cold[:few])
                )
            if mj is not None:
                r.setdefault("mujoco", []).append(median_us(mj.solve, cold))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=200, help="cold inputs per case")
    parser.add_argument("--steps", type=int, default=1000, help="warm path steps")
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds")
    args = parser.parse_args()
    if not fk_engine_header("compare"):
        return
    work = Path(tempfile.mkdtemp(prefix="rsrkit-fk-"))
    program, why = (
        build_limit(ROOT / "build" / "benchmarks")
        if shutil.which("cmake")
        else (
            None,
            "no cmake on PATH",
        )
    )
    if program is None:
        print(f"C++ limit skipped: {why}")
    mechs = {
        "single": (rsrkit.load("rsr_single"), 0.3, 0.15),
        "double": (rsrkit.load("rsr_double"), 0.3, 0.15),
        "digit_like_2legs": (rsrkit.load(DIGIT), 0.05, 0.02),
    }
    table: dict[tuple[str, str], dict[str, float]] = {}
    for label, (mech, spread, amplitude) in mechs.items():
        cold, path = _cases(mech, args.samples, args.steps, spread, amplitude, seed=0)
        mech.forward_kinematics(cold[0])
        mj = MujocoProjection(mech) if hasattr(mech, "design") else None
        cases = {
            "cold_predicted": {"warm": False, "motors": cold, "predict": True},
            "cold_tangent": {"warm": False, "motors": cold},
            # predict, as a Python call: a family's closed form where it agrees (forward.py)
            "warm": {"warm": True, "motors": path, "predict": True},
        }
        if mech.native_predictor is None:
            del cases["cold_predicted"]

        def limit(mech=mech, cases=cases):
            return run_limit(program, mech, cases, 1, work) if program else {}

        rows = _time_rounds(mech, mj, cases, cold, path, args, limit)
        for case in cases:
            table[(label, case)] = {k: min(v) for k, v in rows[case].items()}

    print("\nus per solve (median; ratio to the C++ limit in brackets)")
    columns = ("C++ limit", "rsrkit", "MuJoCo proj.", "Python path")
    print(f"{'mechanism':18s} {'case':15s}" + "".join(f"{c:>17s}" for c in columns) + "  iter.")
    for (label, case), e in table.items():
        cells = [_cell(e, key) for key in ("limit", "rsrkit", "mujoco", "python")]
        iterations = e.get("iterations", float("nan"))
        print(f"{label:18s} {case:15s}" + "".join(cells) + f"  {iterations:.2f}")
    batch_throughput(mechs["single"][0], args)
    print(f"load average {os.getloadavg()[0]:.2f} at the end")


def _cell(entry: dict[str, float], key: str) -> str:
    if key not in entry:
        return f"{'n/a':>17s}"
    limit = entry.get("limit")
    ratio = f" ({entry[key] / limit:5.1f}x)" if limit and key != "limit" else ""
    return f"{entry[key]:8.1f}{ratio:>9s}"


def batch_throughput(mech, args) -> None:
    """Solves per second of forward_kinematics_batch on the single layer."""
    home = mech.motor_values(mech.q0)
    n = 20000
    path = _lissajous(home, n, 0.15)
    rng = np.random.default_rng(1)
    cold = home + rng.uniform(-0.3, 0.3, (n, 3))
    print("\nbatched forward kinematics, single layer (solves per second, best of rounds)")
    for label, rows, options in (
        ("warm chain, 1 thread", path, {"warm": True}),
        (
            "independent, tangent start, 1 thread",
            cold,
            {"warm": False, "predict": False, "threads": 1},
        ),
        (
            "independent, tangent start, 2 threads",
            cold,
            {"warm": False, "predict": False, "threads": 2},
        ),
        ("independent, predicted, 1 thread", cold, {"warm": False, "threads": 1}),
        ("independent, predicted, 2 threads", cold, {"warm": False, "threads": 2}),
    ):
        best = math.inf
        for _ in range(max(1, args.rounds // 2)):
            start = time.perf_counter()
            out = mech.forward_kinematics_batch(rows, **options)
            best = min(best, time.perf_counter() - start)
        print(
            f"  {label:40s} {n / best:12.0f} /s  ({out.native_rows}/{n} native, "
            f"{int(out.converged.sum())} converged)"
        )


def claims(quick: bool = True) -> list[dict]:
    """Issue 23's "warm FK at the closed form's cost" (see benchmarks/measured.py): a
    predicted (cold) and a warm FK call from Python, re-check included, against one
    closed-form pose of the same layer count (``Stack.predict``, the native kernels)."""
    out = []
    samples, steps = (100, 200) if quick else (400, 1000)
    for layers, label in ((1, "single"), (2, "double")):
        mech = rsrkit.load("rsr_single" if layers == 1 else "rsr_double")
        cold, path = _cases(mech, samples, steps, 0.3, 0.15, 3)
        predict, solve = mech.predict, mech.forward_kinematics
        # interleaved rounds, the least of each: a machine that changes speed between
        # seconds (this VM's host does) moves the three alike
        pose = predicted = warm = math.inf
        for _ in range(5):
            pose = min(pose, median_us(predict, [cold[0]] * 2000))
            predicted = min(predicted, median_us(solve, cold))
            warm = min(warm, _warm_us(lambda m, st, f=solve: f(m, q0=st), path))
        for case, us in (("predicted", predicted), ("warm", warm)):
            ratio = us / pose
            out.append(
                {
                    "claim": f"{case} FK call / one closed-form pose ({label} layer)",
                    "figure": f"{ratio:.1f}x ({us:.1f} / {pose:.1f} us)",
                    "target": "<= 2x",
                    "met": ratio <= 2.0,
                }
            )
    return out


if __name__ == "__main__":
    main()
