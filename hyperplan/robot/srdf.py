"""An SRDF's planning groups and disabled collision pairs, as MoveIt writes them.

A MoveIt group may list ``<joint>``s, ``<chain base_link tip_link>``s and
other ``<group>``s (in any mix). Its moving joints, in document order, are
what a robot file without ``joints:`` plans: fixed joints (MoveIt's
``world_joint``, a flange) are skipped, and a joint reached twice (listed and
inside a chain, or in two subgroups) is kept once; both are told as notes,
not errors, since MoveIt accepts such groups.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import UserError

MOVING = ("revolute", "continuous", "prismatic")


@dataclass
class SRDF:
    #: group name -> its elements in order: ("joint", name), ("chain", (base, tip)), ("group", name), ("link", name)
    groups: dict[str, list[tuple[str, object]]] = field(default_factory=dict)
    disabled: set[frozenset[str]] = field(default_factory=set)
    path: Path | None = None


def read_srdf(path: Path) -> SRDF:
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UserError(f"not valid XML: {exc}", file=str(path)) from None
    except FileNotFoundError:
        raise UserError("file not found", file=str(path)) from None
    out = SRDF(path=path)
    for g in root.findall("group"):
        items: list[tuple[str, object]] = []
        for el in g:
            if el.tag == "chain":
                items.append(("chain", (el.get("base_link"), el.get("tip_link"))))
            elif el.tag in ("joint", "group", "link"):
                items.append((el.tag, el.get("name")))
        out.groups[g.get("name")] = items
    out.disabled = {frozenset((d.get("link1"), d.get("link2"))) for d in root.findall("disable_collisions")}
    return out


def _chain(base: str, tip: str, parent_joint: dict[str, tuple[str, str]], group: str) -> list[str]:
    """The joints from ``base`` down to ``tip``, base first (``parent_joint``: link -> (joint, parent link))."""
    joints, link = [], tip
    while link != base:
        if link not in parent_joint:
            raise UserError(f"group {group!r}: chain {base} -> {tip}: {tip!r} is not below {base!r} in the URDF")
        joint, link = parent_joint[link]
        joints.append(joint)
    return joints[::-1]


def group_joints(srdf: SRDF, group: str, joint_types: dict[str, str],
                 parent_joint: dict[str, tuple[str, str]], urdf_name: str) -> tuple[list[str], list[str]]:
    """(moving joints of ``group`` in order, notes). Errors name the group and the joint."""
    reached: list[tuple[str, str]] = []   # (joint, the group that named it)

    def walk(name: str, seen: tuple[str, ...]) -> None:
        if name in seen:
            raise UserError(f"group {name!r} contains itself (through {' -> '.join(seen)})")
        if name not in srdf.groups:
            raise UserError(f"group {seen[-1]!r} names a subgroup {name!r} that the SRDF does not define")
        for kind, value in srdf.groups[name]:
            if kind == "joint":
                reached.append((value, name))
            elif kind == "chain":
                reached.extend((j, name) for j in _chain(value[0], value[1], parent_joint, name))
            elif kind == "group":
                walk(value, seen + (name,))

    walk(group, ())
    joints, notes, fixed, twice = [], [], [], []
    for joint, owner in reached:
        kind = joint_types.get(joint)
        if kind is None:
            raise UserError(f"group {owner!r}: joint {joint!r} is not a joint of {urdf_name}")
        if kind == "fixed":
            fixed.append(joint)
            continue
        if kind not in MOVING:
            raise UserError(f"group {owner!r}: joint {joint!r} is a {kind} joint; only revolute, continuous "
                            "and prismatic joints can be planned: list the planned joints under joints:")
        if joint in joints:
            twice.append(joint)
            continue
        joints.append(joint)
    if fixed:
        notes.append(f"group {group!r}: skipped fixed joint(s) {', '.join(dict.fromkeys(fixed))} (they do not move)")
    if twice:
        notes.append(f"group {group!r}: joint(s) {', '.join(dict.fromkeys(twice))} listed more than once; "
                     "planned once, at the first place")
    if not joints:
        raise UserError(f"group {group!r} has no moving joint (it lists only links or fixed joints): "
                        "list the planned joints under joints:")
    return joints, notes
