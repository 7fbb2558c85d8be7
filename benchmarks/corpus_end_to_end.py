"""Every corpus robot end to end from the command line, each answer re-checked.

    python benchmarks/corpus_end_to_end.py [--robots NAME ...] [--skip-explore]
                                           [--timeout S] [--out FILE.md]

For every robot of tests/robot_corpus.py's ``ALL_ROBOTS`` (the per-commit list, the
folders added since, the MJCF files of tests/data/robots_mjcf/, the SDF files of
tests/data/robots_sdf/, converted first by ``rsrkit convert``) this runs the ``rsrkit``
command in a subprocess, as a user would (or, with ``--in-process``, the same
``rsrkit.cli.main`` in this process), with no edit of the robot's files:

- ``dof --json``: the mobility must equal the hand count of docs/robot_corpus.md
  (``EXPECTED`` of tests/test_corpus_reference.py / tests/test_corpus_mjcf.py; for a
  CAD-rounded model, the mobility within its stated tolerance, with a warning that the
  exact one differs);
- ``fk --json`` at home and with every motor moved by +0.03 (rad or m; by -0.03 for a
  motor that +0.03 takes past a limit): the returned configuration is re-checked by the
  independent reference (tests/reference/closure.py: plain Pinocchio loop residuals for
  URDF folders, MuJoCo's own equality residuals for MJCF files, the qpos quaternions
  reordered; for SDF files also tests/reference/sdf_joints.py: every joint of the
  original SDF doing only what its type allows, the links posed by plain Pinocchio from
  the converted URDF), loops closed to 1e-6 of the robot's size and the motors where they
  were asked to be;
- ``ik --json`` to the pose fk returned for the perturbed motors (reachable by
  construction; the returned configuration re-checked: loops closed, frame on target) and
  to that position moved by 100 m (unreachable unless the robot has a free base: a clean
  refusal is the right answer there);
- ``export-mjcf``: MuJoCo must load the file, and its loops (equality residuals) must
  hold at its ``qpos0`` (1e-6 of the size) and after 200 steps (the exporter's own
  bound, ``LOOP_TOLERANCE`` [m]: soft loops stretch under the load they carry);
- ``explore`` (always a subprocess) on a free port of 127.0.0.1 (--port 0, the URL read
  from its output): one GET of the page, then the server is stopped (by the process id
  this script started).

Each cell is ``ok``, ``refused`` (the command's one-line reason), ``WRONG`` (an answer
that the re-check contradicts, or a traceback) or ``-`` (not run: a previous step gave
nothing to run it on). It prints the table and the counts, and with ``--out`` writes them
as Markdown. It takes minutes: it is a benchmark, not a test.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np
import pinocchio as pin

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rsrkit.interop.mjcf_validation import LOOP_TOLERANCE  # noqa: E402
from tests.reference import load_reference, loop_residual  # noqa: E402
from tests.reference.closure import load_mjcf_reference, mjcf_residual  # noqa: E402
from tests.reference.sdf_joints import joint_errors, read_sdf_ref  # noqa: E402
from tests.robot_corpus import (  # noqa: E402
    ALL_ROBOTS,
    CASSIE_DIR,
    EXTRA,
    MJCF_ROBOTS,
    REGISTERED,
    SDF_ROBOTS,
    model_path,
    sdf_file,
)
from tests.test_corpus_mjcf import EXPECTED as MJCF_EXPECTED  # noqa: E402
from tests.test_corpus_reference import EXPECTED as URDF_EXPECTED  # noqa: E402
from tests.test_corpus_sdf import EXPECTED as SDF_EXPECTED  # noqa: E402

COMMANDS = ("dof", "fk home", "fk moved", "ik reach", "ik far", "export-mjcf", "explore")
STEP = 0.03  # motor offset of "fk moved" [rad or m]
CLOSED = 1e-6  # loop residual [relative to the robot's size] that counts as closed
#: mobility of the robots whose hand count is not in a corpus table
OTHER_MOBILITY = {"rsr_single": 3, "rsr_double": 3, "rsr_double_uncoupled": 6, "cassie": None}


# --------------------------------------------------------------------------- running


IN_PROCESS = False  # --in-process: rsrkit.cli.main in this process (no interpreter start)


def _run_in_process(args: list[str]) -> tuple[int, str, str]:
    import contextlib
    import io
    import traceback

    from rsrkit.cli import main as cli_main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli_main(args)
        except SystemExit as exc:
            rc = exc.code if isinstance(exc.code, int) else 1
        except BaseException:
            traceback.print_exc()
            rc = 1
    return int(rc or 0), out.getvalue(), err.getvalue()


def _run(args: list[str], timeout: float) -> tuple[int, str, str]:
    if IN_PROCESS:
        return _run_in_process(args)
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "rsrkit", *args],
            capture_output=True,
            text=True,
            timeout=timeout,
            env=env,
            cwd=ROOT,
        )
    except subprocess.TimeoutExpired:
        return -1, "", f"timed out after {timeout:.0f} s"
    return proc.returncode, proc.stdout, proc.stderr


def _reason(rc: int, out: str, err: str) -> str:
    """The one-line reason of a refusal, or WRONG for a traceback."""
    text = (err or out).strip()
    if "Traceback (most recent call last)" in text:
        return "WRONG: traceback: " + text.splitlines()[-1][:160]
    lines = [ln for ln in text.splitlines() if ln.strip()]
    line = lines[-1] if lines else f"exit {rc}, no message"
    return "refused: " + re.sub(r"^rsrkit \S+: error: ", "", line)[:200]


# --------------------------------------------------------------------------- re-checks


class Checker:
    """The independent reference of one robot (None: nothing to re-check against)."""

    def __init__(self, name: str, model_arg: Path | None):
        self.kind, self.ref, self.scale, self.sdf = None, None, 1.0, None
        if model_arg is None:
            return
        try:
            if name in MJCF_ROBOTS:
                self.kind, self.ref = "mjcf", load_mjcf_reference(model_arg)
                self.scale = max(float(self.ref.model.stat.extent), 1e-3)
            else:
                self.kind, self.ref = "urdf", load_reference(model_arg)
            if name in SDF_ROBOTS:  # the original file's joints, too
                self.sdf = read_sdf_ref(sdf_file(name))
        except Exception as exc:
            self.kind, self.note = None, f"reference cannot read it: {exc}"

    def _sdf_errors(self, q: np.ndarray) -> dict[str, tuple[float, float]]:
        data = self.ref.model.createData()
        pin.framesForwardKinematics(self.ref.model, data, q)
        poses = {
            f.name: data.oMf[k]
            for k, f in enumerate(self.ref.model.frames)
            if f.type == pin.FrameType.BODY
        }
        return joint_errors(self.sdf, poses)

    def motor_error(self, q: list[float], names: list[str], motors: list[float]) -> float:
        """max |SDF displacement - asked| of the motors (0 without an SDF reference)."""
        if self.sdf is None:
            return 0.0
        errors = self._sdf_errors(np.asarray(q, dtype=float))
        return max(abs(errors[n][1] - m) for n, m in zip(names, motors, strict=True))

    def free_base(self) -> bool:
        if self.kind == "mjcf":
            return bool(np.any(np.asarray(self.ref.model.jnt_type) == 0))
        return False

    def _mj_qpos(self, q: np.ndarray) -> np.ndarray:
        """Pinocchio's q (quaternions x y z w) as MuJoCo's qpos (w x y z)."""
        model, out, k = self.ref.model, np.array(q, dtype=float), 0
        for j in range(model.njnt):
            kind = int(model.jnt_type[j])
            if kind == 0:  # free: position then quaternion
                out[k + 3 : k + 7] = np.roll(q[k + 3 : k + 7], 1)
                k += 7
            elif kind == 1:
                out[k : k + 4] = np.roll(q[k : k + 4], 1)
                k += 4
            else:
                k += 1
        return out

    def residual(self, q: list[float]) -> float | None:
        """max |loop residual| at q relative to the robot's size, or None (unchecked)."""
        if self.kind is None or len(q) != self.ref.nq:
            return None
        q = np.asarray(q, dtype=float)
        if self.kind == "mjcf":
            r = mjcf_residual(self.ref, self._mj_qpos(q))
        else:
            r = loop_residual(self.ref, q)
        if self.sdf is not None:
            r = np.concatenate([r, [e for e, _ in self._sdf_errors(q).values()]])
        return float(np.max(np.abs(r))) / self.scale if r.size else 0.0

    def frame(self, q: list[float], name: str) -> np.ndarray | None:
        """World position of frame ``name`` at q (None: the reference has no such frame)."""
        if self.kind == "urdf" and self.ref.model.existFrame(name) and len(q) == self.ref.nq:
            data = self.ref.model.createData()
            pin.framesForwardKinematics(self.ref.model, data, np.asarray(q, dtype=float))
            return np.array(data.oMf[self.ref.model.getFrameId(name)].translation)
        if self.kind == "mjcf" and len(q) == self.ref.nq:
            import mujoco

            body = mujoco.mj_name2id(self.ref.model, mujoco.mjtObj.mjOBJ_BODY, name)
            if body < 0:
                return None
            mjcf_residual(self.ref, self._mj_qpos(np.asarray(q, dtype=float)))  # forward
            return np.array(self.ref.data.xpos[body])
        return None


