"""Coal's collision test of a 3-RSR stack's URDF collision geometry: the independent
reference of rsrkit's primitive collision test (tests/test_workspace.py) and of what
relies on it (calibration plans, tests/test_calibration_plan.py)."""

from __future__ import annotations

import itertools

import coal
import numpy as np
import pinocchio as pin

from rsrkit.rsr import collisions
from rsrkit.rsr.parameters import LayerParameters


def collision_geometry(mech, params: LayerParameters):
    """Coal collision pairs of the rods, knee spheres and discs that rsrkit's test
    covers: pairs of links that share no joint, links against discs they are not
    jointed to, disc pairs, and everything but the base and the first layer's lower
    links against the mounting surface, a half-space under the base plate (hubs
    excluded, as in the primitive test)."""
    gm = pin.GeometryModel(mech.collision_model)
    h = 0.5 * params.platform_thickness
    ground = pin.GeometryObject(
        "ground_0",
        0,
        pin.SE3.Identity(),
        coal.Halfspace(np.array([0.0, 0.0, 1.0]), -h),  # z <= -h
    )
    gm.addGeometryObject(ground)

    def ident(name):
        link, k = name.rsplit("_", 1)
        if link == "ground":
            return ("ground",), "ground"
        if link == "base":
            return ("disc", 0), "disc"
        parts = link.split("_")
        layer = int(parts[0][1:])
        if parts[1] == "platform":
            return ("disc", layer), "disc"
        return (parts[1], layer, int(parts[2]) - 1), ("hub", "rod", "knee")[int(k)]

    ids = [ident(g.name) for g in gm.geometryObjects]
    for a, b in itertools.combinations(range(len(ids)), 2):
        (ia, ra), (ib, rb) = ids[a], ids[b]
        if "hub" in (ra, rb) or ia == ib:
            continue
        if "ground" in (ra, rb):
            other = ib if ra == "ground" else ia
            if other == ("disc", 0) or other[:2] == ("lower", 1):
                continue
        elif (ia[0] == "disc") != (ib[0] == "disc"):
            segment, disc = (ib, ia) if ia[0] == "disc" else (ia, ib)
            if collisions.attached(segment, disc[1]):
                continue
        elif ia[0] != "disc" and collisions.shares_joint(ia, ib):
            continue
        gm.addCollisionPair(pin.CollisionPair(a, b))
    return gm, pin.GeometryData(gm)


def collides(mech, geometry, q: np.ndarray) -> bool:
    """Whether coal finds a collision of ``geometry`` (``collision_geometry``) at ``q``."""
    gm, gd = geometry
    return bool(pin.computeCollisions(mech.model, mech.model.createData(), gm, gd, q, True))
