"""Atomic file output: a reader sees the old file or the new one, never a mix.

Every file rsrkit writes (pages, plots, JSON, model files) goes through these helpers:
the content is written to a temporary file ``.<name>.rsrkit-tmp-<pid>-<random>`` in the
destination's folder, flushed to disk, then moved over the destination with
``os.replace`` (atomic on POSIX). A failure leaves the previous file untouched and no
temporary; a kill (``kill -9``) leaves the previous file and its writer's temporary,
which the next write to the same file removes (its owner's process is gone). Before any
work, :func:`check_target` says why a path cannot be written (a name too long, a parent
that is a file, a special file, a folder that refuses new files).

Folders (a set of model folders) are replaced whole by :func:`atomic_folder`:

1. lock the parent folder (``flock``; a second writer waits for the first);
2. remove what killed runs left: ``.<name>.staging-*`` and ``.<name>.old-*`` (an old
   folder is first put back if the target is missing, see 5);
3. the caller fills a staging folder ``.<name>.staging-*`` beside the target;
4. every file and the staging folder are flushed to disk;
5. swap: ``renameat2(RENAME_EXCHANGE)`` exchanges staging and target in one atomic
   step (Linux >= 3.15 on ext4, xfs, btrfs, tmpfs); where the file system cannot, the
   target is renamed to ``.<name>.old-*`` and the staging to the target, and a kill
   between the two renames is undone by step 2 of the next run;
6. the old folder is removed and the lock released.

A kill at any point leaves the old folder or the new one, each complete.
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import fcntl
import os
import re
import shutil
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO

from .errors import RsrkitError

__all__ = [
    "NAME_MAX",
    "PATH_MAX",
    "OutputError",
    "atomic_folder",
    "atomic_output",
    "check_target",
    "folder_lock",
    "is_temporary",
    "path_problem",
    "remove_stale_temporaries",
    "temporary_prefix",
    "write_bytes",
    "write_text",
]

#: Longest file name (one path component) Linux file systems accept [bytes].
NAME_MAX = 255
#: Longest path the kernel accepts [bytes].
PATH_MAX = 4096
#: What marks rsrkit's temporaries: ``.<name>.rsrkit-tmp-<pid>-<random>``.
_TMP_TAG = ".rsrkit-tmp-"


class OutputError(RsrkitError, OSError):
    """An output file cannot be written (missing folder, no permission, disk full)."""


def is_temporary(name: str) -> bool:
    """Whether the file name ``name`` is one of rsrkit's temporaries (of any process)."""
    return _TMP_TAG in name


def temporary_prefix(path: Path) -> str:
    """The name prefix of this process's temporaries for ``path`` (the pid marks the owner)."""
    return f".{path.name}{_TMP_TAG}{os.getpid()}-"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, ValueError):
        return pid > 0  # someone else's live process (or a pid the system cannot hold)
    return True


def remove_stale_temporaries(path: str | Path) -> list[Path]:
    """Remove the temporaries of ``path`` whose writer's process is gone (a killed run);
    returns the removed paths. Temporaries of live processes are left alone."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    pattern = re.compile(re.escape(f".{path.name}{_TMP_TAG}") + r"(\d+)-")
    removed: list[Path] = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        match = pattern.match(entry.name)
        if match is None or _alive(int(match.group(1))):
            continue
        with contextlib.suppress(OSError):
            os.unlink(entry.path)
            removed.append(Path(entry.path))
    return removed


def path_problem(text: str) -> str | None:
    """Why the path ``text`` cannot name a file on Linux, or None."""
    if not text:
        return "an empty name"
    if "\0" in text:
        return "the name holds a NUL character"
    try:
        raw = os.fsencode(text)
    except UnicodeError:
        return "the name cannot be encoded for the file system"
    if len(raw) >= PATH_MAX:
        return f"the path has {len(raw)} bytes; the system takes fewer than {PATH_MAX}"
    for part in raw.split(b"/"):
        if len(part) > NAME_MAX:
            return (
                f"a name in it has {len(part)} bytes; file systems take at most {NAME_MAX} per name"
            )
    return None


def _probe(folder: Path) -> None:
    """Create and remove a temporary in ``folder``: OutputError when that fails."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".probe{_TMP_TAG}{os.getpid()}-", dir=folder)
    except OSError as exc:
        raise OutputError(f"cannot create files in {folder}: {exc.strerror}") from None
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(tmp)


def check_target(path: str | Path, *, folder: bool = False) -> Path:
    """``path`` as a Path when a file (``folder=False``) or a folder of files can be
    written there, else OutputError with the reason alone (callers name the value).

    Checks, before any work: the name is valid (length, NUL); an existing target is a
    regular file (not a folder, a device or a pipe) or, for ``folder``, a folder; the
    nearest existing parent is a folder in which a file can be created (a probe file is
    created and removed: permissions, read-only file systems, /proc).
    """
    text = os.fspath(path)
    problem = path_problem(text)
    if problem:
        raise OutputError(problem)
    target = Path(text)
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        mode = None
    except NotADirectoryError:
        blocker = next((p for p in target.parents if p.is_file()), target.parent)
        raise OutputError(f"{blocker} is a file, not a folder") from None
    except OSError as exc:
        raise OutputError(exc.strerror or str(exc)) from None
    if mode is not None:
        if folder and not stat.S_ISDIR(mode):
            raise OutputError("it exists and is not a folder")
        if not folder and stat.S_ISDIR(mode):
            raise OutputError("it is a folder; give a file name")
        if not folder and not stat.S_ISREG(mode):
            raise OutputError("it is a special file (a device, pipe or socket), not a file")
    parent = target if folder and mode is not None else target.parent
    parent = Path(os.path.abspath(parent))
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise OutputError(f"{parent} is a file, not a folder")
    _probe(parent)
    return target


