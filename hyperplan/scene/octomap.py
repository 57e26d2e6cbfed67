"""The octomap representation of a scene: its obstacles voxelized into an OctoMap.

The octomap holds exactly the cells of side ``resolution`` that overlap an
obstacle: it covers every obstacle (a state in collision with the mesh scene
is in collision with the octomap) and inflates it by less than one cell. A
scene's own ``octomap: file.bt`` is added. How it is built is in
``docs/octomap.md``. API::

    scene_octree(scene, resolution)        -> fcl.OcTree (what CollisionChecker takes)
    scene_octree_bytes(scene, resolution)  -> bytes of a .bt file (the native engine's input)
    write_bt(scene, resolution, path)      -> writes that .bt file
    occupied_cells(scene, resolution)      -> (N, 3) int array of cell keys
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import UserError
from ..planning.job import DEFAULT_OCTOMAP_RESOLUTION

#: a cell only touching a shape (overlap below this fraction of a cell) is not occupied
_TOUCH = 1e-6
#: cells tested against one shape at a time (memory bound for the vectorized tests)
_CHUNK = 200_000
#: the finest resolution we accept (OctoMap keys are 16 bit: 2^16 cells per axis)
MIN_RESOLUTION = 1e-3
BT_HEADER = b"# Octomap OcTree binary file"


def _require_octomap():
    try:
        import octomap
    except ImportError:
        raise UserError("representation octomap needs the octomap-python package "
                        "(pip install octomap-python==1.10.0.0)") from None
    return octomap


def _check_resolution(resolution: float) -> float:
    r = float(resolution)
    if not (r >= MIN_RESOLUTION) or not np.isfinite(r):
        raise UserError(f"octomap_resolution: expected at least {MIN_RESOLUTION} m, got {resolution!r}")
    return r


# ----------------------------------------------------------------------------- exact cell tests
def _box_overlaps(keys: np.ndarray, r: float, pose: np.ndarray, half: np.ndarray,
                  touch: float = _TOUCH, centres: np.ndarray | None = None) -> np.ndarray:
    """Which cells overlap the oriented box (``pose``: 4x4, ``half``: half extents) by more
    than ``touch`` cells; separating-axis test. ``centres`` (one per key) overrides the
    box centre of ``pose`` for each key (many equal boxes at once)."""
    out = np.zeros(len(keys), dtype=bool)
    rot = pose[:3, :3]
    box_axes = [rot[:, i] for i in range(3)]
    world = [np.eye(3)[i] for i in range(3)]
    axes = world + box_axes
    for w in world:
        for b in box_axes:
            c = np.cross(w, b)
            if np.linalg.norm(c) > 1e-9:
                axes.append(c / np.linalg.norm(c))
    h = r / 2
    for s in range(0, len(keys), _CHUNK):
        cells = (keys[s:s + _CHUNK] + 0.5) * r
        box_c = pose[:3, 3][None, :] if centres is None else centres[s:s + _CHUNK]
        t = box_c - cells
        sep = np.zeros(len(cells), dtype=bool)
        for ax in axes:
            reach = h * np.abs(ax).sum() + sum(half[i] * abs(float(box_axes[i] @ ax)) for i in range(3))
            sep |= np.abs(t @ ax) > reach - touch * r
        out[s:s + _CHUNK] = ~sep
    return out


def _sphere_overlaps(keys: np.ndarray, r: float, centre: np.ndarray, radius: float) -> np.ndarray:
    lo = keys * r
    nearest = np.clip(centre[None, :], lo, lo + r)
    return np.einsum("ij,ij->i", nearest - centre, nearest - centre) < (radius - _TOUCH * r) ** 2


def _fcl_overlaps(keys: np.ndarray, r: float, shape, pose: np.ndarray) -> np.ndarray:
    import fcl
    obj = fcl.CollisionObject(shape.to_fcl(), fcl.Transform(np.ascontiguousarray(pose[:3, :3]),
                                                             np.ascontiguousarray(pose[:3, 3])))
    # a cube a hair smaller than the cell, so that mere touching does not count
    cell = fcl.CollisionObject(fcl.Box(*([r * (1 - 2 * _TOUCH)] * 3)), fcl.Transform())
    req = fcl.CollisionRequest()
    out = np.zeros(len(keys), dtype=bool)
    for n, k in enumerate(keys):
        cell.setTranslation((k + 0.5) * r)
        out[n] = fcl.collide(cell, obj, req, fcl.CollisionResult()) > 0
    return out


def _overlaps(keys: np.ndarray, r: float, shape, pose: np.ndarray) -> np.ndarray:
    if len(keys) == 0:
        return np.zeros(0, dtype=bool)
    if shape.kind == "box":
        return _box_overlaps(keys, r, pose, np.asarray(shape.size, dtype=float) / 2)
    if shape.kind == "sphere":
        return _sphere_overlaps(keys, r, pose[:3, 3], float(shape.size[0]))
    return _fcl_overlaps(keys, r, shape, pose)


# ----------------------------------------------------------------------------- voxelization
_NEIGHBOURS = np.stack(np.meshgrid(*[np.arange(-1, 2)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)


_BIAS = 1 << 20   # keys are packed into one int64, 21 bits per axis


def _pack(keys: np.ndarray) -> np.ndarray:
    k = keys.reshape(-1, 3).astype(np.int64) + _BIAS
    return (k[:, 0] << 42) | (k[:, 1] << 21) | k[:, 2]


def _unpack(packed: np.ndarray) -> np.ndarray:
    mask = (1 << 21) - 1
    return np.stack([(packed >> 42) & mask, (packed >> 21) & mask, packed & mask], axis=1) - _BIAS


def _unique(keys: np.ndarray) -> np.ndarray:
    return _unpack(np.unique(_pack(keys))) if len(keys) else keys.reshape(0, 3).astype(np.int64)


def _setdiff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    if not len(a) or not len(b):
        return a
    return a[~np.isin(_pack(a), _pack(b))]


def obstacle_cells(shape, pose: np.ndarray, resolution: float) -> np.ndarray:
    """The keys of the cells that overlap one obstacle (``pose``: 4x4 in the output frame)."""
    from trimesh.voxel import creation
    r = _check_resolution(resolution)
    mesh = shape.to_trimesh()
    mesh.apply_transform(pose)
    # trimesh puts voxel centres at multiples of the pitch; shift by half a cell
    # so that its voxel k is our cell k, the cube [k r, (k+1) r)
    mesh.apply_translation([-r / 2] * 3)
    longest = float(np.max(mesh.extents)) if len(mesh.vertices) else 0.0
    iters = int(np.ceil(np.log2(max(longest * np.sqrt(3) / (r / 2), 2.0)))) + 2
    grid = creation.voxelize_subdivide(mesh, pitch=r, max_iter=max(iters, 10))
    surface = _unique(np.round(grid.points / r).astype(np.int64))
    filled = _unique(np.round(grid.copy().fill().points / r).astype(np.int64))
    interior = _setdiff(filled, surface)
    # decide the boundary exactly: trimesh's surface voxels and their neighbours
    candidates = _unique((surface[:, None, :] + _NEIGHBOURS[None, :, :]).reshape(-1, 3))
    candidates = _setdiff(candidates, interior)
    boundary = candidates[_overlaps(candidates, r, shape, pose)]
    return _unique(np.concatenate([interior, boundary])) if len(interior) else boundary


def _bt_leaves(path: Path) -> tuple[list[tuple[np.ndarray, float]], float]:
    """Occupied leaves (centre, size) of a .bt file, and its resolution."""
    octomap = _require_octomap()
    data = Path(path).read_bytes()
    if not data.startswith(BT_HEADER):
        raise UserError("not an OctoMap binary (.bt) file (expected the header "
                        f"{BT_HEADER.decode()!r})", file=str(path))
    tree = octomap.OcTree(0.1)
    if not tree.readBinary(str(path).encode()):
        raise UserError("could not read the OctoMap binary file", file=str(path))
    leaves = []
    for it in tree.begin_leafs():
        if tree.isNodeOccupied(it):
            leaves.append((np.asarray(it.getCoordinate(), dtype=float), float(it.getSize())))
    return leaves, float(tree.getResolution())


def bt_cells(path: str | Path, offset: np.ndarray, resolution: float) -> np.ndarray:
    """The cells (at ``resolution``, after moving by ``offset``) overlapping a .bt file's occupied leaves."""
    r = _check_resolution(resolution)
    leaves, _ = _bt_leaves(Path(path))
    if not leaves:
        return np.zeros((0, 3), dtype=np.int64)
    out = []
    rot = offset[:3, :3]
    by_size: dict[float, list[np.ndarray]] = {}
    for centre, size in leaves:
        by_size.setdefault(round(size, 12), []).append(centre)
    for size, centres in by_size.items():
        centres = np.asarray(centres) @ rot.T + offset[:3, 3]
        half = np.full(3, size / 2)
        # the leaf cubes' AABB half extents after rotation
        reach = np.abs(rot) @ half
        lo = np.floor((centres - reach) / r).astype(np.int64)
        n = int((np.floor((centres + reach) / r).astype(np.int64) - lo).max()) + 1
        local = np.stack(np.meshgrid(*[np.arange(n)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
        pose = np.eye(4)
        pose[:3, :3] = rot
        step = max(1, _CHUNK // len(local))
        for i in range(0, len(centres), step):
            keys = (lo[i:i + step, None, :] + local[None, :, :]).reshape(-1, 3)
            per_key = np.repeat(centres[i:i + step], len(local), axis=0)
            # OctoMap stores coordinates as float32: ignore overlaps below 1/1000 cell
            out.append(keys[_box_overlaps(keys, r, pose, half, touch=1e-3, centres=per_key)])
    return _unique(np.concatenate(out))


def occupied_cells(scene, resolution: float) -> np.ndarray:
    """Every cell of the scene's octomap (obstacles and the scene's .bt), as unique keys."""
    r = _check_resolution(resolution)
    parts = [obstacle_cells(o.shape, o.pose, r) for o in scene.obstacles]
    if getattr(scene, "octomap", None):
        parts.append(bt_cells(scene.octomap, np.asarray(scene.base_offset, dtype=float), r))
    parts = [p for p in parts if len(p)]
    return _unique(np.concatenate(parts)) if parts else np.zeros((0, 3), dtype=np.int64)


# ----------------------------------------------------------------------------- trees
def build_octree(cells: np.ndarray, resolution: float):
    """An ``octomap.OcTree`` with exactly ``cells`` occupied (max likelihood, pruned on write)."""
    octomap = _require_octomap()
    r = _check_resolution(resolution)
    tree = octomap.OcTree(r)
    if len(cells):
        if np.abs(cells).max() >= 2 ** 15 - 1:
            raise UserError(f"octomap_resolution {r}: the scene spans more than 2^16 cells per axis")
        tree.updateNodes(np.ascontiguousarray((cells + 0.5) * r, dtype=float), True, lazy_eval=True)
        tree.updateInnerOccupancy()
        tree.toMaxLikelihood()
    return tree


def scene_octree_bytes(scene, resolution: float) -> bytes:
    """The scene's octomap as the bytes of an OctoMap ``.bt`` file (header included)."""
    tree = build_octree(occupied_cells(scene, resolution), resolution)
    data = tree.writeBinary()
    if not isinstance(data, (bytes, bytearray)) or not data.startswith(BT_HEADER):
        raise RuntimeError("octomap-python returned no binary data")
    return bytes(data)


def bt_payload(data: bytes) -> bytes:
    """The tree data of a .bt file's bytes, without its text header (what ``fcl.OcTree`` reads)."""
    if not data.startswith(BT_HEADER):
        return data
    end = data.find(b"\ndata\n")
    if end < 0:
        raise ValueError("OctoMap binary data without a 'data' line")
    return data[end + len(b"\ndata\n"):]


def fcl_octree(data: bytes, resolution: float):
    """python-fcl's ``OcTree`` from .bt bytes (it takes the data as a list of signed chars)."""
    import fcl
    payload = bt_payload(bytes(data))
    return fcl.OcTree(float(resolution), np.frombuffer(payload, dtype=np.int8).tolist())


def scene_octree(scene, resolution: float = DEFAULT_OCTOMAP_RESOLUTION):
    """The scene's octomap as an FCL ``OcTree`` in the robot base frame (see the module doc)."""
    r = _check_resolution(resolution)
    return fcl_octree(scene_octree_bytes(scene, r), r)


def write_bt(scene, resolution: float, path: str | Path) -> Path:
    """Write the scene's octomap as an OctoMap binary file (readable by octovis, MoveIt, ...)."""
    path = Path(path)
    path.write_bytes(scene_octree_bytes(scene, resolution))
    return path
