"""Data: what rsrkit knows about particular robots that their files do not say.

The generic readers ([`rsrkit.core.io.sdf`][], the URDF loader) name no robot; a robot
that needs more than its file goes here, as data:

- [`KNOWN_MOTORS`][]: the actuated joints of robots whose files name no motors (SDF
  carries no actuator information unless it has ``<transmission>`` elements), keyed by the
  model's name (``<model name=...>``). They cannot be derived from the file: Cassie's SDFs
  have no transmission, an empty ``<plugin>``, and gearboxes (which would point at the
  driven joints) only in ``cassie.sdf``, not in ``cassie_v2.sdf`` or
  ``cassie_wo_gearbox_spring.sdf``.
- [`EXAMPLE_ROBOTS`][]: the closed-loop models of example-robot-data that
  [`rsrkit.core.io.example_robots.load_example_robot`][] loads by name, with the motors,
  load options and notes each needs.
- [`EXAMPLE_TREES`][]: every other robot of example-robot-data (serial arms, hands,
  quadrupeds, humanoids: trees, that is closed-loop robots with zero loops), by the names
  of example-robot-data's own loader (``example_robot_data.load(name)``), with its URDF.

Adding a robot is one entry here.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..mechanism import DEFAULT_TOLERANCE

__all__ = ["EXAMPLE_ROBOTS", "EXAMPLE_TREES", "KNOWN_MOTORS", "ExampleRobot", "ExampleTree"]

#: Model name -> actuated joints, the defaults for robots whose files name no motors.
#:
#: ``cassie`` (Agility Robotics; every example-robot-data Cassie SDF): per leg, the output
#: joints of the hip roll, hip yaw, hip pitch, knee and foot (toe) motors. In cassie.sdf each
#: is driven through a ``gearbox`` joint by a rotor ``*-ip``; the knee and heel springs, the
#: achilles rod and the foot crank / plantar rod linkage are passive and close the loops.
KNOWN_MOTORS: dict[str, tuple[str, ...]] = {
    "cassie": tuple(
        f"{side}-{joint}-op"
        for side in ("left", "right")
        for joint in ("roll", "yaw", "pitch", "knee", "foot")
    ),
}


@dataclass(frozen=True)
class ExampleRobot:
    """One closed-loop model of example-robot-data.

    Attributes:
        path: the SDF file, relative to example-robot-data's ``robots`` folder.
        motors: the actuated joints (SDF files carry no actuator information).
        tolerance: closure tolerance relative to the robot's size.
        respect_limits: whether solutions keep the joint limits.
        singular_rcond: singularity threshold of the forward kinematics.
        end_effectors: the frames FK reports by default.
        note: what is special about the model.
    """

    path: str
    motors: tuple[str, ...]
    end_effectors: tuple[str, ...] = ()
    tolerance: float = DEFAULT_TOLERANCE
    respect_limits: bool = True
    singular_rcond: float = 1e-6
    note: str = ""


#: Closed-loop models of example-robot-data 6.0, by name.
EXAMPLE_ROBOTS: dict[str, ExampleRobot] = {
    "cassie": ExampleRobot(
        "cassie_description/robots/cassie.sdf",
        KNOWN_MOTORS["cassie"],
        ("left-foot", "right-foot"),
        singular_rcond=1e-8,
        note="knee, tarsus and foot linkages closed by SDF loop joints; each knee-spring loop "
        "(a slider and two revolutes) sits 5 digits from a singular position, so the "
        "passive block's reciprocal condition is about 1e-7 at every pose: the "
        "singularity threshold is 1e-8 for this model",
    ),
    "cassie_v2": ExampleRobot(
        "cassie_description/robots/cassie_v2.sdf",
        KNOWN_MOTORS["cassie"],
        ("left-foot", "right-foot"),
        tolerance=1e-8,
        respect_limits=False,
        note="pitch-rod and plantar-rod loops; the planar loops closed by ball joints have "
        "redundant rows that the file's 5-digit axes leave consistent only to about 1e-11 "
        "of the size at home and to a few 1e-9 within 0.2 rad of it (tolerance 1e-8: at "
        "1e-10, 34 of 60 seeded motor settings there did not close), and the SDF's "
        "reference pose puts the foot motors at 0, outside their limits (limits not "
        "enforced)",
    ),
    "cassie_wo_gearbox_spring": ExampleRobot(
        "cassie_description/robots/cassie_wo_gearbox_spring.sdf",
        KNOWN_MOTORS["cassie"],
        ("left-foot", "right-foot"),
        note="no gearbox rotors and no springs: tarsus and plantar loops",
    ),
}


@dataclass(frozen=True)
class ExampleTree:
    """One tree robot of example-robot-data, as its own loader names it.

    Attributes:
        path: the URDF file, relative to example-robot-data's ``robots`` folder.
        free_flyer: example-robot-data gives the robot a free-flyer root joint; rsrkit
            fixes the root link to the world instead (its kinematics are relative to the
            root link, the free flyer adds no loop and no motor).
        note: how the entry departs from example-robot-data's loader, if it does.
        cut: joints removed from the URDF with every link and joint below them.
    """

    path: str
    free_flyer: bool = False
    note: str = ""
    cut: tuple[str, ...] = ()


def _tree(
    folder: str,
    sub: str,
    urdf: str,
    free_flyer: bool = False,
    note: str = "",
    cut: tuple[str, ...] = (),
) -> ExampleTree:
    return ExampleTree(f"{folder}/{sub}/{urdf}.urdf", free_flyer, note, cut)


#: Tree robots of example-robot-data 6.0, by the names of its loader
#: (``python/example_robot_data/robots_loader.py``): name -> URDF and root.
#: The loader's names whose files the 6.0 wheel does not ship (bravo7, falcon, bluevolta,
#: kangaroo, b1 legs and b1_closed_loop) are left out. ``talos_legs``, which the loader
#: builds in code by keeping Talos's joints up to its legs, is Talos cut at its torso.
EXAMPLE_TREES: dict[str, ExampleTree] = {
    "a1": _tree("a1_description", "urdf", "a1", True),
    "alex_nub_hands": _tree("alex_description", "urdf", "alex_nub_hands"),
    "alex_psyonic_hands": _tree("alex_description", "urdf", "alex_psyonic_hands"),
    "alex_sake_hands": _tree("alex_description", "urdf", "alex_sake_hands"),
    "alexander": _tree("alexander_description", "urdf", "alexander_v1.lowerBodyOnly", True),
    "allegro_left_hand": _tree("allegro_hand_description", "urdf", "allegro_left_hand"),
    "allegro_right_hand": _tree("allegro_hand_description", "urdf", "allegro_right_hand"),
    "anymal": _tree("anymal_b_simple_description", "robots", "anymal", True),
    "anymal_c": _tree("anymal_c_simple_description", "urdf", "anymal", True),
    "anymal_kinova": _tree("anymal_b_simple_description", "robots", "anymal-kinova", True),
    "asr_twodof": _tree("asr_twodof_description", "urdf", "TwoDofs"),
    "b1": _tree("b1_description", "urdf", "b1", True),
    "b1_z1": _tree("b1_description", "urdf", "b1-z1", True),
    "baxter": _tree("baxter_description", "urdf", "baxter"),
    "bolt": _tree("bolt_description", "robots", "bolt", True),
    "borinot": _tree("borinot_description", "urdf", "borinot_flying_arm_2", True),
    "centauro": _tree("centauro_description", "urdf", "centauro", True),
    "double_pendulum": _tree("double_pendulum_description", "urdf", "double_pendulum"),
    "double_pendulum_continuous": _tree(
        "double_pendulum_description", "urdf", "double_pendulum_continuous"
    ),
    "double_pendulum_simple": _tree(
        "double_pendulum_description", "urdf", "double_pendulum_simple"
    ),
    "finger_edu": _tree("finger_edu_description", "robots", "finger_edu"),
    "g1": _tree("g1_description", "urdf", "g1_29dof_rev_1_0", True),
    "g1_with_hands": _tree("g1_description", "urdf", "g1_29dof_with_hand_rev_1_0", True),
    "go1": _tree("go1_description", "urdf", "go1", True),
    "go2": _tree("go2_description", "urdf", "go2", True),
    "hector": _tree("hector_description", "robots", "quadrotor_base", True),
    "hextilt": _tree("hextilt_description", "urdf", "hextilt_flying_arm_5", True),
    "human": _tree("human_description", "robots", "human", True),
    "hyq": _tree("hyq_description", "robots", "hyq_no_sensors", True),
    "icub": _tree("icub_description", "robots", "icub", True),
    "icub_reduced": _tree("icub_description", "robots", "icub_reduced", True),
    "iris": _tree("iris_description", "robots", "iris_simple", True),
    "kinova": _tree("kinova_description", "robots", "kinova"),
    "laikago": _tree("laikago_description", "urdf", "laikago", True),
    "panda": _tree("panda_description", "urdf", "panda"),
    "panda_collision": _tree(
        "panda_description",
        "urdf",
        "panda_collision",
        note="the collision cylinders are kept as cylinders (the loader turns them into capsules)",
    ),
    "pr2": _tree("pr2_description", "urdf", "pr2", True),
    "quadruped": _tree("quadruped_description", "urdf", "quadruped", True),
    "romeo": _tree("romeo_description", "urdf", "romeo", True),
    "simple_humanoid": _tree("simple_humanoid_description", "urdf", "simple_humanoid", True),
    "simple_humanoid_classical": _tree(
        "simple_humanoid_description", "urdf", "simple_humanoid_classical", True
    ),
    "so100": _tree("so_arm_description", "urdf", "so100", True),
    "so101": _tree("so_arm_description", "urdf", "so101", True),
    "solo8": _tree("solo_description", "robots", "solo", True),
    "solo12": _tree("solo_description", "robots", "solo12", True),
    "talos": _tree("talos_data", "robots", "talos_reduced", True),
    "talos_arm": _tree("talos_data", "robots", "talos_left_arm"),
    "talos_box": _tree("talos_data", "robots", "talos_reduced_box", True),
    "talos_legs": _tree(
        "talos_data",
        "robots",
        "talos_reduced",
        True,
        note="Talos without its torso (and all above it): the base and the two legs",
        cut=("torso_1_joint",),
    ),
    "talos_full": _tree("talos_data", "robots", "talos_full_v2", True),
    "talos_full_box": _tree("talos_data", "robots", "talos_full_v2_box", True),
    "tiago": _tree("tiago_description", "robots", "tiago"),
    "tiago_dual": _tree("tiago_description", "robots", "tiago_dual"),
    "tiago_no_hand": _tree("tiago_description", "robots", "tiago_no_hand"),
    "tiago_pro": _tree("tiago_pro_description", "robots", "tiago_pro"),
    "ur10": _tree("ur_description", "urdf", "ur10_robot"),
    "ur10_limited": _tree("ur_description", "urdf", "ur10_joint_limited_robot"),
    "ur3": _tree(
        "ur_description",
        "urdf",
        "ur3_robot",
        note="the UR3's own URDF (example-robot-data's loader maps this name to the UR5's)",
    ),
    "ur3_gripper": _tree("ur_description", "urdf", "ur3_gripper"),
    "ur3_limited": _tree("ur_description", "urdf", "ur3_joint_limited_robot"),
    "ur5": _tree("ur_description", "urdf", "ur5_robot"),
    "ur5_gripper": _tree("ur_description", "urdf", "ur5_gripper"),
    "ur5_limited": _tree("ur_description", "urdf", "ur5_joint_limited_robot"),
    "xarm7": _tree("xarm_description", "urdf", "xarm7"),
    "z1": _tree("z1_description", "urdf", "z1"),
}
