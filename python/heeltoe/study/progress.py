"""The progress bar of a study on stderr: runs done and failed of the total, runs per second, time left."""
import sys
import time


class Progress:
    def __init__(self, total, already=0, stream=None, width=30):
        self.total, self.done, self.failed, self.already = total, already, 0, already
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.began = time.perf_counter()
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self._last = 0.0

    def add(self, failed):
        self.done += 1
        self.failed += bool(failed)
        now = time.perf_counter()
        if self.tty or now - self._last > 5.0 or self.done == self.total:
            self._last = now
            self.stream.write(("\r" if self.tty else "") + self.line() + ("" if self.tty else "\n"))
            self.stream.flush()

    def line(self):
        elapsed = time.perf_counter() - self.began
        ran = self.done - self.already
        rate = ran / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else float("nan")
        filled = int(self.width * self.done / self.total) if self.total else self.width
        return "[%s%s] %d/%d runs, %d failed, %.2f runs/s, %s left" % (
            "#" * filled, "." * (self.width - filled), self.done, self.total, self.failed, rate,
            "%.0f s" % left if left == left else "?")

    def finish(self):
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()
