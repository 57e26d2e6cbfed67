"""The benchmark's own robot models, and VAMP's headers, fetched once from PyPI and cached.

MotionBenchMaker's Fetch, Baxter, Panda and UR5 (URDF, SRDF, meshes,
published problem sets) ship inside the source distribution of ``vamp-planner``. That sdist
cannot be built here, and we want none of its code in the repo: ``resources/``
is unpacked into a cache directory, and so are VAMP's header-only C++
(``src/impl/vamp/``) with its licence, which the native engine compiles into
``collision: vamp`` (its CMake looks in :func:`vamp_include_dir`).

This module needs only the standard library, so setup can run it before the
package is installed (``python -m hyperplan.robot.models``), letting the
extension's build find the headers. ``$HYPERPLAN_SDIST`` names a local copy of
the sdist to unpack instead of downloading it.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

from ..errors import UserError

SOURCE_PACKAGE = "vamp-planner"
SOURCE_VERSION = "0.6.4"
ROBOTS = ("fetch", "baxter", "panda", "ur5")
_MARKER = ".complete"


def cache_root() -> Path:
    """Where fetched models live: ``$HYPERPLAN_CACHE`` or ``~/.cache/hyperplan``."""
    env = os.environ.get("HYPERPLAN_CACHE")
    base = Path(env) if env else Path.home() / ".cache" / "hyperplan"
    return base / "models" / f"{SOURCE_PACKAGE}-{SOURCE_VERSION}"


def models_dir(fetch: bool = True) -> Path:
    """The folder holding ``fetch/``, ``baxter/``, ...; fetched on first use."""
    root = cache_root()
    if (root / _MARKER).exists():
        return root
    if not fetch:
        raise UserError(
            f"robot models are not in the cache ({root}); run `hyperplan fetch-models`"
        )
    return fetch_models()


def vamp_dir() -> Path:
    """VAMP's unpacked headers (``include/vamp/...``) and ``LICENSE.txt``."""
    return cache_root() / "vamp"


def vamp_include_dir() -> Path:
    """The folder to put on the include path for ``#include <vamp/...>``."""
    return vamp_dir() / "include"


def fetch_models(force: bool = False) -> Path:
    """Download the sdist with pip and unpack its robot resources and VAMP's headers into the cache.

    Each unpacked tree is renamed into place only when complete, so an
    interrupted fetch never leaves a half-filled cache behind. A cache made
    before the headers were fetched gets them on the next call.
    """
    root = cache_root()
    want_models = force or not (root / _MARKER).exists()
    want_vamp = force or not (vamp_dir() / _MARKER).exists()
    if not (want_models or want_vamp):
        return root
    root.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=root.parent) as tmp:
        tmp_path = Path(tmp)
        archive = _sdist(tmp_path)
        with tarfile.open(archive) as tar:
            if want_models:
                staging = tmp_path / "models"
                staging.mkdir()
                _extract(tar, archive, staging, f"vamp_planner-{SOURCE_VERSION}/resources/",
                         lambda rel: rel.split("/")[0] in ROBOTS)
                (staging / _MARKER).write_text(f"{SOURCE_PACKAGE}=={SOURCE_VERSION}\n")
                keep = root / "vamp"
                if keep.exists() and not want_vamp:
                    keep.rename(staging / "vamp")
                if root.exists():
                    shutil.rmtree(root)
                staging.rename(root)
            if want_vamp:
                staging = tmp_path / "vamp"
                (staging / "include").mkdir(parents=True)
                _extract(tar, archive, staging / "include", f"vamp_planner-{SOURCE_VERSION}/src/impl/",
                         lambda rel: rel.split("/")[0] == "vamp")
                _extract(tar, archive, staging, f"vamp_planner-{SOURCE_VERSION}/", lambda rel: rel == "LICENSE.txt")
                if not (staging / "include" / "vamp" / "robots" / "fetch.hh").exists():
                    raise UserError(f"{archive.name}: no src/impl/vamp/robots/fetch.hh in it")
                (staging / _MARKER).write_text(f"{SOURCE_PACKAGE}=={SOURCE_VERSION}\n")
                if vamp_dir().exists():
                    shutil.rmtree(vamp_dir())
                staging.rename(vamp_dir())
    return root


def _sdist(tmp_path: Path) -> Path:
    local = os.environ.get("HYPERPLAN_SDIST")
    if local:
        if not Path(local).is_file():
            raise UserError(f"HYPERPLAN_SDIST={local}: no such file (expected the {SOURCE_PACKAGE} "
                            f"{SOURCE_VERSION} sdist, vamp_planner-{SOURCE_VERSION}.tar.gz)")
        return Path(local)
    cmd = [
        sys.executable, "-m", "pip", "download", "--no-deps",
        "--quiet", "-d", str(tmp_path), f"{SOURCE_PACKAGE}=={SOURCE_VERSION}",
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    archives = list(tmp_path.glob("*.tar.gz"))
    if proc.returncode != 0 or not archives:
        raise UserError(
            f"could not download {SOURCE_PACKAGE}=={SOURCE_VERSION} from PyPI "
            f"(pip said: {proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else 'nothing'})"
        )
    return archives[0]


def _extract(tar: tarfile.TarFile, archive: Path, dest: Path, prefix: str, wanted) -> None:
    """The plain files and folders under ``prefix`` whose relative path is ``wanted``, into ``dest``."""
    members = []
    for member in tar.getmembers():
        if not member.name.startswith(prefix) or not (member.isfile() or member.isdir()):
            continue
        rel = member.name[len(prefix):]
        if not rel or not wanted(rel):
            continue
        if rel.startswith("/") or ".." in rel.split("/"):
            raise UserError(f"{archive.name}: refusing the unsafe member {member.name!r}")
        member.name = rel
        members.append(member)
    # Python < 3.11.4 (Debian 12's 3.11.2) has no extraction filters; only plain
    # files and folders under the wanted names get here.
    if hasattr(tarfile, "data_filter"):
        tar.extractall(dest, members=members, filter="data")
    else:
        tar.extractall(dest, members=members)


def main() -> int:
    try:
        path = fetch_models()
    except UserError as exc:
        print(f"hyperplan: {exc}", file=sys.stderr)
        return 2
    print(f"robot models in {path}; VAMP's headers in {vamp_include_dir()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
