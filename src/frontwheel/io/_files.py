"""A geometry file's text, and the names taken from a file's name: what every format reads the same way."""
from __future__ import annotations

from pathlib import Path

from frontwheel.hardpoints import GeometryError

MAX_FILE_BYTES = 16 << 20  # a geometry file larger than this is not one


def as_text(name: str) -> str:
    """A file name as text: an undecodable byte (a lone surrogate in the str) as U+FFFD."""
    return name.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def stem(path) -> str:
    """A file's name without its suffix, as text: the default name."""
    return as_text(Path(path).stem)


def read_text(path: Path, kind: str) -> str:
    """A geometry file's text: UTF-8, at most MAX_FILE_BYTES; every failure a GeometryError."""
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise GeometryError(f"{path}: cannot read ({exc.strerror or exc})") from None
    if len(data) > MAX_FILE_BYTES:
        raise GeometryError(f"{path}: larger than {MAX_FILE_BYTES >> 20} MiB, which no {kind} file is")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise GeometryError(f"{path}: not a UTF-8 text {kind} file (byte 0x{data[exc.start]:02x} at offset "
                            f"{exc.start}; a UTF-16 or Latin-1 file must be converted to UTF-8)") from None