def _check_fk(chk: Checker, doc: dict, motors: list[float] | None) -> str:
    res = chk.residual(doc["q"])
    if res is None:
        return "ok (unchecked: no reference layout)"
    if res > CLOSED:
        return f"WRONG: loops open by {res:.2g} in the reference"
    if motors is not None and np.max(np.abs(np.subtract(doc["motors"], motors))) > 1e-6:
        return "WRONG: motors not where asked"
    if motors is not None and chk.motor_error(doc["q"], doc["motor_names"], motors) > 1e-6:
        return "WRONG: motors not where asked in the SDF's joints"
    return "ok"


def _check_mjcf_file(path: Path) -> str:
    import mujoco

    try:
        ref = load_mjcf_reference(path)
    except Exception as exc:
        return f"WRONG: MuJoCo cannot load the export: {str(exc).splitlines()[0][:150]}"
    scale = max(float(ref.model.stat.extent), 1e-3)
    if not ref.equalities:
        return "ok (no loops to hold)"
    start = float(np.max(np.abs(mjcf_residual(ref, ref.neutral())))) / scale
    # after the steps: MuJoCo's soft loops stretch under the load they carry (an
    # unactuated robot falling: up to 1.1e-3 m in IIT SoftFoot's first 0.025 s, then
    # settling), so the bound is the exporter's own, in metres (why that value:
    # rsrkit.interop.mjcf_validation), not a fraction of the size
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    mujoco.mj_resetData(model, data)
    if model.nkey:
        mujoco.mj_resetDataKeyframe(model, data, 0)
    for _ in range(200):
        mujoco.mj_step(model, data)
    after = float(np.max(np.abs(mjcf_residual(ref, np.array(data.qpos)))))
    if not np.all(np.isfinite(data.qpos)):
        return "WRONG: the export diverges in MuJoCo"
    if start > 1e-6 or after > LOOP_TOLERANCE:
        return f"WRONG: loops open in MuJoCo ({start:.2g} at qpos0, {after:.2g} after 200 steps)"
    return "ok"


