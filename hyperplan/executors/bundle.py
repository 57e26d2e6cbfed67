"""Bundles: every file some problems need, packed to travel to machines without a shared file system.

A bundle holds the problem files, the robot YAML, its URDF, SRDF,
allowed-collision list and the URDF's collision meshes, the scene files (with
includes, meshes and OctoMaps) and MoveIt request files, keeping their layout
relative to one common folder so every relative reference still holds. The
robot models cache (``{models}`` in a robot YAML) is shipped too: only the
collision meshes a URDF names are packed, and on unpacking ``{models}`` is
replaced by the unpacked copy. A bundle is named by the SHA-256 of its
contents. References by absolute path are not rewritten (a warning names
them): those files must exist at that path where the bundle is unpacked.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import UserError
from ..robot.description import mesh_resolver
from ..robot.models import models_dir
from ..yamlio import load_yaml

BUNDLE_FORMAT = 1
COMPLETE = ".complete"


@dataclass
class Bundle:
    """The files some problems need, keyed by their path below one common folder."""

    files: dict[str, bytes]
    problems: list[str]                      # the problems' paths inside the bundle, in order
    expand_models: list[str] = field(default_factory=list)  # files whose "{models}" is replaced
    models: str | None = None                # the models cache inside the bundle
    absolute_refs: list[str] = field(default_factory=list)
    digest: str = ""

    def __post_init__(self):
        if not self.digest:
            h = hashlib.sha256(f"hyperplan-bundle-{BUNDLE_FORMAT}\n".encode())
            for rel in sorted(self.files):
                h.update(f"{rel}\0{hashlib.sha256(self.files[rel]).hexdigest()}\n".encode())
            h.update(repr((sorted(self.expand_models), self.models)).encode())
            self.digest = h.hexdigest()

    @property
    def size(self) -> int:
        return sum(len(b) for b in self.files.values())

    def unpack(self, cache: Path) -> Path:
        """The unpacked copy under ``cache/<digest>`` (made once; safe against concurrent unpacking)."""
        dest = cache / self.digest
        if (dest / COMPLETE).exists():
            return dest
        cache.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=cache, prefix=f".{self.digest[:12]}-"))
        try:
            models = str(dest / self.models) if self.models is not None else None
            for rel, data in self.files.items():
                parts = Path(rel).parts
                if Path(rel).is_absolute() or ".." in parts or not parts:
                    raise ValueError(f"bad path in bundle: {rel!r}")
                target = tmp / rel
                target.parent.mkdir(parents=True, exist_ok=True)
                if rel in self.expand_models and models is not None:
                    data = data.decode().replace("{models}", models).encode()
                target.write_bytes(data)
            (tmp / COMPLETE).write_text(f"{len(self.files)} files\n")
            try:
                os.rename(tmp, dest)
            except OSError:
                if not (dest / COMPLETE).exists():  # not a concurrent unpack that won the race
                    raise
        finally:
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)
        return dest


def bundle_cache() -> Path:
    """Where Dask workers unpack bundles: ``$HYPERPLAN_CACHE/bundles`` or ``~/.cache/hyperplan/bundles``."""
    env = os.environ.get("HYPERPLAN_CACHE")
    base = Path(env) if env else Path.home() / ".cache" / "hyperplan"
    return base / "bundles"


def lexical(path: str | Path) -> Path:
    """An absolute path, normalised as text (what a worker will look up inside the bundle)."""
    return Path(os.path.normpath(os.path.abspath(os.fspath(path))))


class _Collector:
    """Walks problem, robot, scene and URDF files for the files they reference."""

    def __init__(self):
        self.files: dict[Path, Path] = {}      # lexical path -> path to read
        self.expand: set[Path] = set()
        self.absolute: set[str] = set()
        self.uses_models = False
        self._seen: set[tuple[str, Path]] = set()

    def _once(self, kind: str, path: Path) -> bool:
        key = (kind, path)
        if key in self._seen:
            return False
        self._seen.add(key)
        return True

    def add(self, path: Path, what: str) -> Path:
        lex = lexical(path)
        if not Path(path).is_file():
            raise UserError(f"{what} {path} not found (needed on the Dask workers)")
        self.files[lex] = Path(path)
        return lex

    def ref(self, text: str, base: Path, owner: Path, *, models_ok: bool = False) -> Path:
        """The file a reference in ``owner`` names (relative to ``base``)."""
        if "{models}" in text:
            if not models_ok:
                raise UserError(f"{owner}: {{models}} is only expanded in a robot's urdf, srdf and "
                                f"allowed_collisions")
            self.expand.add(lexical(owner))
            self.uses_models = True
            return Path(text.replace("{models}", str(models_dir()))).expanduser()
        p = Path(text).expanduser()
        if p.is_absolute():
            self.absolute.add(f"{owner}: {text}")
            return p
        return base / p

    def _yaml(self, kind: str, path: Path) -> dict | None:
        """Add a YAML file once; its mapping to follow the references of (None: seen or no mapping)."""
        if not self._once(kind, lexical(path)):
            return None
        self.add(path, f"{kind} file")
        data = load_yaml(path)
        return data if isinstance(data, dict) else None

    # -- file kinds ---------------------------------------------------------------
    def problem(self, path: Path) -> None:
        data = self._yaml("problem", path)
        if data is None:
            return
        base = path.parent
        if isinstance(data.get("robot"), str):
            self.robot(self.ref(data["robot"], base, path))
        if isinstance(data.get("scene"), str):
            self.scene(self.ref(data["scene"], base, path))
        if isinstance(data.get("request"), str):
            self.add(self.ref(data["request"], base, path), "motion plan request")

    def robot(self, path: Path) -> None:
        data = self._yaml("robot", path)
        if data is None:
            return
        base = path.parent
        if isinstance(data.get("urdf"), str):
            self.urdf(self.ref(data["urdf"], base, path, models_ok=True))
        if isinstance(data.get("srdf"), str):
            self.add(self.ref(data["srdf"], base, path, models_ok=True), "SRDF")
        allowed = data.get("allowed_collisions")
        if isinstance(allowed, str) and allowed != "srdf":
            self.add(self.ref(allowed, base, path, models_ok=True), "allowed-collisions file")

    def urdf(self, path: Path) -> None:
        if not self._once("urdf", lexical(path)):
            return
        self.add(path, "URDF")
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as exc:
            raise UserError(f"not valid XML: {exc}", file=str(path)) from None
        resolve = mesh_resolver(path.parent)
        # only collision meshes: planning never reads the visual ones
        for collision in root.iter("collision"):
            for mesh in collision.iter("mesh"):
                name = mesh.get("filename")
                if name:
                    if name.startswith("file://") or Path(name).is_absolute():
                        self.absolute.add(f"{path}: {name}")
                    self.add(Path(resolve(name)), "collision mesh")

    def scene(self, path: Path) -> None:
        data = self._yaml("scene", path)
        if data is None or "world" in data:  # a MoveIt PlanningScene: meshes are inline
            return
        base = path.parent
        if isinstance(data.get("include"), str):
            self.scene(self.ref(data["include"], base, path))
        for obj in data.get("objects") or []:
            if isinstance(obj, dict) and isinstance(obj.get("mesh"), str):
                self.add(self.ref(obj["mesh"], base, path), "scene mesh")
        if isinstance(data.get("octomap"), str):
            self.add(self.ref(data["octomap"], base, path), "OctoMap file")


def make_bundle(problems: list[str]) -> Bundle:
    """Pack the files ``problems`` need (see the module docstring)."""
    c = _Collector()
    for p in problems:
        c.problem(Path(p))
    anchors = [str(p) for p in c.files]
    models_lex = None
    if c.uses_models:
        models_lex = lexical(models_dir())
        anchors.append(str(models_lex))
    root = Path(os.path.commonpath(anchors)) if len(anchors) > 1 else Path(anchors[0]).parent

    def rel(p: Path) -> str:
        return Path(os.path.relpath(p, root)).as_posix()

    files = {rel(lex): src.read_bytes() for lex, src in c.files.items()}
    bundle = Bundle(files=files, problems=[rel(lexical(p)) for p in problems],
                    expand_models=sorted(rel(p) for p in c.expand),
                    models=rel(models_lex) if models_lex is not None else None,
                    absolute_refs=sorted(c.absolute))
    if bundle.absolute_refs:
        warnings.warn("these references are absolute paths and must exist on every Dask worker: "
                      + "; ".join(bundle.absolute_refs), stacklevel=2)
    return bundle
