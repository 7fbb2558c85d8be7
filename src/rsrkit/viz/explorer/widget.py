"""The explorer in a notebook: ipywidgets sliders and readouts beside the live 3D view.

The sliders drive the same [`ExplorerServer`][] as
``rsrkit explore``, run in a background thread of the kernel (127.0.0.1 only); the view
is that server's ``/view`` page in an iframe, so the browser showing the notebook must
run on the kernel's machine (as for meshcat's own notebook viewer). Nothing blocks: a
notebook executed headless builds the widget and goes on. The server stops with
[`ExplorerWidget.close`][] or with the kernel.
"""

from __future__ import annotations

import html
import math

import ipywidgets as widgets
import numpy as np

from ..._compat.meshcat import DEFAULT_HOST
from ...core.mechanism import Mechanism
from .server import ExplorerServer

__all__ = ["ExplorerWidget", "explorer_widget"]


class ExplorerWidget(widgets.HBox):
    """Motor (and 3-RSR task) sliders with readouts, beside the live view.

    Attributes:
        server: the explorer server behind it (``server.session`` holds the state).
        state: the last reply (JSON form of [`Readout`][]).
        analysis: the last DOF analysis (JSON form), or None.
    """

    def __init__(self, mech: Mechanism, *, height: int = 420, host: str = DEFAULT_HOST):
        self.server = ExplorerServer(mech, host=host).start()
        session = self.server.session
        self.state = {"type": "state", **session.readout.as_json()}
        self.analysis: dict | None = None
        self._syncing = False
        self.motor_sliders = [
            widgets.FloatSlider(
                value=_shown(v, c.unit),
                min=_shown(c.lower, c.unit),
                max=_shown(c.upper, c.unit),
                step=0.1,
                description=c.name,
                readout_format=".1f",
                style={"description_width": "110px"},
                layout=widgets.Layout(width="340px"),
            )
            for c, v in zip(session.motor_controls, session.readout.motors, strict=True)
        ]
        for s in self.motor_sliders:
            s.observe(self._on_motor, names="value")
        self.task_sliders = [
            widgets.FloatSlider(
                value=_shown(v, c.unit),
                min=_shown(c.lower, c.unit),
                max=_shown(c.upper, c.unit),
                step=0.1,
                description=f"{c.name} [{'mm' if c.unit == 'm' else 'deg'}]",
                readout_format=".1f",
                continuous_update=False,
                style={"description_width": "110px"},
                layout=widgets.Layout(width="340px"),
            )
            for c, v in zip(session.task_controls, session.readout.task or (), strict=False)
        ]
        for s in self.task_sliders:
            s.observe(self._on_task, names="value")
        self.message = widgets.HTML()
        self.readouts = widgets.HTML()
        view = widgets.HTML(
            f'<iframe src="{self.server.url}view" style="width: 100%; height: {int(height)}px; '
            'border: none"></iframe>',
            layout=widgets.Layout(flex="1 1 auto"),
        )
        motors = [widgets.HTML("<b>Motors</b> [deg, or mm]"), *self.motor_sliders]
        task = [widgets.HTML("<b>Top platform task</b> (IK)"), *self.task_sliders]
        panel = widgets.VBox(
            motors + (task if self.task_sliders else []) + [self.message, self.readouts],
            layout=widgets.Layout(width="360px"),
        )
        super().__init__([view, panel], layout=widgets.Layout(width="100%"))
        self.server.listeners.append(self._on_message)
        self._show()

    # -- driving it from code ----------------------------------------------------------------
    def set_motors(self, motors) -> dict:
        """Move the motors to ``motors`` [rad or m]; returns the reply (the state)."""
        return self._reply(
            self.server.request({"op": "motors", "values": list(map(float, motors))})
        )

    def set_task(self, z: float, rx: float, ry: float) -> dict:
        """Put a 3-RSR stack's top platform at z [m], (rx, ry) [rad]."""
        return self._reply(self.server.request({"op": "task", "z": z, "rx": rx, "ry": ry}))

    def close(self) -> None:
        """Stop the server and close the widgets."""
        self.server.stop()
        for child in (*self.motor_sliders, *self.task_sliders, self.message, self.readouts):
            child.close()
        super().close()

    # -- callbacks ---------------------------------------------------------------------------
    def _on_motor(self, _change) -> None:
        if self._syncing:
            return
        units = [c.unit for c in self.server.session.motor_controls]
        values = [_si(s.value, u) for s, u in zip(self.motor_sliders, units, strict=True)]
        self._reply(self.server.request({"op": "motors", "values": values}))

    def _on_task(self, _change) -> None:
        if self._syncing:
            return
        z, rx, ry = (s.value for s in self.task_sliders)
        self.set_task(z / 1000.0, math.radians(rx), math.radians(ry))

    def _on_message(self, message: dict) -> None:
        # On the server's thread: keep the analysis of the pose shown.
        if message.get("type") == "analysis" and message.get("pose") == self.state.get("pose"):
            self.analysis = message
            self._show()

    def _reply(self, reply: dict) -> dict:
        if reply.get("type") == "state":
            self.state = reply
            self._sync_sliders()
        if reply.get("type") == "state" and not reply["ok"]:
            self._show(reply["summary"], reply["message"])
        elif reply.get("type") == "error":
            self._show(reply["message"])
        else:
            self._show()
        return reply

    def _sync_sliders(self) -> None:
        self._syncing = True
        try:
            units = [c.unit for c in self.server.session.motor_controls]
            for s, v, u in zip(self.motor_sliders, self.state["motors"], units, strict=True):
                s.value = _shown(v, u)
            task = self.state.get("task")
            if task and self.task_sliders:
                for s, v, u in zip(self.task_sliders, task, ("m", "rad", "rad"), strict=True):
                    s.value = _shown(v, u)
        finally:
            self._syncing = False

    def _show(self, error: str = "", details: str = "") -> None:
        """The readouts, and ``error`` (a refusal in the page's words, the full text of
        the error behind "details")."""
        more = (
            f"<details><summary>details</summary><pre style='white-space: pre-wrap'>"
            f"{html.escape(details)}</pre></details>"
            if details
            else ""
        )
        self.message.value = (
            f'<div style="color: #900">{html.escape(error)} (the view keeps the last pose)'
            f"{more}</div>"
            if error
            else ""
        )
        self.readouts.value = _readout_html(self.state, self.analysis)


