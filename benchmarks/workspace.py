"""Workspace sweep timings, side by side (not a test).

Run: python benchmarks/workspace.py [--samples N] [--check N]

For the paper's double layer (and the single for comparison), in one run:
- the classification of N random inputs (default 10^5; the target of issue 15 is
  <= 0.7 s for 10^5 double-layer samples, collisions included) by the native kernels
  (all cores, and one thread) against the numpy reference, and that the labels are
  identical; the numpy reference's parts: the closed-form poses, the leg-equation
  conditioning, the collision test;
- the collision test screened by bounding spheres and disc slabs (what the sweep runs)
  against the same exact tests on every pair and every sample (the test before the
  screening), on the same samples: their ratio, and that the labels are identical;
- the Monte Carlo volume (it classifies the designed-mode input sets of its own targets);
- Pinocchio's closure solve on a random subset (the verification path), its ratio to
  the closed form and the largest difference.
"""

from __future__ import annotations

import argparse
import itertools
import os
import platform
import time

import numpy as np

import rsrkit
from rsrkit.reports import format_reports
from rsrkit.rsr import closed_form, collisions, native
from rsrkit.rsr import workspace as ws


def _exhaustive(poses, knees, params) -> np.ndarray:
    """The collision test without screening: every pair's exact test on every sample."""
    layers = len(poses.platforms)
    start, end, radius, _, centres, normals = collisions._points(poses, knees, params)
    R, h = params.base_radius, 0.5 * params.platform_thickness
    cap_a, cap_b, disc_part, disc_index, ground = collisions.pair_tables(layers)
    hit = (np.minimum(start[ground, 2], end[ground, 2]) - radius[ground, None] < -h).any(axis=0)
    up = np.array([0.0, 0.0, 1.0])[:, None]
    for k in range(1, layers + 1):
        hit |= centres[k, 2] - collisions._disc_extent(normals[k], up, R, h) < -h
    for a, b in itertools.combinations(range(layers + 1), 2):
        hit |= collisions._discs_meet(centres[a], normals[a], centres[b], normals[b], R, h)
    for p, k in zip(disc_part, disc_index, strict=True):
        hit |= collisions._capsule_meets_disc(
            start[p], end[p], radius[p], centres[k], normals[k], R, h
        )
    for a, b in zip(cap_a, cap_b, strict=True):
        d = collisions._segment_distance(start[a], end[a], start[b], end[b])
        hit |= d < radius[a] + radius[b]
    return hit


def _time(fn, *args):
    tick = time.perf_counter()
    out = fn(*args)
    return out, time.perf_counter() - tick


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=100_000, help="inputs swept")
    parser.add_argument("--check", type=int, default=100, help="samples solved by Pinocchio")
    args = parser.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"python {platform.python_version()}, load average {os.getloadavg()[0]:.1f}"
    )
    params = rsrkit.PAPER
    print(f"3-RSR kernels: {native.kernels_status()}")
    for name, layers in (("rsr_double", 2), ("rsr_single", 1)):
        beta = ws.input_samples(params, args.samples, seed=1)
        result, t_classify = _time(ws.sweep_inputs, beta, params, layers)
        target = " (target <= 0.7 s)" if layers == 2 and args.samples == 100_000 else ""
        print(
            f"\n{name}: {args.samples} inputs classified in {t_classify:.2f} s{target}, "
            f"{native.threads_for(args.samples)} thread(s)"
        )
        with native.python_only():
            reference, t_numpy = _time(ws.sweep_inputs, beta, params, layers)
        same = bool(np.array_equal(result.label, reference.label))
        kernel = native.coupled_stack(params, layers)
        if kernel is not None:
            _, t_serial = _time(kernel.classify, beta)
            print(
                f"  native {t_classify:.2f} s ({t_serial:.2f} s on one thread) vs numpy "
                f"{t_numpy:.2f} s: {t_numpy / t_classify:.1f}x; identical labels: {same}"
            )
        with native.python_only():
            poses, t_poses = _time(closed_form.stack_poses, beta, params, layers)
        knees = closed_form.knee_points(beta, params)
        layer = poses.layers[0]
        _, t_cond = _time(
            ws._leg_condition,
            layer.position,
            layer.rotation,
            knees,
            params.base_radius,
            params.link_length,
        )
        hit, t_screened = _time(collisions.colliding, poses, knees, params)
        every, t_every = _time(_exhaustive, poses, knees, params)
        print(
            f"  numpy parts: closed-form poses {t_poses:.2f} s, conditioning {t_cond:.2f} s, "
            f"collisions {t_screened:.2f} s (of every sample; the sweep skips singular ones)"
        )
        print(
            f"  numpy collisions screened {t_screened:.2f} s vs every pair exact "
            f"{t_every:.2f} s: {t_every / t_screened:.1f}x; identical: "
            f"{bool(np.array_equal(hit, every))}"
        )
        closed = result.label == ws.CLOSED
        volume, t_volume = _time(ws.reachable_volume, params, layers, result.task[closed], 20_000)
        with native.python_only():
            _, t_volume_numpy = _time(
                ws.reachable_volume, params, layers, result.task[closed], 20_000
            )
        print(
            f"  Monte Carlo volume (20000 targets, classifying their input sets): "
            f"{t_volume:.2f} s (numpy {t_volume_numpy:.2f} s), {volume.volume:.4f} +- "
            f"{volume.error:.4f} m rad^2"
        )
        report = ws.workspace(params, layers, 20_000, name=name)
        print(format_reports([report]))
        mech = rsrkit.load(name)
        check = ws.check_with_pinocchio(mech, result, count=args.check, seed=2)
        _, t_poses_native = _time(closed_form.stack_poses, beta, params, layers)
        per_cf = t_poses_native / args.samples
        print(
            f"  Pinocchio closure solve: {check.seconds_per_sample * 1e6:.0f} us/sample vs "
            f"closed form {per_cf * 1e6:.2f} us/sample: {check.seconds_per_sample / per_cf:.0f}x; "
            f"agreement {check.max_position_difference:.1e} m, "
            f"{check.max_rotation_difference:.1e} rad; {check.designed}/{check.checked} in "
            "the designed mode"
        )


if __name__ == "__main__":
    main()
