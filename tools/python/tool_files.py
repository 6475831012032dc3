"""Files as the tools in this folder read and write them (standard library only): an input only
from a regular file of a bounded size, so a FIFO cannot hang a tool nor /dev/zero fill its
memory; an output only through a temporary in its own folder, renamed over the named file,
never onto a folder, a link, a device, a FIFO or one of the tool's inputs (the rules agm's own
commands keep: README.md, "Reliability")."""

import os
import stat
import tempfile

# The largest input a tool reads (a poses.csv of a long run is tens of MB).
MAX_INPUT_BYTES = 256 << 20


class Refused(Exception):
    """Bad input: the message names the file or option and what was expected."""


def _kind(mode):
    for test, name in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"), (stat.S_ISLNK, "a symbolic link")):
        if test(mode):
            return name
    return "not a regular file"


def check_input(path, what, limit=MAX_INPUT_BYTES):
    """Raises Refused unless 'path' is a regular file (links followed) of at most 'limit' bytes."""
    try:
        status = os.stat(path)
    except OSError as error:
        raise Refused(f"{path}: cannot read the {what} ({error.strerror})") from None
    if not stat.S_ISREG(status.st_mode):
        raise Refused(f"{path}: the {what} is {_kind(status.st_mode)}; expected a regular file")
    if status.st_size > limit:
        raise Refused(f"{path}: the {what} is {status.st_size} bytes; expected at most {limit}")


def read_text(path, what, limit=MAX_INPUT_BYTES, newline=None):
    """The text of 'path' (UTF-8), checked by check_input; Refused naming the file otherwise."""
    check_input(path, what, limit)
    try:
        with open(path, encoding="utf-8", newline=newline) as f:
            return f.read()
    except UnicodeDecodeError as error:
        raise Refused(f"{path}: the {what} is not UTF-8 text (byte {error.start}); expected a text file") from None
    except OSError as error:
        raise Refused(f"{path}: cannot read the {what} ({error.strerror})") from None


def check_output(path, inputs=()):
    """Raises Refused when 'path' cannot be an output: empty, a folder (or ending in '/'), one of
    'inputs' (links followed: the input named, not the link, is what would be lost), or an
    existing file that is not a regular one (a link, a device, a FIFO)."""
    if not path:
        raise Refused("the output path is empty; expected a file name")
    if path.endswith("/") or (os.path.isdir(path) and not os.path.islink(path)):
        raise Refused(f"{path}: is a folder; expected the name of a file to write")
    for source in inputs:
        if source and os.path.exists(source) and os.path.exists(path) and os.path.samefile(path, source):
            raise Refused(f"{path}: is an input ({source}); expected another file")
    if os.path.lexists(path):
        mode = os.lstat(path).st_mode
        if not stat.S_ISREG(mode):
            raise Refused(f"{path}: is {_kind(mode)}; expected a regular file or a new name "
                          "(outputs replace files by rename, never through a link or onto a device)")


def write_atomically(path, write, inputs=(), binary=False):
    """Calls write(file) on a temporary beside 'path' (its name ends as 'path' does, so tools that
    pick a format by the ending pick the same), then renames it over 'path' (checked by
    check_output, again just before the rename); the temporary is removed on any failure."""
    check_output(path, inputs)
    folder = os.path.dirname(os.path.abspath(path))
    name = os.path.basename(path)
    try:
        os.makedirs(folder, exist_ok=True)
        handle, temporary = tempfile.mkstemp(prefix=f".{name}.", suffix=os.path.splitext(name)[1], dir=folder)
    except OSError as error:  # One error line, as every refusal: an unwritable folder, a file in its place.
        raise Refused(f"{path}: cannot write a temporary in {folder} ({error.strerror or error})") from None
    try:
        with (os.fdopen(handle, "wb") if binary else os.fdopen(handle, "w", encoding="utf-8")) as f:
            write(f)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        check_output(path, inputs)
        os.replace(temporary, path)
    except BaseException as error:
        os.unlink(temporary)
        if isinstance(error, OSError):
            raise Refused(f"{path}: cannot write ({error.strerror or error})") from None
        raise
