"""Progress of long plans: a one-line bar on stderr when it is a terminal, nothing otherwise.

`Progress()(done, total, label)` is the callback `compiler.planner.plan(progress=...)` takes.
"""

from __future__ import annotations

import sys
import time


class Progress:
    """Redraws at most every 0.1 s; `close()` clears the line."""

    def __init__(self, stream=None, width: int = 30, enabled: bool | None = None, title: str = "planning"):
        self.title = title
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.enabled = bool(getattr(self.stream, "isatty", lambda: False)()) if enabled is None else enabled
        self._last = 0.0
        self._drawn = False

    def __call__(self, done: int, total: int, label: str = "") -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if done < total and now - self._last < 0.1:
            return
        self._last = now
        filled = int(self.width * done / max(total, 1))
        bar = "#" * filled + "-" * (self.width - filled)
        self.stream.write(f"\r{self.title} [{bar}] {done}/{total} {label:<16.16}")
        self.stream.flush()
        self._drawn = True

    def close(self) -> None:
        if self.enabled and self._drawn:
            self.stream.write("\r" + " " * (self.width + 40) + "\r")
            self.stream.flush()
            self._drawn = False
