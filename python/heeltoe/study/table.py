"""The results table: one CSV row per run, appended and flushed to the disk as each run finishes, so that an
interrupted study loses no finished row and resumes where it stopped."""
import csv
import os


class ResultTable:
    def __init__(self, path, columns):
        self.path = os.fspath(path)
        self.columns = list(columns)
        self.done = self._read_done()
        new = not os.path.exists(self.path) or os.path.getsize(self.path) == 0
        self._file = open(self.path, "a", newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._file, fieldnames=self.columns, extrasaction="raise")
        if new:
            self._writer.writeheader()
            self._sync()

    def _read_done(self):
        """The run ids already in the table; a last line cut short by an interruption is dropped."""
        if not os.path.exists(self.path) or os.path.getsize(self.path) == 0:
            return set()
        with open(self.path, "rb") as f:
            data = f.read()
        if not data.endswith(b"\n"):
            with open(self.path, "r+b") as f:
                f.truncate(data.rfind(b"\n") + 1)
        with open(self.path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        if not rows:
            return set()
        if rows[0] != self.columns:
            raise ValueError("%s holds the results of another study (its columns are %s; this study's are %s): "
                             "choose another --out" % (self.path, ", ".join(rows[0]), ", ".join(self.columns)))
        return {r[0] for r in rows[1:] if len(r) == len(self.columns)}

    def write(self, row):
        self._writer.writerow({c: row.get(c, "") for c in self.columns})
        self._sync()
        self.done.add(row["run"])

    def _sync(self):
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self):
        self._file.close()


def read_table(path):
    """The results as a pandas DataFrame."""
    import pandas as pd
    return pd.read_csv(path, keep_default_na=False, na_values=[""])
