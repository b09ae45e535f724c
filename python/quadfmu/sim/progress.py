"""Progress of a long run on stderr: a bar redrawn in place on a terminal, otherwise (a log, a
pipe, CI) one line per 10 %."""

from __future__ import annotations

import sys


class Progress:
    def __init__(self, label: str, total: int, stream=None):
        self.label, self.total = label, max(1, total)
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.tenths = -1

    def update(self, done: int, detail: str = "") -> None:
        share = done / self.total
        if self.tty:
            self.stream.write(f"\r  {self.label} [{'#' * int(40 * share):<40}] {100 * share:5.1f} %  {detail}")
            if done >= self.total:
                self.stream.write("\n")
        elif int(10 * share) > self.tenths:
            self.tenths = int(10 * share)
            self.stream.write(f"  {self.label} {10 * self.tenths:3d} %  {detail}\n")
        self.stream.flush()
