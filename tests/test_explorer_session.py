"""The explorer without a browser: what a request does to the pose and the readouts, the
server's refusals of bad requests, and the scene channel's bytes against meshcat's own."""

from __future__ import annotations

import json
import socket

import numpy as np
import pinocchio as pin
import pytest
import umsgpack
from meshcat.commands import SetTransform
from meshcat.path import Path as MeshcatPath

import rsrkit
from rsrkit.cli import main
from rsrkit.viz.explorer import ExplorerServer
from rsrkit.viz.explorer.channel import SceneChannel, pack_transform, visualizer
from rsrkit.viz.explorer.session import ExplorerSession


@pytest.fixture(scope="module")
def session(double):
    return ExplorerSession(double.copy(), visualizer(SceneChannel()))


def test_set_transform_bytes_are_meshcat_s_own():
    rng = np.random.default_rng(1)
    for parts in (("a",), ("meshcat", "rsrkit", "visuals", "l2_platform_0"), ("x" * 300,)):
        matrix = rng.normal(size=(4, 4))
        path = MeshcatPath(parts)
        assert pack_transform(path.lower(), matrix) == umsgpack.packb(
            SetTransform(matrix, path).lower()
        )


def test_a_page_that_connects_late_gets_the_scene_drawn_so_far(session):
    channel = session.scene.vis.window
    received: list[bytes] = []
    channel.subscribe(received.append)
    kinds = [umsgpack.unpackb(b)["type"] for b in received]
    bodies = len(session.mech.visual_model.geometryObjects)
    assert kinds.count("set_object") >= bodies and "set_transform" in kinds
    channel.unsubscribe(received.append)


def test_motor_request_shows_the_closed_pose_of_those_motors(session, double):
    motors = np.radians([40.0, 45.0, 50.0])
    readout = session.move_motors(motors)
    assert readout.ok and readout.request == "motors" and readout.pose == readout.seq
    reference = double.forward_kinematics(motors)  # cold, independent of the warm start
    for name, pose in readout.frames.items():
        np.testing.assert_allclose(pose.homogeneous, reference.frames[name].homogeneous, atol=1e-9)
    drawn = session.scene.vis.window.transform("/meshcat/rsrkit/visuals/l2_platform_0")
    np.testing.assert_allclose(drawn, reference.frames["l2_platform"].homogeneous, atol=1e-12)
    json.dumps(readout.as_json())  # plain JSON


def test_a_refused_request_keeps_the_last_pose_and_says_why(session):
    good = session.move_motors(np.radians([40.0, 45.0, 50.0]))
    for request in (
        lambda: session.move_motors([0.0, 0.0, 0.0]),  # every leg flat: singular
        lambda: session.move_motors([4.0, 0.5, 0.5]),  # outside the motor limits
        lambda: session.move_motors([0.5, 0.5]),  # two values for three motors
        lambda: session.move_task(1.0, 0.0, 0.0),  # one metre up: out of reach
        lambda: session.move_target("l2_platform", (0.0, 0.0, 1.0)),
        lambda: session.move_target("no_such_frame", (0.0, 0.0, 0.1)),
    ):
        refused = request()
        assert not refused.ok and refused.message and refused.pose == good.pose
        assert refused.motors.tolist() == good.motors.tolist()
    drawn = session.scene.vis.window.transform("/meshcat/rsrkit/visuals/l2_platform_0")
    np.testing.assert_allclose(drawn, good.frames["l2_platform"].homogeneous, atol=1e-12)
    assert "outside its limits" in session.move_motors([4.0, 0.5, 0.5]).message
    assert "no_such_frame" in session.move_target("no_such_frame", (0, 0, 0.1)).message


def test_task_request_reaches_the_height_and_tilt(session, double):
    from rsrkit.rsr.kinematics import top_task

    readout = session.move_task(0.095, 0.1, -0.05)
    assert readout.ok, readout.message
    reference = double.forward_kinematics(readout.motors)
    np.testing.assert_allclose(top_task(double, reference.q), [0.095, 0.1, -0.05], atol=1e-9)


def test_analysis_reports_the_paper_s_mobility(session):
    readout = session.move_motors(np.radians([40.0, 45.0, 50.0]))
    analysis = session.analyse(readout)
    assert (analysis.mobility, analysis.motion_type, analysis.band) == (3, "2R1T", "regular")
    assert session.apply_analysis(analysis)
    assert {a.kind for a in analysis.screws} == {"twist", "wrench"}


def test_server_refuses_bad_requests_and_a_taken_port(double):
    with ExplorerServer(double.copy()) as server:
        for message, words in (
            ({"op": "jump"}, "motors, task, target"),
            ({"op": "task", "z": "high", "rx": 0, "ry": 0}, "z must be a number"),
            ({"op": "toggle", "name": "sparkles", "on": True}, "toggles: screws"),
        ):
            reply = server.request(message)
            assert reply["type"] == "error" and words in reply["message"]
        with pytest.raises(rsrkit.ParameterError, match=f"127.0.0.1:{server.port}"):
            ExplorerServer(double, port=server.port)
        port = server.port
    probe = socket.socket()
    probe.bind(("127.0.0.1", port))  # the port was released on stop
    probe.close()


def test_explore_cli_rejects_bad_input_in_one_line(tmp_path, capsys):
    for args, words in (
        (["--model", str(tmp_path / "nowhere")], "nowhere"),
        (["--mechanism", "double", "--port", "70000"], "port must be"),
        (["--model", "rsr_single", "--mechanism", "double"], "cannot be combined"),
    ):
        assert main(["explore", *args]) == 2
        lines = capsys.readouterr().err.strip().splitlines()
        assert len(lines) == 1 and words in lines[0], lines


def test_screw_axes_follow_the_pose_shown(session, double):
    session.toggle("screws", True)
    try:
        node = "/meshcat/rsrkit/screws/constraint_l1_leg1_0_wrench"
        knee_frame = double.closures[0].frame_a
        lines = []
        for beta in ([40.0, 45.0, 50.0], [30.0, 55.0, 45.0]):
            readout = session.move_motors(np.radians(beta))
            assert session.apply_analysis(session.analyse(readout))
            pose = session.scene.vis.window.transform(node)
            # Independent of the screw code: leg 1's constraint force passes through its
            # knee, placed by Pinocchio at this pose.
            knee = double.frame_placements(readout.q, [knee_frame])[knee_frame].translation
            direction, offset = pose[:3, 1], knee - pose[:3, 3]
            assert np.linalg.norm(offset - (offset @ direction) * direction) < 1e-9
            lines.append(pose)
        assert not np.allclose(lines[0], lines[1], atol=1e-4)
    finally:
        session.toggle("screws", False)


def test_batched_placement_is_what_pinocchio_s_visualizer_draws(double):
    """The explorer places bodies in one batch; Pinocchio's MeshcatVisualizer, on a second
    channel, draws the same pose node by node: the transforms must agree."""
    fast = ExplorerSession(double.copy(), visualizer(SceneChannel()))
    readout = fast.move_motors(np.radians([40.0, 45.0, 50.0]))
    reference = ExplorerSession(double.copy(), visualizer(SceneChannel()))
    reference.scene.display(readout.q)
    nodes = [
        "/meshcat/" + fast.scene.bodies.getViewerNodeName(g, pin.GeometryType.VISUAL)
        for g in double.visual_model.geometryObjects
    ]
    for node in [*nodes, "/meshcat/rsrkit/triads/l2_platform", "/meshcat/rsrkit/knees/knee1"]:
        np.testing.assert_array_equal(
            fast.scene.vis.window.transform(node), reference.scene.vis.window.transform(node)
        )