# --------------------------------------------------------------------------- one robot


def _mobility(name: str) -> int | None:
    if name in URDF_EXPECTED:
        return URDF_EXPECTED[name]["mob"]
    if name in MJCF_EXPECTED:
        return MJCF_EXPECTED[name]["mob"]
    if name in SDF_EXPECTED:
        return SDF_EXPECTED[name]["mob"]
    return OTHER_MOBILITY.get(name)


def _explore(model: list[str], timeout: float) -> str:
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    proc = subprocess.Popen(
        [sys.executable, "-m", "rsrkit", "explore", *model, "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env=env,
        cwd=ROOT,
        start_new_session=True,
    )
    try:
        deadline, seen = time.monotonic() + timeout, []
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            seen.append(line)
            url = re.search(r"http://127\.0\.0\.1:\d+/\S*", line)
            if url:
                with urllib.request.urlopen(url.group(0), timeout=30) as page:
                    body = page.read()
                if page.status != 200 or b"<html" not in body[:2000].lower():
                    return f"WRONG: GET {url.group(0)} gave {page.status}"
                return "ok"
        proc.wait(timeout=5)
        return _reason(proc.returncode or 1, "".join(seen), "")
    except Exception as exc:
        return f"WRONG: {type(exc).__name__}: {exc}"[:200]
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)


