"""Threads sharing one mechanism: every Python-side solve works in the calling thread's own
workspace (``ClosedLoopModel.solver``: the model's own in the thread that built it, one of
its own in any other), so answers are the serial ones. The workspace was shared: with a
second thread running ``dof()``, a forward kinematics call that the engine hands to the
Python solver returned a singular pose as a solution (15 of 200 calls, rcond 9e-3 where it
is 3.8e-7), and ``dof()`` itself gave singular values 24 off. The reference is the same
calls made serially."""

from __future__ import annotations

import sys
import threading

import numpy as np
import pytest

import rsrkit
from rsrkit.core.solve import native
from rsrkit.errors import SingularityError

SINGULAR = np.array([0.51862462, 1.29728825, 0.60309614])  # rsr_double, rcond 3.8e-7


@pytest.fixture
def fine_switching():
    before = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # threads switch often: a shared workspace shows
    yield
    sys.setswitchinterval(before)


def _run(*targets):
    errors = []

    def guarded(target):
        try:
            target()
        except BaseException as exc:  # reported below, not lost in the thread
            errors.append(exc)

    threads = [threading.Thread(target=guarded, args=(t,), daemon=True) for t in targets]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60.0)
    assert not any(t.is_alive() for t in threads), "a thread did not finish in 60 s"
    if errors:
        raise errors[0]


def test_each_thread_has_a_workspace_of_its_own():
    mech = rsrkit.load("rsr_double")
    cl = mech.closed_loop
    seen = {}

    def look():
        seen["other"] = (cl.solver, cl.data, cl.solver)

    _run(look)
    other, data, again = seen["other"]
    assert other is again  # one per thread, kept
    assert other is not cl.solver and data is not cl.data and cl.data is cl.solver.data
    assert other.closures == cl.solver.closures


def test_threads_sharing_a_mechanism_get_the_serial_answers(fine_switching):
    mech = rsrkit.load("rsr_double")
    with pytest.raises(SingularityError):
        mech.forward_kinematics(SINGULAR, q0=mech.q0)  # the premise: refused serially
    q = mech.forward_kinematics(np.radians([40.0, 45.0, 50.0])).q
    serial = {key: mech.dof(x) for key, x in (("home", None), ("pose", q))}
    returned, dofs = [], []
    stop = threading.Event()

    def solving():
        try:
            for _ in range(60):
                try:
                    returned.append(mech.forward_kinematics(SINGULAR, q0=mech.q0).rcond)
                except SingularityError:
                    pass
        finally:
            stop.set()

    def analysing():
        while not stop.is_set():
            for key, x in (("home", None), ("pose", q)):
                dofs.append((key, mech.dof(x)))

    _run(solving, analysing)
    assert returned == []  # every call refused, as serially
    assert dofs
    for key, report in dofs:
        for kind in ("constraint", "forward", "inverse"):
            got = getattr(report.singularity, kind).singular_values
            want = getattr(serial[key].singularity, kind).singular_values
            np.testing.assert_array_equal(got, want)


def test_overlapping_python_only_blocks_leave_the_engine_on():
    """Two threads' python_only blocks that overlap, the first to enter leaving first: the
    engine was left off for the rest of the process (each block restored the flag it had
    found)."""
    if not native.available():
        pytest.skip(f"no native engine: {native.native_status()}")
    first_in, second_in, first_out = threading.Event(), threading.Event(), threading.Event()

    def first():
        with native.python_only():
            first_in.set()
            second_in.wait()
        first_out.set()

    def second():
        first_in.wait()
        with native.python_only():
            second_in.set()
            first_out.wait()

    _run(first, second)
    assert native.available()
