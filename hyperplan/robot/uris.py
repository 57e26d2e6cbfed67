"""Where the files a URDF names (``package://``, ``file://``, relative) are.

``package://PKG/rest`` is looked up in this order; the first existing file wins:

1. the robot YAML's ``packages:`` map (``PKG: folder``, relative to the YAML);
2. every root of ``ROS_PACKAGE_PATH`` (searched below, as ``rospack`` does)
   and every prefix of ``AMENT_PREFIX_PATH`` (``PREFIX/share/PKG``), where a
   package is a folder holding a ``package.xml`` whose ``<name>`` is PKG;
3. the URDF's folder and each folder above it: ``D/PKG/rest``, or ``D/rest``
   when D itself is package PKG (its ``package.xml`` or its folder name
   says so); finally ``rest`` beside the URDF, which is how the benchmark's
   models name their meshes (``package://meshes/...``).

``file:///abs/path`` is that path; ``file://rel`` and a plain relative name
are relative to the URDF's folder. A URI that resolves nowhere is an error
listing every place tried.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path
from typing import Mapping

from ..errors import UserError

#: Folders ``rospack`` does not descend into.
_SKIP_DIRS = {".git", ".svn", "build", "devel", "install", "log", "__pycache__", "node_modules"}
#: Bound on how deep a ROS_PACKAGE_PATH root is searched (a root is usually a workspace's src/).
_MAX_DEPTH = 6


def package_name(folder: Path) -> str | None:
    """The ``<name>`` of ``folder/package.xml``, or None when there is none (or it is unreadable)."""
    try:
        root = ET.parse(folder / "package.xml").getroot()
    except (OSError, ET.ParseError):
        return None
    name = root.findtext("name")
    return name.strip() if name else None


@lru_cache(maxsize=64)
def _packages_below(root: str) -> dict[str, str]:
    """Package name -> folder for the packages under one ROS_PACKAGE_PATH root (not below a package)."""
    found: dict[str, str] = {}
    stack = [(Path(root), 0)]
    while stack:
        folder, depth = stack.pop()
        name = package_name(folder)
        if name is not None:
            found.setdefault(name, str(folder))
            continue
        if depth >= _MAX_DEPTH or (folder / "CATKIN_IGNORE").exists() or (folder / "COLCON_IGNORE").exists():
            continue
        try:
            children = sorted(p for p in folder.iterdir() if p.is_dir() and p.name not in _SKIP_DIRS)
        except OSError:
            continue
        stack.extend((c, depth + 1) for c in reversed(children))
    return found


def _env_roots(var: str) -> list[Path]:
    return [Path(p) for p in os.environ.get(var, "").split(os.pathsep) if p]


class MeshResolver:
    """Resolves the file names of one URDF (see the module docstring for the order).

    ``packages`` maps package names to folders (already absolute, or relative
    to the current directory). Environment variables are read when a URI is
    resolved, not when the resolver is made.
    """

    def __init__(self, urdf_dir: Path, packages: Mapping[str, Path] | None = None):
        self.urdf_dir = Path(urdf_dir)
        self.packages = {k: Path(v) for k, v in (packages or {}).items()}

    def candidates(self, uri: str) -> list[tuple[str, Path]]:
        """(where, path) pairs in lookup order: where says which rule proposed the path."""
        if uri.startswith("file://"):
            p = Path(uri[len("file://"):])
            return [("file://", p if p.is_absolute() else self.urdf_dir / p)]
        if not uri.startswith("package://"):
            p = Path(uri)
            return [("relative to the URDF", p if p.is_absolute() else self.urdf_dir / p)]
        pkg, _, rest = uri[len("package://"):].partition("/")
        out: list[tuple[str, Path]] = []
        if pkg in self.packages:
            out.append(("robot YAML packages", self.packages[pkg] / rest))
        for root in _env_roots("ROS_PACKAGE_PATH"):
            folder = _packages_below(str(root)).get(pkg)
            out.append((f"ROS_PACKAGE_PATH {root}",
                        Path(folder) / rest if folder else root / f"(no package.xml named {pkg})"))
        for prefix in _env_roots("AMENT_PREFIX_PATH"):
            share = prefix / "share" / pkg
            out.append((f"AMENT_PREFIX_PATH {prefix}",
                        share / rest if package_name(share) == pkg else share / "(no package.xml)"))
        for folder in (self.urdf_dir, *self.urdf_dir.parents):
            if folder.name == pkg or package_name(folder) == pkg:
                out.append(("above the URDF", folder / rest))
            out.append(("above the URDF", folder / pkg / rest))
        out.append(("beside the URDF", self.urdf_dir / rest))
        return out

    def environment_package(self, uri: str) -> tuple[str, Path] | None:
        """(package, its folder) when ``uri`` resolves through ROS_PACKAGE_PATH or AMENT_PREFIX_PATH
        (what a machine without that environment must be told in a ``packages:`` map), else None."""
        if not uri.startswith("package://"):
            return None
        pkg, _, rest = uri[len("package://"):].partition("/")
        for where, path in self.candidates(uri):
            if path.is_file():
                if not where.startswith(("ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH")):
                    return None
                root = path
                for _ in Path(rest).parts:
                    root = root.parent
                return pkg, root
        return None

    def resolve(self, uri: str, *, what: str = "mesh", file: str | None = None) -> Path:
        """The existing file ``uri`` names; a UserError listing the places tried if there is none."""
        tried = self.candidates(uri)
        for _, path in tried:
            if path.is_file():
                return path
        places = "; ".join(f"{where}: {path}" for where, path in _dedupe(tried))
        raise UserError(f"{what} {uri} not found; tried {places}", file=file)

    def __call__(self, uri: str) -> str:
        """A best guess that never raises (for libraries that only want a name to record)."""
        tried = self.candidates(uri)
        for _, path in tried:
            if path.is_file():
                return str(path)
        return str(tried[0][1])


def _dedupe(pairs: list[tuple[str, Path]]) -> list[tuple[str, Path]]:
    seen, out = set(), []
    for where, path in pairs:
        if path not in seen:
            seen.add(path)
            out.append((where, path))
    return out