def robot_row(name: str, workdir: Path, timeout: float, explore: bool) -> dict[str, str]:
    """Run every command on robot ``name``; cell text per command."""
    row = dict.fromkeys(COMMANDS, "-")
    if name in REGISTERED:
        folder = workdir / "registered"
        if not folder.is_dir():
            _run(["generate", "--out", str(folder)], timeout)
        path = folder / name
    elif name in EXTRA:  # example-robot-data's Cassie, converted by the command line
        path = workdir / name
        if not path.is_dir():
            rc, out, err = _run(["convert", str(CASSIE_DIR / "cassie_v2.sdf"), str(path)], timeout)
            if rc != 0:
                row["dof"] = "convert " + _reason(rc, out, err)
                return row
    elif name in SDF_ROBOTS:  # a Gazebo SDF file, converted by the command line
        path = workdir / name
        if not path.is_dir():
            motors = ",".join(SDF_ROBOTS[name][1])
            rc, out, err = _run(
                ["convert", str(sdf_file(name)), str(path), "--motors", motors], timeout
            )
            if rc != 0:
                row["dof"] = "convert " + _reason(rc, out, err)
                return row
    else:
        path = model_path(name)
    model = ["--model", str(path)]  # no flag: a CAD-rounded model picks its tolerance
    chk = Checker(name, path if name not in EXTRA else None)

    rc, out, err = _run(["dof", "--json", *model], timeout)
    if rc == 0:
        doc = json.loads(out)
        mob, expected = doc["mobility"], _mobility(name)
        # a CAD-rounded model: the hand count within the stated tolerance, with a warning
        # that the exact rank differs (docs/dof.md)
        near = doc["mobility_within_tolerance"]["mobility"]
        warned = near == expected and mob != near and bool(doc["warnings"])
        row["dof"] = (
            "ok"
            if expected is None or mob == expected or warned
            else f"WRONG: mobility {mob}, hand count {expected}"
        )
    else:
        row["dof"] = _reason(rc, out, err)

    rc, out, err = _run(["fk", "--json", *model], timeout)
    if rc != 0:
        row["fk home"] = _reason(rc, out, err)
        home = None
    else:
        home = json.loads(out)
        row["fk home"] = _check_fk(chk, home, None)
    moved = None
    if home is not None and home["motors"]:
        signs = [1.0] * len(home["motors"])
        for _ in range(len(signs) + 1):  # +STEP; -STEP for a motor + takes past a limit
            motors = [m + sign * STEP for m, sign in zip(home["motors"], signs, strict=True)]
            rc, out, err = _run(
                ["fk", "--json", *model, "--motors", *[repr(m) for m in motors]], timeout
            )
            past = re.search(r"(\S+) = \S+ \S+ is outside its limits", err + out)
            if rc == 0 or past is None or past.group(1) not in home["motor_names"]:
                break
            k = home["motor_names"].index(past.group(1))
            if signs[k] < 0:
                break
            signs[k] = -1.0
        if rc != 0:
            row["fk moved"] = _reason(rc, out, err)
        else:
            moved = json.loads(out)
            row["fk moved"] = _check_fk(chk, moved, motors)

    target = moved or home
    if target is not None and target["frames"]:
        frame, pose = next(iter(target["frames"].items()))
        pos = [repr(v) for v in pose["position"]]
        rot = [repr(v) for row_ in pose["rotation"] for v in row_]
        rc, out, err = _run(
            ["ik", "--json", *model, "--frame", frame, "--position", *pos, "--rotation", *rot],
            timeout,
        )
        if rc != 0:
            row["ik reach"] = _reason(rc, out, err)
        else:
            doc = json.loads(out)
            cell = _check_fk(chk, doc, None)
            where = chk.frame(doc["q"], frame)
            if cell == "ok" and where is not None:
                miss = float(np.linalg.norm(where - np.array(pose["position"])))
                if miss > 1e-6 * max(chk.scale, 1.0):
                    cell = f"WRONG: {frame} {miss:.2g} m from the target in the reference"
            row["ik reach"] = cell
        far = [repr(v + 100.0) for v in pose["position"]]
        rc, out, err = _run(["ik", "--json", *model, "--frame", frame, "--position", *far], timeout)
        if rc == 0:
            row["ik far"] = (
                "ok (free base reaches it)"
                if chk.free_base()
                else "WRONG: a target 100 m away reported reached"
            )
        elif rc == 2 or rc == 1:
            row["ik far"] = "ok (" + _reason(rc, out, err)[len("refused: ") :][:120] + ")"
        else:
            row["ik far"] = _reason(rc, out, err)

    xml = workdir / f"{name}.export.xml"
    rc, out, err = _run(["export-mjcf", *model, "--out", str(xml), "--meshes", "none"], timeout)
    row["export-mjcf"] = _check_mjcf_file(xml) if rc == 0 else _reason(rc, out, err)
    if explore:
        row["explore"] = _explore(model, timeout)
    return row


