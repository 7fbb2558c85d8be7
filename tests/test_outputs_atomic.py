"""Outputs are atomic and bounded (issue 10, items 10 and 12): a full disk keeps the
previous good file and leaves no temporary; a simulation too long for memory is refused
before anything is allocated."""

from __future__ import annotations

import errno
import os

import numpy as np
import pytest

import rsrkit
from rsrkit._atomic import OutputError
from rsrkit.core.dynamics.simulation import SimulationSettings, track
from rsrkit.limits import MAX_SIMULATION_STEPS
from rsrkit.viz.plots import plot_singular_values, save_figure


def _full_disk(*_args):
    raise OSError(errno.ENOSPC, "No space left on device")


def test_a_full_disk_keeps_the_previous_page(tmp_path, monkeypatch, single):
    from rsrkit.viz.html_export import export_html

    page = tmp_path / "single.html"
    export_html(single, page)
    before = page.read_bytes()
    monkeypatch.setattr(os, "fsync", _full_disk)
    with pytest.raises(OutputError, match="No space left"):
        export_html(single, page, single.q0, title="another page")
    assert page.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["single.html"]


def test_a_full_disk_keeps_the_previous_figure(tmp_path, monkeypatch):
    s = np.linspace(0.0, 1.0, 5)
    figure = plot_singular_values(s, np.column_stack([s + 1.0, s + 0.5]))
    out = save_figure(figure, tmp_path / "sigma.svg")
    before = out.read_bytes()
    monkeypatch.setattr(os, "fsync", _full_disk)
    with pytest.raises(OutputError, match="No space left"):
        save_figure(plot_singular_values(s, np.column_stack([s + 2.0, s])), out)
    assert out.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sigma.svg"]


class _Hold:
    """A motor reference that holds the home motors from ``start`` to ``stop`` [s]."""

    def __init__(self, mech, start, stop):
        self.home = mech.motor_values(mech.q0)
        self.start, self.stop = start, stop

    def evaluate(self, times, derivative=0):
        values = np.tile(self.home, (np.size(times), 1))
        return values if derivative == 0 else np.zeros_like(values)


def test_a_simulation_longer_than_the_cap_is_refused_up_front(single):
    settings = SimulationSettings(dt=1e-3)
    too_long = _Hold(single, 0.0, (MAX_SIMULATION_STEPS + 1) * settings.dt)
    with pytest.raises(rsrkit.ParameterError, match="MAX_SIMULATION_STEPS"):
        track(single, too_long, single.q0, settings)
    with pytest.raises(rsrkit.ParameterError, match="less than one time step"):
        track(single, _Hold(single, 0.0, 1e-9), single.q0, settings)
    # a short hold is simulated and stays at home: the check does not refuse real runs
    run = track(single, _Hold(single, 0.0, 0.01), single.q0, settings)
    assert run.q.shape == (11, single.nq)
    assert np.abs(run.q[-1] - single.q0).max() < 1e-9
