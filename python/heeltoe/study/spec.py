"""What a study runs: a base scenario, the parameters to vary (a grid, a list, or random draws from ranges with a
seed), and the scenario keys they set. A parameter named `section.key` is a scenario key; any other name is a
variable that the templates of `set` use ("ground.region" = "{x0} 0 {K} slippery")."""
import ast
import hashlib
import itertools
import json
import math
import operator
import os
import re

import numpy as np

_TEMPLATE = re.compile(r"\{([^{}]+)\}")
_OPERATORS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
              ast.Pow: operator.pow, ast.USub: operator.neg, ast.UAdd: operator.pos}


class StudyError(ValueError):
    """A study description that cannot be run; the message names the key at fault."""


def _evaluate(expression, names, where):
    """Arithmetic on numbers and parameter names (+ - * / **), nothing else."""
    def walk(node):
        if isinstance(node, ast.Expression):
            return walk(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return node.value
        if isinstance(node, ast.Name):
            if node.id not in names:
                raise StudyError("%s: '%s' is not a parameter of the study" % (where, node.id))
            return names[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
            return _OPERATORS[type(node.op)](walk(node.left), walk(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPERATORS:
            return _OPERATORS[type(node.op)](walk(node.operand))
        raise StudyError("%s: '%s' is not arithmetic on parameters" % (where, expression))
    try:
        return walk(ast.parse(expression.strip(), mode="eval"))
    except SyntaxError:
        raise StudyError("%s: '%s' is not arithmetic on parameters" % (where, expression)) from None


def _number_text(x):
    if isinstance(x, float) and x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(x) if isinstance(x, float) else str(x)


def fill_template(value, names, where):
    """A `set` value for one run: '{expr}' alone gives the number, other text has each {expr} written in."""
    if not isinstance(value, str):
        return value
    whole = _TEMPLATE.fullmatch(value.strip())
    if whole:
        return _evaluate(whole.group(1), names, where)
    return _TEMPLATE.sub(lambda m: _number_text(_evaluate(m.group(1), names, where)), value)


def run_id(parameters):
    """A stable name of a run from its parameter values (the key for resuming a study)."""
    text = json.dumps(parameters, sort_keys=True, default=float)
    return hashlib.sha1(text.encode()).hexdigest()[:12]


class Study:
    """A base scenario file and its runs.

    parameters, one of:
      grid={"ground.friction": [0.1, 0.5], "K": [...]}       every combination
      runs=[{"ground.friction": 0.1}, ...]                    these runs
      ranges={"K": (0.01, 0.3)}, samples=100, seed=1          uniform random draws
    set: {"section.key": value or template}, applied to every run after its scenario-key parameters.
    end: the end time of every run (s), instead of the scenario's.
    """

    def __init__(self, scenario, grid=None, runs=None, ranges=None, samples=0, seed=0, set=None, end=None,
                 name=None, plot=None):
        modes = [m for m in (grid, runs, ranges) if m]
        if len(modes) != 1:
            raise StudyError("a study varies its parameters by exactly one of grid, runs or ranges")
        self.scenario = os.path.abspath(os.fspath(scenario))
        self.name = name or os.path.splitext(os.path.basename(self.scenario))[0]
        self.grid, self.runs_given, self.ranges = grid, runs, ranges
        self.samples, self.seed = int(samples), int(seed)
        if ranges and self.samples <= 0:
            raise StudyError("ranges: samples must be a positive number of draws")
        self.set = dict(set or {})
        self.end = end
        self.plot = dict(plot or {})

    def parameter_names(self):
        if self.grid:
            return list(self.grid)
        if self.ranges:
            return list(self.ranges)
        names = []
        for r in self.runs_given:
            names += [n for n in r if n not in names]
        return names

    def parameter_sets(self):
        """Every run's parameter values, in a fixed order."""
        if self.grid:
            names = list(self.grid)
            return [dict(zip(names, values)) for values in itertools.product(*(self.grid[n] for n in names))]
        if self.ranges:
            rng = np.random.default_rng(self.seed)
            draws = {n: rng.uniform(float(lo), float(hi), self.samples) for n, (lo, hi) in self.ranges.items()}
            return [{n: float(draws[n][i]) for n in self.ranges} for i in range(self.samples)]
        return [dict(r) for r in self.runs_given]

    def overrides(self, parameters):
        """The scenario keys one run sets: its scenario-key parameters, then `set`, then the end time."""
        keys = {n: v for n, v in parameters.items() if "." in n}
        for key, value in self.set.items():
            keys[key] = fill_template(value, parameters, "set %s" % key)
        if self.end is not None:
            keys["run.end"] = self.end
        for key, value in keys.items():
            if isinstance(value, float) and not math.isfinite(value):
                raise StudyError("%s: %r is not a finite number" % (key, value))
        return keys

    def tasks(self):
        """(run id, parameters, overrides) of every run."""
        out, seen = [], set()
        for p in self.parameter_sets():
            rid = run_id(p)
            if rid in seen:
                raise StudyError("two runs have the same parameters %s" % p)
            seen.add(rid)
            out.append((rid, p, self.overrides(p)))
        return out


def load_study(path):
    """A study file (TOML or JSON): scenario (relative to the file), grid / runs / ranges (+ samples, seed), set,
    end, plot = {x, y, log_x, log_y}."""
    path = os.fspath(path)
    with open(path, "rb") as f:
        if path.endswith(".json"):
            spec = json.load(f)
        else:
            import tomllib
            spec = tomllib.load(f)
    known = {"scenario", "name", "grid", "runs", "ranges", "samples", "seed", "set", "end", "plot"}
    unknown = sorted(set(spec) - known)
    if unknown:
        raise StudyError("%s: unknown key %s (known: %s)" % (path, unknown[0], ", ".join(sorted(known))))
    if "scenario" not in spec:
        raise StudyError("%s: no scenario" % path)
    scenario = os.path.join(os.path.dirname(os.path.abspath(path)), spec.pop("scenario"))
    spec.setdefault("name", os.path.splitext(os.path.basename(path))[0])
    return Study(scenario, **spec)
