"""A text progress bar for loops over many output files (stderr, no dependency)."""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable, Iterator
from typing import TypeVar

T = TypeVar("T")


def progress(items: Iterable[T], total: int | None = None, label: str = "",
             enabled: bool = True, stream=None) -> Iterator[T]:
    """Yields ``items`` and draws ``label [#####.....] i/n  elapsed`` on ``stream``.

    Redraws at most ten times a second on a terminal (once, at the end, into a log), so
    that walking thousands of frames costs nothing measurable.
    """
    stream = sys.stderr if stream is None else stream
    if total is None:
        try:
            total = len(items)  # type: ignore[arg-type]
        except TypeError:
            total = None
    if not enabled:
        yield from items
        return
    start = time.monotonic()
    last = 0.0
    # Redrawing with '\r' only makes sense on a terminal; a log gets the final line.
    interactive = hasattr(stream, "isatty") and stream.isatty()
    width = 30
    count = 0

    def draw(final: bool = False) -> None:
        elapsed = time.monotonic() - start
        if total:
            filled = int(width * count / total)
            bar = "#" * filled + "." * (width - filled)
            stream.write(f"\r{label} [{bar}] {count}/{total} {elapsed:6.1f} s")
        else:
            stream.write(f"\r{label} {count} {elapsed:6.1f} s")
        if final:
            stream.write("\n")
        stream.flush()

    for item in items:
        yield item
        count += 1
        now = time.monotonic()
        if interactive and now - last > 0.1:
            draw()
            last = now
    draw(final=True)
