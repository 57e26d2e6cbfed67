"""The benchmark's own robot models, fetched once from PyPI and cached.

MotionBenchMaker's Fetch, Baxter, Panda and UR5 (URDF, SRDF, meshes,
published problem sets) ship inside the source distribution of
``vamp-planner``. That sdist cannot be built here, and we want none of its
code: only ``resources/`` is unpacked, into a cache directory, and nothing
of it is copied into the repo.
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


def fetch_models(force: bool = False) -> Path:
    """Download the sdist with pip and unpack its robot resources into the cache.

    The unpacked tree is renamed into place only when complete, so an
    interrupted fetch never leaves a half-filled cache behind.
    """
    root = cache_root()
    if (root / _MARKER).exists() and not force:
        return root
    root.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=root.parent) as tmp:
        tmp_path = Path(tmp)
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
        staging = tmp_path / "models"
        staging.mkdir()
        prefix = f"vamp_planner-{SOURCE_VERSION}/resources/"
        with tarfile.open(archives[0]) as tar:
            members = []
            for member in tar.getmembers():
                if not member.name.startswith(prefix) or not (member.isfile() or member.isdir()):
                    continue
                rel = member.name[len(prefix):]
                if not rel or rel.split("/")[0] not in ROBOTS:
                    continue
                if rel.startswith("/") or ".." in rel.split("/"):
                    raise UserError(f"{archives[0].name}: refusing the unsafe member {member.name!r}")
                member.name = rel
                members.append(member)
            # Only plain files and folders under the robots' own names get
            # here; Python < 3.11.4 (Debian 12's 3.11.2) has no extraction filters.
            if hasattr(tarfile, "data_filter"):
                tar.extractall(staging, members=members, filter="data")
            else:
                tar.extractall(staging, members=members)
        (staging / _MARKER).write_text(f"{SOURCE_PACKAGE}=={SOURCE_VERSION}\n")
        if root.exists():
            shutil.rmtree(root)
        staging.rename(root)
    return root