@contextlib.contextmanager
def atomic_output(path: str | Path, mode: str = "wb") -> Iterator[IO]:
    """Open a temporary file beside ``path``; on success it replaces ``path``. The
    temporaries of killed writers of ``path`` are removed first.

    Raises:
        OutputError: the folder does not exist or cannot be written, or the write failed.
    """
    path = Path(path)
    problem = path_problem(str(path))
    if problem:
        raise OutputError(f"cannot write {str(path)[:80]!r}: {problem}")
    path = _through_link(path)
    folder = path.parent if str(path.parent) else Path(".")
    try:
        if path.is_dir():
            raise OutputError(f"{path} is a folder; give a file name (for example {path / 'out'})")
        if not folder.is_dir():
            raise OutputError(f"cannot write {path}: the folder {folder} does not exist")
    except OSError as exc:
        if isinstance(exc, OutputError):
            raise
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
    remove_stale_temporaries(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=temporary_prefix(path), dir=folder)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}") from None
    try:
        os.fchmod(fd, _mode_of(path, 0o666))  # mkstemp's 0600 would hide pages from others
        with os.fdopen(fd, mode) as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def _through_link(path: Path) -> Path:
    """The file or folder a symbolic link ``path`` points to (``path`` itself otherwise):
    what is replaced, so that the link stays a link (swapping the link's own name left the
    link behind as a staging leftover, and ``--out /dev/stdout`` replaced /dev/stdout)."""
    try:
        return Path(os.path.realpath(path)) if path.is_symlink() else path
    except OSError:
        return path


def _mode_of(path: Path, default: int) -> int:
    """The permission bits ``path`` has, or ``default`` less the umask for a new file."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return default & ~umask


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically; returns the path."""
    with atomic_output(path, "wb") as handle:
        handle.write(data)
    return Path(path)


def write_text(path: str | Path, text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically; returns the path."""
    return write_bytes(path, text.encode(encoding))


def _step(name: str) -> None:
    """Called between the steps of :func:`atomic_folder` (tests inject kills here)."""


_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def _exchange(a: Path, b: Path) -> bool:
    """Swap the paths ``a`` and ``b`` atomically; False when the system cannot."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    if renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(code, os.strerror(code), str(b))


def _fsync_tree(folder: Path) -> None:
    for path in sorted(folder.rglob("*"), reverse=True):
        fd = os.open(path, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _recover(target: Path) -> None:
    """Undo what a killed run left beside ``target`` (module docstring, step 2)."""
    parent, name = target.parent, target.name
    olds = sorted(parent.glob(f".{name}.old-*"))
    if not target.exists() and olds:
        olds[-1].rename(target)  # killed between the two renames: put the old one back
        olds = olds[:-1]
    for leftover in [*olds, *parent.glob(f".{name}.staging-*")]:
        if leftover.is_symlink():  # an earlier version's swap of a link's name
            leftover.unlink(missing_ok=True)
        else:
            shutil.rmtree(leftover, ignore_errors=True)


@contextlib.contextmanager
def atomic_folder(target: str | Path) -> Iterator[Path]:
    """A staging folder that replaces the folder ``target`` whole on success.

    The caller writes the new folder's content into the yielded path; on an exception
    the staging folder is removed and ``target`` is untouched. Raises OutputError when
    the parent folder cannot be created or written.
    """
    target = _through_link(Path(target))
    parent = target.parent if str(target.parent) else Path(".")
    if target.exists() and not target.is_dir():
        raise OutputError(f"{target} exists and is not a folder")
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot write into {parent}: {exc.strerror}") from None
    with folder_lock(parent):
        staging = None
        try:
            _step("locked")
            _recover(target)
            staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.staging-", dir=parent))
            os.chmod(staging, _mode_of(target, 0o777))
            yield staging
            _step("filled")
            _fsync_tree(staging)
            _step("flushed")
            if not target.exists():
                staging.rename(target)
                staging = None
            elif _exchange(staging, target):
                _step("exchanged")  # staging now holds the old folder
            else:
                old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=parent))
                old.rmdir()
                target.rename(old)
                _step("moved-old")
                staging.rename(target)
                staging = old
            _fsync_tree_parent(parent)
            _step("swapped")
        except OutputError:
            raise
        except OSError as exc:
            raise OutputError(f"cannot write {target}: {exc.strerror or exc}") from None
        finally:
            if staging is not None:
                shutil.rmtree(staging, ignore_errors=True)


@contextlib.contextmanager
def folder_lock(folder: str | Path) -> Iterator[None]:
    """An exclusive ``flock`` on ``folder`` (an existing folder) while the block runs: a
    second writer into it waits for the first. OutputError when it cannot be opened."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError as exc:
        raise OutputError(f"cannot write into {folder}: {exc.strerror}") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _fsync_tree_parent(parent: Path) -> None:
    fd = os.open(parent, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
