"""Writing files safely: where uaplan may write, and how.

An output path is either a new path in an existing, writable directory or an existing regular
file (a symbolic link is followed to one).  Anything else - a device such as ``/dev/null``, a
directory, a FIFO, a socket, an input of the same command (the task file, its URDF, the result
being plotted) - is refused with :class:`~uaplan.errors.OutputError` before any work starts,
and left untouched.

Every file is written atomically: into a hidden temporary file beside its destination, flushed
to disk, given the mode a new file gets under the umask (an existing file keeps its own), then
renamed over the destination.  An interrupted or failed write leaves the previous file as it was
and no temporary file behind.
"""

from __future__ import annotations

import os
import stat
import tempfile
from typing import BinaryIO, Callable, Iterable, Sequence

from .errors import OutputError, shown_path


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _same(a: str, b: str) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def check_output_file(option: str, path: "str | os.PathLike[str]", inputs: Iterable[str] = ()) -> str:
    """The file to write for ``path`` (a symbolic link resolved), or OutputError.

    Args:
        option: The option or argument naming the path, for the message (``--output``).
        path: The path as given.
        inputs: Paths the same command reads; writing over one is refused.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise OutputError(option, repr(path), "must be a file path")
    path = os.fspath(path)
    if not isinstance(path, str) or not path.strip():
        raise OutputError(option, repr(path), "must be a file path, not empty")
    if "\0" in path:
        raise OutputError(option, path, "holds a NUL character")
    target = os.path.realpath(path)  # follows every symbolic link, also a dangling one's name
    if path.endswith(os.sep) or os.path.isdir(target):
        raise OutputError(option, path, "is a directory; give a file name")
    for source in inputs:
        if source and _same(target, source):
            raise OutputError(option, path, f"is an input of this command ({source}); choose another file")
    try:
        info = os.stat(target)
    except FileNotFoundError:
        info = None
    except OSError as e:
        raise OutputError(option, path, f"cannot be examined ({e.strerror})") from None
    if info is not None and not stat.S_ISREG(info.st_mode):
        raise OutputError(option, path, f"is {_kind(info.st_mode)}; uaplan writes only regular files")
    directory = os.path.dirname(target)
    if not os.path.isdir(directory):
        raise OutputError(option, path, f"directory {shown_path(directory)} does not exist")
    if not os.access(directory, os.W_OK | os.X_OK):
        raise OutputError(option, path, f"directory {shown_path(directory)} is not writable")
    if info is not None and not os.access(target, os.W_OK):
        raise OutputError(option, path, "is not writable")
    return target


def check_output_directory(option: str, path: "str | os.PathLike[str]", names: Sequence[str],
                           inputs: Iterable[str] = ()) -> str:
    """The directory for files ``names`` (a new one, or an existing one), each file checked as by
    :func:`check_output_file`; the directory itself is created only when the files are written."""
    if not isinstance(path, (str, os.PathLike)) or not os.fspath(path).strip():
        raise OutputError(option, repr(path), "must be a directory path, not empty")
    path = os.fspath(path)
    target = os.path.realpath(path)
    if os.path.exists(target):
        if not os.path.isdir(target):
            raise OutputError(option, path, "exists and is not a directory")
        for name in names:
            check_output_file(option, os.path.join(target, name), inputs)
        return target
    parent = os.path.dirname(target)
    if not os.path.isdir(parent):
        raise OutputError(option, path, f"directory {shown_path(parent)} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(option, path, f"directory {shown_path(parent)} is not writable")
    return target


def _new_file_mode() -> int:
    """0o666 less the umask, read without changing it where Linux tells it (other threads may be
    creating files), else by setting it and putting it back."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return 0o666 & ~int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def write_atomically(path: "str | os.PathLike[str]", write: Callable[[BinaryIO], object]) -> str:
    """Call ``write(file)`` on a temporary file beside ``path``, then rename it over ``path``.

    ``path`` should come from :func:`check_output_file` (a symbolic link already resolved).
    Returns the path written.
    """
    path = os.path.realpath(os.fspath(path))
    directory, name = os.path.split(path)
    try:
        mode = stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        mode = _new_file_mode()
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:  # also KeyboardInterrupt and the CLI's SIGTERM: no temporary file left
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return path


def write_text_atomically(path: "str | os.PathLike[str]", text: str) -> str:
    """:func:`write_atomically` for a text, encoded as UTF-8."""
    return write_atomically(path, lambda f: f.write(text.encode("utf-8")))
