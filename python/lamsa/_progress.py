"""A sweep's progress line on stderr, as the command's (docs/sweeps.md):
done/total, rate, ETA, failures so far."""
import sys
import time


class Progress:
    def __init__(self, total, stream=None):
        self.total, self.stream = total, stream or sys.stderr
        self.start = self.last = time.monotonic()

    def update(self, done, failures, final=False):
        now = time.monotonic()
        if not final and now - self.last < 0.2:
            return
        self.last = now
        rate = done / (now - self.start) if now > self.start else 0.0
        eta = f"{(self.total - done) / rate:.0f} s" if rate > 0 else "?"
        self.stream.write(f"\r{done}/{self.total} points, {rate:.1f}/s, ETA {eta}, "
                          f"{failures} not ok\x1b[K")
        if final:
            self.stream.write("\n")
        self.stream.flush()


def progress_for(progress, total):
    """A Progress when `progress` is True, or None (the default) and stderr
    is a terminal; else None."""
    if progress is None:
        progress = sys.stderr.isatty()
    return Progress(total) if progress else None
