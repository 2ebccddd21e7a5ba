"""Shared fixtures of the Python tests: the repository's folders, the heeltoe command, the oracle's robots.

ctest runs these with the build's package on PYTHONPATH and HEELTOE_CLI naming the command (tests/CMakeLists.txt);
by hand: PYTHONPATH=build/python HEELTOE_CLI=build/apps/heeltoe build/venv/bin/python -m pytest tests/python
"""
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ORACLE = os.path.join(ROOT, "tests", "oracle")


def repo_path(*parts):
    return os.path.join(ROOT, *parts)


@pytest.fixture(scope="session")
def heeltoe_cli():
    path = os.environ.get("HEELTOE_CLI", repo_path("build", "apps", "heeltoe"))
    if not os.access(path, os.X_OK):
        pytest.fail("the heeltoe command is not at %s (set HEELTOE_CLI)" % path)
    return path


def oracle_robots():
    """(urdf, base) of every robot of tests/oracle/robots.txt, under example-robot-data's folder."""
    found = subprocess.run([sys.executable, os.path.join(ORACLE, "robot_path.py")], capture_output=True, text=True)
    if found.returncode != 0:
        return []
    robots = []
    for line in open(os.path.join(ORACLE, "robots.txt")):
        line = line.strip()
        if line and not line.startswith("#"):
            urdf, base = line.split()
            robots.append((os.path.join(found.stdout.strip(), urdf), base))
    return robots
