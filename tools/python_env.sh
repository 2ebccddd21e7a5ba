#!/usr/bin/env bash
# Creates (or reuses) the Python environment of heeltoe's Pinocchio oracle.
#
#   tools/python_env.sh <venv-dir>
#
# Idempotent: a stamp file inside the venv records what was installed, and pip is skipped when it matches.
# The last line of stdout is the venv's python; everything else goes to stderr or to <venv-dir>/heeltoe-setup.log.
# Works on a fresh Debian 12 with only python3: installs python3-venv with apt-get when venv creation fails and we
# are root. Set PYTHON to choose the interpreter that creates the venv (default: python3).
set -euo pipefail

if [ "$#" -ne 1 ] || [ -z "$1" ]; then
  echo "usage: $0 <venv-dir>" >&2
  exit 2
fi

PYTHON=${PYTHON:-python3}
# The oracle and the plots; then the Python package's build (nanobind, scikit-build-core), its tests (pytest) and
# its tables and studies (pandas, Dask distributed): docs/python.md.
PACKAGES=(pin==4.1.0 example-robot-data==6.0.0 numpy matplotlib
          nanobind==3.1.0 scikit-build-core==1.1.2 pytest==9.2.0 pandas==3.1.1 dask==2026.8.0 distributed==2026.8.0)
STAMP_TEXT="heeltoe-oracle: ${PACKAGES[*]}"

mkdir -p "$(dirname -- "$1")"
VENV=$(cd "$(dirname -- "$1")" && pwd)/$(basename -- "$1")
VPY="$VENV/bin/python"
STAMP="$VENV/.heeltoe-oracle-stamp"
LOG="$VENV/heeltoe-setup.log"

venv_ok() { [ -x "$VPY" ] && "$VPY" -c 'import pip' >/dev/null 2>&1; }

make_venv() {
  # A failed run of Debian's python3 -m venv (no ensurepip) leaves a venv without pip: start again from nothing.
  rm -rf -- "$VENV"
  "$PYTHON" -m venv "$VENV" >&2 && venv_ok
}

if ! venv_ok; then
  if ! make_venv; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
      echo "python_env.sh: '$PYTHON -m venv' failed; installing python3-venv with apt-get" >&2
      export DEBIAN_FRONTEND=noninteractive
      apt-get update -qq >&2
      apt-get install -y -qq python3-venv >&2
      if ! make_venv; then
        echo "python_env.sh: cannot create a venv at $VENV even with python3-venv installed" >&2
        exit 1
      fi
    else
      echo "python_env.sh: '$PYTHON -m venv $VENV' failed (install python3-venv, or run as root)" >&2
      exit 1
    fi
  fi
fi

if [ ! -f "$STAMP" ] || [ "$(cat "$STAMP")" != "$STAMP_TEXT" ] \
   || ! "$VPY" -c 'import pinocchio, numpy, nanobind, pandas, distributed' >/dev/null 2>&1; then
  rm -f -- "$STAMP"
  echo "python_env.sh: installing ${PACKAGES[*]} into $VENV (log: $LOG)" >&2
  if ! "$VPY" -m pip install --disable-pip-version-check --no-input "${PACKAGES[@]}" >"$LOG" 2>&1; then
    echo "python_env.sh: pip install failed; last lines of $LOG:" >&2
    tail -n 30 "$LOG" >&2
    exit 1
  fi
  "$VPY" -c 'import pinocchio, numpy, nanobind, pandas, distributed' >&2
  printf '%s\n' "$STAMP_TEXT" >"$STAMP"
fi

echo "$VPY"
