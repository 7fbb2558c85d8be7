"""Shared fixtures (the three registered mechanisms, the external closed-loop robots) and the
``slow`` marker of the tests :mod:`tests.slow` lists."""

from __future__ import annotations

from pathlib import Path

import pytest

import rsrkit

from .slow import is_slow

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).resolve().parent / "data"
#: Gepetto's example-parallel-robots (BSD-3), copied as test data: nobody here wrote them.
EXTERNAL_DIR = DATA / "example-parallel-robots" / "robots"
EXTERNAL_ROBOTS = ("5bar_linkage", "cassie_like", "digit_like", "robot_delta", "wl16_like")


@pytest.hookimpl(tryfirst=True)  # before -m deselects by the marks
def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark the slow tests, so that ``-m "not slow"`` runs the fast subset."""
    for item in items:
        function = getattr(item, "originalname", item.name)
        if is_slow(item.path.name, function):
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="session")
def single() -> rsrkit.Mechanism:
    return rsrkit.load("rsr_single")


@pytest.fixture(scope="session")
def double() -> rsrkit.Mechanism:
    return rsrkit.load("rsr_double")


@pytest.fixture(scope="session")
def double_uncoupled() -> rsrkit.Mechanism:
    return rsrkit.load("rsr_double_uncoupled")


@pytest.fixture(scope="session")
def talos() -> rsrkit.Mechanism:
    """Example-robot-data's Talos (frame IK next to joint limits: test_ik_*)."""
    return rsrkit.load("talos")


@pytest.fixture(scope="session")
def panda() -> rsrkit.Mechanism:
    """Example-robot-data's Panda (its finger starts at a limit: test_ik_*)."""
    return rsrkit.load("panda")


@pytest.fixture(scope="session")
def external() -> dict[str, rsrkit.Mechanism]:
    return {name: rsrkit.load(EXTERNAL_DIR / name) for name in EXTERNAL_ROBOTS}
