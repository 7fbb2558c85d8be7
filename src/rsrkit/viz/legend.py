"""What each colour in rsrkit's views means, as entries and as an HTML legend.

Every colour that carries meaning is listed: the frame triads' axes, the knee markers
(loop closures), the two kinds of screw axis, the workspace cloud, and for 3-RSR stacks
each layer's links. The bodies of other robots keep their URDF materials, which mean
nothing rsrkit could name.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from dataclasses import dataclass

from ..core.mechanism import Mechanism
from .markers import AXIS_COLOURS, KNEE_COLOUR, SCREW_COLOURS

__all__ = ["CLOUD_COLOUR", "LEGEND_ID", "LegendEntry", "legend_entries", "legend_html"]

#: Colour (0xRRGGBB) of the workspace cloud's points.
CLOUD_COLOUR = 0x505050
#: id of the legend's element in the pages.
LEGEND_ID = "rsrkit-legend"


@dataclass(frozen=True)
class LegendEntry:
    """One colour and what it means (``colour`` as ``#rrggbb``)."""

    colour: str
    label: str


def _hex(colour: int) -> str:
    return f"#{colour:06x}"


def _rgba_hex(rgba: Sequence[float]) -> str:
    return "#" + "".join(f"{round(255 * c):02x}" for c in rgba[:3])


def legend_entries(
    mech: Mechanism,
    *,
    triads: bool = True,
    knees: bool = True,
    screws: bool = False,
    cloud: bool = False,
) -> tuple[LegendEntry, ...]:
    """The meaningful colours of a view of ``mech`` with the given markers."""
    from ..rsr.generator import layer_rgba
    from ..rsr.stack import Stack

    out = []
    if isinstance(mech, Stack):
        for layer in range(1, mech.design.layers + 1):
            out.append(LegendEntry(_rgba_hex(layer_rgba(layer, "link")), f"layer {layer} links"))
    if triads:
        for axis, colour in zip("xyz", AXIS_COLOURS, strict=True):
            out.append(LegendEntry(_hex(colour), f"frame {axis} axis (world, end effectors)"))
    if knees:
        out.append(LegendEntry(_hex(KNEE_COLOUR), "loop closure (knee, spherical joint)"))
    if screws:
        out.append(LegendEntry(_hex(SCREW_COLOURS["twist"]), "twist: free motion of the platform"))
        out.append(LegendEntry(_hex(SCREW_COLOURS["wrench"]), "wrench: constraint of a leg"))
    if cloud:
        out.append(LegendEntry(_hex(CLOUD_COLOUR), "workspace cloud of a frame"))
    return tuple(out)


def legend_html(entries: Sequence[LegendEntry]) -> str:
    """A small box in the page's lower left corner listing ``entries``."""
    rows = "".join(
        f'<div data-colour="{e.colour}"><span style="display:inline-block;width:0.9em;'
        f'height:0.9em;margin-right:0.4em;vertical-align:middle;background:{e.colour}">'
        f"</span>{html.escape(e.label)}</div>"
        for e in entries
    )
    return (
        f'<div id="{LEGEND_ID}" style="position:fixed;left:8px;bottom:8px;z-index:10;'
        "padding:4px 8px;background:rgba(255,255,255,0.85);border:1px solid #ccc;"
        f'font:12px sans-serif;color:#222;pointer-events:none">{rows}</div>'
    )
