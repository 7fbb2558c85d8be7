"""A killed writer's temporary does not stay (issue 20): rsrkit's temporaries carry their
writer's pid, and the next write to the same file removes those whose writer is gone."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

import pytest

from rsrkit._atomic import (
    OutputError,
    atomic_output,
    check_target,
    remove_stale_temporaries,
    write_text,
)


def _dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_the_next_write_removes_a_killed_writers_temporary_and_keeps_a_live_ones(tmp_path):
    out = tmp_path / "page.html"
    write_text(out, "old")
    dead = tmp_path / f".page.html.rsrkit-tmp-{_dead_pid()}-k1ll3d"
    dead.write_bytes(b"x" * 4096)
    live = tmp_path / f".page.html.rsrkit-tmp-{os.getppid()}-w0rk1ng"  # a live process
    live.write_bytes(b"y")
    other = tmp_path / f".other.html.rsrkit-tmp-{_dead_pid()}-n0tm1ne"  # another target's
    other.write_bytes(b"z")
    write_text(out, "new")
    assert out.read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["page.html", live.name, other.name]
    )
    assert remove_stale_temporaries(tmp_path / "other.html") == [other]


def test_a_write_that_fails_leaves_no_temporary(tmp_path):
    out = tmp_path / "a.txt"
    with pytest.raises(RuntimeError), atomic_output(out) as handle:
        handle.write(b"half")
        raise RuntimeError("stop")
    assert list(tmp_path.iterdir()) == []


_WRITER = """
import sys, time
from rsrkit._atomic import atomic_output
with atomic_output(sys.argv[1]) as handle:
    handle.write(b"n" * 1_000_000)
    handle.flush()
    print("writing", flush=True)
    time.sleep(60)
"""


def test_kill_9_in_the_middle_of_a_write_then_a_new_run_leaves_only_the_file(tmp_path):
    out = tmp_path / "robot.xml"
    write_text(out, "old")
    child = subprocess.Popen(
        [sys.executable, "-c", _WRITER, str(out)], stdout=subprocess.PIPE, text=True
    )
    try:
        assert child.stdout.readline().strip() == "writing"
        child.send_signal(signal.SIGKILL)
        child.wait(timeout=30)
    finally:
        if child.poll() is None:
            child.kill()
    names = sorted(p.name for p in tmp_path.iterdir())
    assert len(names) == 2 and out.read_text() == "old"  # the old file and a full temporary
    write_text(out, "new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot.xml"]
    assert out.read_text() == "new"


@pytest.mark.parametrize(
    "path, folder, words",
    [
        ("", False, "empty"),
        ("a" * 300 + ".html", False, "at most 255"),
        ("/dev/full", False, "special file"),
        ("/dev/full", True, "not a folder"),
        ("/proc/forbidden", True, "cannot create files in /proc"),
        ("/proc/x.html", False, "cannot create files in /proc"),
        ("/nonexistent/dir/f.html", False, None),  # created on write: allowed
    ],
)
def test_check_target_says_why_a_path_cannot_be_written(tmp_path, path, folder, words):
    if words is None:
        if not os.access("/", os.W_OK):
            pytest.skip("needs a writable /")
        assert str(check_target(path, folder=folder)) == path
        assert not os.path.exists("/nonexistent")  # the check created nothing
        return
    with pytest.raises(OutputError, match=words):
        check_target(path, folder=folder)


def test_check_target_refuses_a_file_where_a_folder_is_on_the_path(tmp_path):
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="file, not a folder"):
        check_target(tmp_path / "file" / "out.html")
    with pytest.raises(OutputError, match="is a folder"):
        check_target(tmp_path)
    assert list(tmp_path.iterdir()) == [tmp_path / "file"]  # the probe left nothing


def test_a_link_stays_a_link_and_what_it_points_to_is_replaced(tmp_path):
    """An output named through a symbolic link replaces the file or folder the link points
    to: the link stays, no staging leftover is left beside it (swapping the link's own
    name left it behind as .link.staging-*, which no later run removed)."""
    from rsrkit._atomic import atomic_folder, write_text

    real_file, link_file = tmp_path / "real.txt", tmp_path / "link.txt"
    real_file.write_text("old")
    link_file.symlink_to(real_file)
    write_text(link_file, "new")
    assert link_file.is_symlink() and real_file.read_text() == "new"
    real_dir, link_dir = tmp_path / "real", tmp_path / "linkdir"
    real_dir.mkdir()
    (real_dir / "old.txt").write_text("old")
    link_dir.symlink_to(real_dir, target_is_directory=True)
    with atomic_folder(link_dir) as staging:
        (staging / "new.txt").write_text("new")
    assert link_dir.is_symlink() and sorted(p.name for p in real_dir.iterdir()) == ["new.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.txt", "linkdir", "real", "real.txt"]
