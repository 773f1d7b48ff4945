"""Progress a person can read, around Snakemake: its standard error passes through unchanged,
and after each of its "N of M steps (P%) done" lines one more line says how many steps are done,
how many are known (the pipeline's checkpoints, its sweeps' refinements, add steps as they go,
so Snakemake's M and percentage can go backwards: this line's total only grows) and, once a
tenth of the known steps and at least 3 are done, about how long is left at the rate so far.

    python -m pipeline.taga.progress -- SNAKEMAKE ARGS...

Its exit status is the command's; Ctrl-C reaches the command directly, a SIGTERM is passed on.
"""
from __future__ import annotations

import re
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from typing import IO, Callable, TextIO

STEPS = re.compile(r"^(\d+) of (\d+) steps \(\d+%\) done")


@dataclass
class Progress:
    """The steps seen so far and when the first line came (clock: seconds, monotonic)."""
    clock: Callable[[], float] = time.monotonic
    start: float | None = None
    done: int = 0
    known: int = 0

    def line(self, text: str) -> str | None:
        """The progress line to print after one of Snakemake's lines, None for other lines."""
        m = STEPS.match(text.strip())
        if not m:
            return None
        now = self.clock()
        if self.start is None:
            self.start = now
        self.done = max(self.done, int(m.group(1)))
        self.known = max(self.known, int(m.group(2)))
        out = f"progress: {self.done} done of the {self.known} steps known so far (checkpoints may add steps)"
        elapsed = now - self.start
        if self.done >= 3 and self.done >= self.known / 10 and elapsed > 0 and self.done < self.known:
            left = elapsed / self.done * (self.known - self.done)
            out += f"; {fmt_minutes(elapsed)} so far, about {fmt_minutes(left)} left for the known steps"
        return out


def fmt_minutes(s: float) -> str:
    return f"{s / 60:.0f} min" if s >= 90 else f"{s:.0f} s"


def relay(src: IO[str], dst: TextIO, p: Progress) -> None:
    for text in src:
        dst.write(text)
        extra = p.line(text)
        if extra:
            dst.write(extra + "\n")
        dst.flush()


def main(argv: list[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if args and args[0] == "--":
        args = args[1:]
    if not args or args[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if args else 2
    child = subprocess.Popen(args, stderr=subprocess.PIPE, text=True, bufsize=1)

    def forward(sig: int, _frame: object) -> None:
        child.send_signal(sig)
    # Ctrl-C reaches the command itself (one process group); a SIGTERM sent to this process is
    # passed on, and this process relays the command's last words until it has stopped
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, forward)
    assert child.stderr is not None
    relay(child.stderr, sys.stderr, Progress())
    return child.wait()


if __name__ == "__main__":
    sys.exit(main())
