"""Shared fixtures: the three registered mechanisms and the external closed-loop robots."""

from __future__ import annotations

from pathlib import Path

import pytest

import rsrkit

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).resolve().parent / "data"
#: Gepetto's example-parallel-robots (BSD-3), copied as test data: nobody here wrote them.
EXTERNAL_DIR = DATA / "example-parallel-robots" / "robots"
EXTERNAL_ROBOTS = ("5bar_linkage", "cassie_like", "digit_like", "robot_delta", "wl16_like")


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
def external() -> dict[str, rsrkit.Mechanism]:
    return {name: rsrkit.load(EXTERNAL_DIR / name) for name in EXTERNAL_ROBOTS}
