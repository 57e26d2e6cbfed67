"""A small robot of our own, written into a folder: no model cache, no ROS, nothing downloaded.

Four revolute joints on a fixed base, the last link a mesh found through a
``package://`` URI, a MoveIt-style SRDF group that lists the fixed
``world_joint`` and one joint twice, and (unless ``disabled``) no
``disable_collisions``: adjacent links overlap by a centimetre at home, as
real arm meshes do at their joints.
"""

from __future__ import annotations

from pathlib import Path

URDF = """<?xml version="1.0"?>
<robot name="small_arm">
  <link name="world"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base_link"/></joint>
  <link name="base_link">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="2.0"/>
  </joint>
  <link name="link1">
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.05" length="0.32"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="2.0"/>
  </joint>
  <link name="link2">
    <collision><origin xyz="0 0 0.14"/><geometry><box size="0.06 0.06 0.3"/></geometry></collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/><origin xyz="0 0 0.28"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2.0"/>
  </joint>
  <link name="link3">
    <collision><geometry><mesh filename="package://small_arm_meshes/meshes/link3.stl"/></geometry></collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="3.0"/>
  </joint>
  <link name="link4">
    <collision><origin xyz="0 0 0.04"/><geometry><box size="0.08 0.04 0.08"/></geometry></collision>
  </link>
  <joint name="tool_joint" type="fixed"><parent link="link4"/><child link="tool"/><origin xyz="0 0 0.1"/></joint>
  <link name="tool"/>
</robot>
"""

GROUP = """  <group name="arm">
    <joint name="world_joint"/>
    <joint name="joint1"/>
    <joint name="joint2"/>
    <joint name="joint3"/>
    <joint name="joint2"/>
    <joint name="joint4"/>
    <joint name="tool_joint"/>
  </group>
"""

ADJACENT = [("base_link", "link1"), ("link1", "link2"), ("link2", "link3"), ("link3", "link4")]

ROBOT = """name: small_arm
urdf: urdf/small_arm.urdf
srdf: urdf/small_arm.srdf
group: arm
other_joints: {}
end_effector: tool
home: [0.0, 0.0, 0.0, 0.0]
"""


def write_small_arm(folder: Path, *, disabled: bool = False, robot_extra: str = "") -> Path:
    """Write the robot into ``folder`` (URDF, SRDF, a mesh package); returns the robot YAML's path."""
    import trimesh

    folder = Path(folder)
    (folder / "urdf").mkdir(parents=True, exist_ok=True)
    (folder / "urdf" / "small_arm.urdf").write_text(URDF)
    pairs = "".join(f'  <disable_collisions link1="{a}" link2="{b}" reason="Adjacent"/>\n'
                    for a, b in ADJACENT) if disabled else ""
    (folder / "urdf" / "small_arm.srdf").write_text(f'<?xml version="1.0"?>\n<robot name="small_arm">\n'
                                                    f"{GROUP}{pairs}</robot>\n")
    pkg = folder / "small_arm_meshes"
    (pkg / "meshes").mkdir(parents=True, exist_ok=True)
    (pkg / "package.xml").write_text("<package><name>small_arm_meshes</name></package>\n")
    box = trimesh.creation.box(extents=(0.05, 0.05, 0.22))
    box.apply_translation((0, 0, 0.1))
    box.export(pkg / "meshes" / "link3.stl")
    robot = folder / "small_arm.yaml"
    robot.write_text(ROBOT + "packages: {small_arm_meshes: small_arm_meshes}\n" + robot_extra)
    return robot
