"""Scenarios from Python: a dict turned into the scenario file's text (docs/scenarios.md) and read by the same
reader as the files, so that a bad value raises the same ScenarioError ("<source>:<line>: [section] key: ...");
and a file read with some of its keys replaced (the studies' parameters)."""
import math
import numbers
import os
import re

from . import _heeltoe

_SECTION = re.compile(r"^\s*\[(.*)\]\s*$")
_KEY = re.compile(r"^\s*([^=#\s][^=]*?)\s*=")


def _value_text(section, key, value):
    """One value as the file format writes it: numbers in shortest round-trip form, lists space-separated."""
    if isinstance(value, bool):
        text = "yes" if value else "no"
    elif isinstance(value, numbers.Integral):
        text = str(int(value))
    elif isinstance(value, numbers.Real):
        if not math.isfinite(float(value)):
            raise _heeltoe.ScenarioError("[%s] %s: %r is not a finite number" % (section, key, value))
        text = repr(float(value))
    elif isinstance(value, (list, tuple)):
        text = " ".join(_value_text(section, key, v) for v in value)
    else:
        text = str(value)
    if "\n" in text or " #" in text or text.startswith("#"):
        raise _heeltoe.ScenarioError("[%s] %s: %r cannot be written as one value (a line break or ' #')"
                                     % (section, key, value))
    return text


def _lines(section, key, value):
    """`key = value` lines: a list of texts or of lists is a repeated key (region, sole, point), one line each."""
    if isinstance(value, (list, tuple)) and value and all(isinstance(v, (str, list, tuple)) for v in value):
        return ["%s = %s" % (key, _value_text(section, key, v)) for v in value]
    return ["%s = %s" % (key, _value_text(section, key, value))]


def scenario_text(sections):
    """The scenario file text of a dict: top-level keys (name, description) as values, sections as dicts.

    >>> scenario_text({"name": "box", "ground": {"friction": 0.3, "region": ["2 0 0.1 ice"]}})
    'name = box\\n[ground]\\nfriction = 0.3\\nregion = 2 0 0.1 ice\\n'
    """
    top = [l for k, v in sections.items() if not isinstance(v, dict) for l in _lines("", k, v)]
    body = []
    for name, keys in sections.items():
        if isinstance(keys, dict):
            body.append("[%s]" % name)
            body += [l for k, v in keys.items() for l in _lines(name, k, v)]
    return "\n".join(top + body) + "\n"


def scenario_from_dict(sections, source="<dict>", folder=""):
    """A WalkScenario from a dict of sections (scenario_text); a relative [robot] urdf is relative to `folder`
    (default: the working folder). Errors name `source` and the line of scenario_text(sections)."""
    return _heeltoe.scenario_from_text(scenario_text(sections), source, folder)


def split_key(name):
    """'ground.friction' → ('ground', 'friction'); 'initial.q.left_hip' → ('initial', 'q.left_hip');
    'name' → ('', 'name') (a top-level key)."""
    if "." not in name:
        return "", name
    section, key = name.split(".", 1)
    return section, key


def override_text(text, overrides):
    """The scenario text with keys replaced: {"section.key": value}. Every line of that key in its section goes,
    the new line(s) take the first one's place (a list of texts gives a repeated key); a key the text lacks is
    added at the end under its section. Lines above a replaced key keep their numbers."""
    lines = text.splitlines()
    section = ""
    where = {}  # (section, key) → [line indices]
    for i, line in enumerate(lines):
        m = _SECTION.match(line)
        if m:
            section = m.group(1).strip()
            continue
        if line.lstrip().startswith("#"):
            continue
        k = _KEY.match(line)
        if k:
            where.setdefault((section, k.group(1)), []).append(i)
    replaced, appended = {}, []
    for name, value in overrides.items():
        section, key = split_key(name)
        new = _lines(section or "(top)", key, value)
        found = where.get((section, key))
        if found:
            replaced[found[0]] = new
            for i in found[1:]:
                replaced[i] = []
        elif section:
            appended += ["[%s]" % section] + new
        else:
            replaced.setdefault(-1, []).extend(new)
    out = list(replaced.get(-1, []))
    for i, line in enumerate(lines):
        out += replaced.get(i, [line])
    return "\n".join(out + appended) + "\n"


def load_scenario(path, overrides=None):
    """A scenario file, with some keys replaced ({"section.key": value}, as override_text): read by the file
    reader, errors naming the file. Relative paths in [robot] stay relative to the file's folder."""
    if not overrides:
        return _heeltoe.load_walk_scenario(os.fspath(path))
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8-sig") as f:
            text = f.read()
    except OSError as e:
        raise _heeltoe.ScenarioError("%s: cannot open the file (%s)" % (path, e.strerror)) from None
    folder = os.path.dirname(path) or "."
    return _heeltoe.scenario_from_text(override_text(text, overrides), path, folder)
