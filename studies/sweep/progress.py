"""The one-line progress bar of a sweep (or of a study's sweeps), with the time left."""

from __future__ import annotations

import sys
import time

def _clock(seconds: float) -> str:
    seconds = int(round(max(0.0, seconds)))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class _Progress:
    """One-line progress bar with an estimate of the time left, on stderr.

    On a terminal the line is redrawn in place; otherwise (a log file) one line per update.
    A study's bar (:class:`StudySweep`) also counts the cases found finished (``found``) and
    runs over every sub-sweep: :meth:`expect` grows its total when a sub-sweep has more cases
    than planned; while ``at_most`` the total is an upper bound (a bisection may need fewer).
    """

    WIDTH = 24

    def __init__(self, total: int, skipped: int, enabled: bool, stream=None) -> None:
        self.total, self.skipped, self.enabled = total, skipped, enabled
        self.stream = stream if stream is not None else sys.stderr
        self.done = self.errors = self.found = 0
        self.at_most = False
        self.start = time.perf_counter()
        self.width = 0
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        if enabled and skipped:
            print(f"  {skipped} finished case(s) found, skipped", file=self.stream, flush=True)

    @property
    def count(self) -> int:
        """Cases accounted for: run now, and (in a study's bar) found finished."""
        return self.done + self.found

    def expect(self, pending: int, found: int = 0) -> None:
        """A sub-sweep starts with ``pending`` cases to run and ``found`` found finished."""
        self.found += found
        self.total = max(self.total, self.count + pending)

    def line(self, last: str = "") -> str:
        elapsed = time.perf_counter() - self.start
        share = min(1.0, self.count / self.total) if self.total else 1.0
        filled = int(round(self.WIDTH * share))
        left = self.total - self.count
        eta = elapsed / self.done * left if self.done else float("nan")
        eta_text = _clock(eta) if self.done else "?"
        bound = " at most" if self.at_most and left else ""
        text = (f"  [{'#' * filled}{'.' * (self.WIDTH - filled)}] {self.count}/{self.total}"
                f"{bound}  elapsed {_clock(elapsed)}  left ~{eta_text}")
        if self.found:
            text += f"  ({self.found} found finished)"
        if self.errors:
            text += f"  errors {self.errors}"
        return text + (f"  {last}" if last else "")

    def _draw(self, text: str) -> None:
        if self.tty:
            pad = max(0, self.width - len(text))
            self.stream.write("\r" + text + " " * pad)
            self.width = len(text)
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def update(self, case_id: str, status: str) -> None:
        self.done += 1
        self.errors += status == "error"
        if self.enabled:
            self._draw(self.line(f"{case_id}: {status}"))

    def finish(self) -> None:
        """End of a study: the total becomes the cases there were; the final line is drawn."""
        if self.enabled and (self.total != self.count or (self.found and not self.done)):
            self.total = self.count
            self._draw(self.line("done"))
        self.total = self.count

    def close(self) -> None:
        if self.enabled and self.tty and self.width:
            self.stream.write("\n")
            self.stream.flush()
