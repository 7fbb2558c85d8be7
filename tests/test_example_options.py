"""The load options reach example-robot-data's robots (they were dropped: `--tolerance`
and `--ignore-limits` changed nothing for `--model cassie`), and each robot keeps what
it needs when the caller asks nothing."""

from __future__ import annotations

import rsrkit
from rsrkit.cli import _robot, main
from rsrkit.core.mechanism import DEFAULT_TOLERANCE


def test_a_tree_takes_the_options():
    assert rsrkit.load("ur5").tolerance == DEFAULT_TOLERANCE
    ur5 = rsrkit.load("ur5", tolerance=1e-7, respect_limits=False, trust=True)
    assert ur5.tolerance == 1e-7 and not ur5.respect_limits and ur5.resources.trust


def test_cassie_keeps_its_needs_unless_asked(monkeypatch):
    plain = rsrkit.load("cassie")
    assert plain.singular_rcond == 1e-8  # its own threshold (known_robots), kept
    assert not rsrkit.load("cassie", respect_limits=False).respect_limits
    looser = max(plain.tolerance, DEFAULT_TOLERANCE) * 10
    seen = []

    def ready(args, mech):
        seen.append(mech)
        raise KeyboardInterrupt  # stop once the robot is ready

    monkeypatch.setattr(_robot, "apply_settings", ready)
    try:
        main(["dof", "--model", "cassie", "--tolerance", repr(looser)])
    except KeyboardInterrupt:
        pass
    assert seen and seen[0].tolerance == looser
