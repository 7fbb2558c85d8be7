"""A trajectory of configurations as a meshcat animation (key frames of node poses).

Pinocchio has no exporter from a trajectory to ``meshcat.animation.Animation``: each
configuration becomes one key frame holding the world pose of every moving node of a
:class:`rsrkit.scene.MechanismScene`. The browser interpolates between key frames and
plays the clip itself, in the live viewer and in a self-contained page alike.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from meshcat.animation import Animation

from ..errors import ParameterError
from .scene import MechanismScene

__all__ = [
    "FPS",
    "build_animation",
    "duration",
]


#: Default playback rate [key frames per second].
FPS = 30


def build_animation(
    scene: MechanismScene, configurations: Sequence[np.ndarray], fps: int = FPS
) -> Animation:
    """One key frame per configuration, ``1/fps`` seconds apart.

    Args:
        scene: the scene whose nodes move.
        configurations: configurations (nq each), in playing order.
        fps: key frames per second.
    """
    if len(configurations) < 2:
        raise ParameterError(
            f"an animation needs at least 2 configurations, got {len(configurations)}"
        )
    if isinstance(fps, bool) or not isinstance(fps, int) or fps < 1:
        raise ParameterError(f"fps must be a positive integer, got {fps!r}")
    animation = Animation(default_framerate=fps)
    for k, q in enumerate(configurations):
        with animation.at_frame(scene.vis, k) as frame:
            for path, pose in scene.transforms(q).items():
                frame[path].set_transform(pose)
    return animation


def duration(configurations: Sequence[np.ndarray], fps: int = FPS) -> float:
    """Length of the clip [s]: the last key frame's time."""
    return (len(configurations) - 1) / fps
