#!/usr/bin/env bash
# One-command setup, safe to rerun:
#   1. (root only) the system libraries of the native engine, and python3-venv;
#   2. a virtual environment, .venv in this folder, unless PYTHON names an
#      interpreter to install into (it must not be an externally managed one);
#   3. the benchmark's robot models and VAMP's headers into the model cache (kept
#      between runs), before the build, which compiles collision: vamp from them;
#   4. the package with its test extras (the native engine is compiled when its
#      libraries are there; reruns rebuild only what changed).
# It never installs into the system's Python (PEP 668) and never uses
# --break-system-packages.
set -euo pipefail
cd "$(dirname "$0")"
say() { echo "setup: $*" >&2; }
die() { say "$*"; exit 1; }

NATIVE_LIBS="libompl-dev libfcl-dev liboctomap-dev libeigen3-dev pdqsort-dev"
BASE_PY=${PYTHON:-python3}
command -v "$BASE_PY" >/dev/null || die "no $BASE_PY found; install Python 3.11 or newer (apt-get install python3 python3-venv) or set PYTHON=/path/to/python3.11"
"$BASE_PY" -c 'import sys; sys.exit(sys.version_info < (3, 11))' \
  || die "Python 3.11 or newer is needed, $("$BASE_PY" -c 'import sys; print(sys.executable, sys.version.split()[0])') found; install python3.11 (e.g. apt-get install python3.11 python3.11-venv) and rerun with PYTHON=python3.11"

if [ -n "${PYTHON:-}" ] && "$PYTHON" -c 'import sys, sysconfig, os; sys.exit(not (sys.prefix == sys.base_prefix and os.path.exists(os.path.join(sysconfig.get_path("stdlib"), "EXTERNALLY-MANAGED"))))'; then
  die "PYTHON=$PYTHON is externally managed (PEP 668): pip may not install into it; unset PYTHON to install into ./.venv"
fi

root=0; [ "$(id -u)" = 0 ] && root=1
have_apt=0; command -v apt-get >/dev/null && have_apt=1

if [ $root = 1 ] && [ $have_apt = 1 ]; then
  # libompl-dev & co. let the build compile the native engine; without them
  # everything still works on the Python engine. g++ builds it; python3-venv
  # is what Debian's python3 needs for `-m venv`.
  v=$("$BASE_PY" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
  want="$NATIVE_LIBS g++"
  # headers and venv of Debian's own python
  [ "$("$BASE_PY" -c 'import sys; print(sys.base_prefix)')" = /usr ] && want="$want python$v-dev python$v-venv"
  missing=""
  for p in $want; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
  if [ -n "$missing" ]; then
    apt-get update -qq || say "apt-get update failed; continuing"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null \
      || say "could not install$missing; without them the Python engine will be used"
  fi
else
  if [ $root = 0 ]; then
    say "not root: skipping the system libraries of the native engine ($NATIVE_LIBS)."
  else
    say "no apt-get: skipping the system libraries of the native engine ($NATIVE_LIBS)."
  fi
  say "Unless they are installed already, plans run on the Python engine; for the native one later:"
  say "  sudo apt-get install $NATIVE_LIBS g++ && bash setup.sh"
fi

# OMPL's headers sit in a folder named after its version (ompl-1.5 on Debian 12, ompl-1.6 on
# Ubuntu 24.04), so ask pkg-config, then look where distributions and source builds put them.
ompl_include() {
  local d
  d=$(pkg-config --variable=includedir ompl 2>/dev/null) && [ -e "$d/ompl/config.h" ] && { echo "$d"; return 0; }
  for d in /usr/include/ompl-* /usr/local/include/ompl-* /usr/include /usr/local/include; do
    [ -e "$d/ompl/config.h" ] && { echo "$d"; return 0; }
  done
  return 1
}
# "1.5.2" from OMPL's config.h (its OMPL_VERSION string is empty in Debian's build)
ompl_version() {
  sed -n 's/^#define OMPL_\(MAJOR\|MINOR\|PATCH\)_VERSION \([0-9]*\).*/\2/p' "$1/ompl/config.h" | paste -sd.
}

if OMPL_INCLUDE=$(ompl_include); then
  # Libraries there but no compiler: the build would silently fall back to the
  # Python engine, which is not what someone who installed them wants.
  if ! command -v c++ >/dev/null && ! command -v g++ >/dev/null; then
    die "the native engine's libraries are installed but there is no C++ compiler; install one (sudo apt-get install g++) and rerun, or uninstall libompl-dev to use the Python engine only"
  fi
  # the range hyperplan/engines/native/CMakeLists.txt builds against
  v=$(ompl_version "$OMPL_INCLUDE")
  case "$v" in
    1.5.*|1.6.*|1.7.*) say "OMPL $v in $OMPL_INCLUDE: building the native engine" ;;
    *) say "OMPL ${v:-of unknown version} in $OMPL_INCLUDE: the native engine supports OMPL 1.5 to 1.7 and will not be built; plans run on the Python engine" ;;
  esac
fi

if [ -n "${PYTHON:-}" ]; then
  PY=$PYTHON
  VENV=""
else
  VENV=.venv
  if [ -x "$VENV/bin/python" ] && "$VENV/bin/python" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; then
    say "reusing $VENV"
  else
    rm -rf "$VENV"
    "$BASE_PY" -m venv "$VENV" 2>/dev/null || {
      v=$("$BASE_PY" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
      die "$BASE_PY cannot make a virtual environment; install python$v-venv (sudo apt-get install python$v-venv) and rerun"
    }
  fi
  PY=$VENV/bin/python
fi

"$PY" -m pip install -q --upgrade pip >/dev/null 2>&1 || true
# stdlib only, from this source tree: the models, and VAMP's headers for the build below
"$PY" -m hyperplan.robot.models
"$PY" -m pip install -q -e '.[test]'
"$PY" -m hyperplan.cli --version
# The shipped robots' sphere models (collision: spheres, and VAMP's self check) take minutes of CPU
# to fit the first time; fit them here, once, so neither the first such run nor the tests pay it.
say "fitting the shipped robots' sphere models (once; cached with the models)"
"$PY" -m hyperplan.cli robot spheres robots/*.yaml \
  || say "could not fit the sphere models now; the first run with collision: spheres or vamp fits them"
if [ -n "$VENV" ]; then
  say "done. Activate the environment in your shell with:  . $VENV/bin/activate"
else
  say "done (installed into $PY)."
fi