# --------------------------------------------------------------------------- table


def _short(cell: str) -> str:
    return cell.split(":")[0].split(" (")[0]


def render(rows: dict[str, dict[str, str]], seconds: float) -> str:
    """The Markdown table (short cells), the counts and every refusal/failure in full."""
    lines = ["| robot | " + " | ".join(COMMANDS) + " |", "| --- " * (len(COMMANDS) + 1) + "|"]
    counts: dict[str, int] = {"ok": 0, "ok*": 0, "refused": 0, "WRONG": 0, "-": 0}
    details = []
    for name, row in rows.items():
        cells = []
        for cmd in COMMANDS:
            cell = row[cmd]
            kind = _short(cell)
            kind = "refused" if kind.startswith("convert refused") else kind
            kind = "ok*" if kind == "ok" and "unchecked" in cell else kind
            counts[kind] = counts.get(kind, 0) + 1
            cells.append(kind)
            if kind in ("refused", "WRONG"):
                details.append(f"- `{name}` {cmd}: {cell}")
        lines.append(f"| `{name}` | " + " | ".join(cells) + " |")
    total = sum(counts.values())
    lines += [
        "",
        f"{len(rows)} robots x {len(COMMANDS)} commands = {total} cells: "
        + ", ".join(f"{v} {k}" for k, v in counts.items())
        + f"; {seconds:.0f} s. ok* = answered, but the reference could not re-check it "
        "(its configuration layout differs from rsrkit's).",
        "",
        *details,
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", nargs="+", default=list(ALL_ROBOTS), metavar="NAME")
    parser.add_argument("--skip-explore", action="store_true")
    parser.add_argument("--timeout", type=float, default=120.0, help="per command [s]")
    parser.add_argument("--out", type=Path, help="also write the table (Markdown)")
    parser.add_argument(
        "--in-process",
        action="store_true",
        help="call rsrkit.cli.main in this process instead of one subprocess per command "
        "(the same entry point, without an interpreter start; explore stays a subprocess)",
    )
    args = parser.parse_args(argv)
    global IN_PROCESS
    IN_PROCESS = args.in_process
    unknown = [n for n in args.robots if n not in ALL_ROBOTS]
    if unknown:
        parser.error(f"not corpus robots: {unknown}; valid: {', '.join(ALL_ROBOTS)}")
    start, rows = time.monotonic(), {}
    with tempfile.TemporaryDirectory(prefix="rsrkit-e2e-") as tmp:
        for name in args.robots:
            t0 = time.monotonic()
            rows[name] = robot_row(name, Path(tmp), args.timeout, not args.skip_explore)
            print(
                f"{name:32s} {time.monotonic() - t0:6.1f} s  "
                + "  ".join(_short(rows[name][c]) for c in COMMANDS),
                flush=True,
            )
    text = render(rows, time.monotonic() - start)
    print(text)
    if args.out:
        args.out.write_text(text + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
