#!/usr/bin/env bash
# One-command setup: system libraries for the native engine (when we are root),
# the package with its test extras, and the benchmark's robot models.
set -euo pipefail
cd "$(dirname "$0")"
PY=${PYTHON:-python3}
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
  # libompl-dev & co. let the build compile the native engine; without them
  # everything still works on the Python engine.
  apt-get update -qq || echo "setup: apt-get update failed; continuing" >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    libompl-dev libfcl-dev liboctomap-dev libeigen3-dev >/dev/null \
    || echo "setup: could not install the native engine's libraries; the Python engine will be used" >&2
fi
"$PY" -m pip install -q --upgrade pip >/dev/null 2>&1 || true
"$PY" -m pip install -q -e '.[test]'
"$PY" -m hyperplan.cli fetch-models