def _shown(value: float, unit: str) -> float:
    return float(value) * 1000.0 if unit == "m" else math.degrees(float(value))


def _si(value: float, unit: str) -> float:
    return float(value) / 1000.0 if unit == "m" else math.radians(float(value))


def _readout_html(state: dict, analysis: dict | None) -> str:
    """The readouts as a small HTML table (poses in mm and degrees)."""
    rows = []
    for name, frame in state["frames"].items():
        p = np.round(1e3 * np.array(frame["position"]), 3).tolist()
        r = np.round(np.degrees(frame["rotation_vector"]), 3).tolist()
        rows.append((name, f"{p} mm, rotation vector {r} deg"))
    rows.append(("loop residual", f"{state['residual']:.2e} m"))
    rows.append(("assembly mode", state["mode"]))
    rows.append(("conditioning", f"{state['rcond']:.2e} ({state['band']})"))
    if analysis is not None and not analysis.get("message"):
        rows.append(("mobility", f"{analysis['mobility']}, motion type {analysis['motion_type']}"))
        sigma = ", ".join(
            f"{k} {'-' if v is None else f'{v:.2e}'}" for k, v in analysis["sigma_min"].items()
        )
        rows.append(("sigma_min", f"{sigma} ({analysis['band']})"))
        if analysis.get("note"):
            rows.append(("singularity", analysis["note"]))
    cells = "".join(
        f"<tr><td style='color:#555;padding-right:6px'>{html.escape(k)}</td>"
        f"<td>{html.escape(v)}</td></tr>"
        for k, v in rows
    )
    return f"<table style='font-size:12px'>{cells}</table>"


def explorer_widget(
    mech: Mechanism, *, height: int = 420, host: str = DEFAULT_HOST
) -> ExplorerWidget:
    """The explorer of ``mech`` as a notebook widget (see the module doc).

    Args:
        mech: any loaded mechanism.
        height: height of the 3D view [px].
        host: address the view's server listens on (default 127.0.0.1).
    """
    return ExplorerWidget(mech, height=height, host=host)
