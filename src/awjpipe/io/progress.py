"""A one-line progress bar on stderr (simulated time, steps, ETA); silent when
stderr is not a terminal, so logs and CI stay clean."""

import sys
import time


class Progress:
    def __init__(self, t_end, label="", stream=None, min_interval=0.5):
        self.t_end = t_end
        self.label = label
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty()
        self.start = time.perf_counter()
        self.last = 0.0
        self.min_interval = min_interval

    def update(self, t, steps):
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self.last < self.min_interval and t < self.t_end:
            return
        self.last = now
        frac = min(t / self.t_end, 1.0) if self.t_end > 0 else 1.0
        elapsed = now - self.start
        eta = elapsed * (1.0 - frac) / frac if frac > 0 else float("inf")
        bar = "#" * int(30 * frac)
        self.stream.write(f"\r{self.label} [{bar:<30}] t={t:.3e} s ({100 * frac:5.1f} %) "
                          f"steps={steps} eta={eta:6.1f} s")
        self.stream.flush()

    def close(self):
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()
