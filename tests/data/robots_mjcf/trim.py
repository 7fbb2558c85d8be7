"""Trim a published MJCF file of its mesh and texture assets, nothing else.

    python tests/data/robots_mjcf/trim.py UPSTREAM.xml OUT_FOLDER/NAME.xml

What it changes (SOURCE.md of each robot repeats it): every ``<mesh>``, ``<texture>``,
``<hfield>`` and ``<skin>`` asset is dropped, a material's ``texture`` attribute is
dropped, and every geom that showed a mesh becomes a sphere of radius 5 mm at the same
place (``mesh`` removed, ``type="sphere" size="0.005"``); a ``<default>`` geom of type
``mesh`` becomes a sphere too. Bodies, joints, sites, inertials, equalities, actuators and
every number of the kinematics are left exactly as published. A body whose inertia MuJoCo
would have computed from its mesh geoms now gets the spheres' (every robot's SOURCE.md
says whether that happens).
"""

from __future__ import annotations

import sys
from pathlib import Path

from lxml import etree

RADIUS = "0.005"


def trim(source: Path, target: Path) -> None:
    """Write ``source`` without meshes and textures to ``target``."""
    tree = etree.parse(str(source), etree.XMLParser(remove_blank_text=False))
    root = tree.getroot()
    for asset in root.iter("asset"):
        for child in list(asset):
            if child.tag in ("mesh", "texture", "hfield", "skin"):
                asset.remove(child)
            elif child.tag == "material" and "texture" in child.attrib:
                del child.attrib["texture"]
    for geom in root.iter("geom"):
        if "mesh" in geom.attrib or geom.get("type") == "mesh":
            geom.attrib.pop("mesh", None)
            geom.set("type", "sphere")
            geom.set("size", RADIUS)
    target.parent.mkdir(parents=True, exist_ok=True)
    tree.write(str(target), xml_declaration=False, encoding="utf-8")


if __name__ == "__main__":
    trim(Path(sys.argv[1]), Path(sys.argv[2]))
