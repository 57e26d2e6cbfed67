"""package:// and file:// mesh URIs, resolved in the documented order, on a URDF written here."""

from pathlib import Path

import numpy as np
import pytest

from hyperplan.errors import UserError
from hyperplan.robot.description import load_robot
from hyperplan.robot.links import link_geometries

URDF = """<?xml version="1.0"?>
<robot name="tiny">
  <link name="base"/>
  <link name="arm">
    <collision><geometry><mesh filename="{uri}"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
"""

ROBOT = """name: tiny
urdf: {urdf}
joints: [j1]
other_joints: {{}}
end_effector: arm
home: [0.0]
allowed_collisions: []
"""


def write_mesh(path: Path, size: float) -> Path:
    """An OBJ cube of edge ``size`` (so a test can tell which copy was loaded)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    h = size / 2
    verts = [(x, y, z) for x in (-h, h) for y in (-h, h) for z in (-h, h)]
    faces = [(1, 2, 4), (1, 4, 3), (5, 7, 8), (5, 8, 6), (1, 5, 6), (1, 6, 2),
             (3, 4, 8), (3, 8, 7), (1, 3, 7), (1, 7, 5), (2, 6, 8), (2, 8, 4)]
    path.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in verts)
                    + "".join(f"f {a} {b} {c}\n" for a, b, c in faces))
    return path


def write_package(folder: Path, name: str, size: float) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "package.xml").write_text(f'<?xml version="1.0"?>\n<package format="3"><name>{name}</name>'
                                        f'<version>1.0.0</version></package>\n')
    write_mesh(folder / "meshes" / "arm.obj", size)
    return folder


def setup_robot(tmp_path: Path, uri: str, extra: str = "", urdf_dir: str = "robot") -> Path:
    d = tmp_path / urdf_dir
    d.mkdir(parents=True, exist_ok=True)
    (d / "tiny.urdf").write_text(URDF.format(uri=uri))
    robot = tmp_path / "tiny.yaml"
    robot.write_text(ROBOT.format(urdf=f"{urdf_dir}/tiny.urdf") + extra)
    return robot


def loaded_size(robot: Path) -> float:
    (geom,) = link_geometries(load_robot(robot))
    assert geom.shape.kind == "mesh"
    return float(np.ptp(geom.shape.vertices[:, 0]))


@pytest.fixture(autouse=True)
def no_ros_env(monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)


def test_packages_map_first(tmp_path, monkeypatch):
    write_package(tmp_path / "mine", "tiny_description", 0.1)
    write_package(tmp_path / "ws" / "src" / "other_name", "tiny_description", 0.2)
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "ws" / "src"))
    robot = setup_robot(tmp_path, "package://tiny_description/meshes/arm.obj",
                        "packages: {tiny_description: mine}\n")
    assert loaded_size(robot) == pytest.approx(0.1)


def test_ros_package_path_finds_package_by_its_xml_name(tmp_path, monkeypatch):
    # the folder's name is not the package's: only package.xml says which package it is
    write_package(tmp_path / "ws" / "src" / "group" / "tiny_desc_folder", "tiny_description", 0.2)
    write_package(tmp_path / "ws" / "src" / "decoy", "another_package", 0.5)
    monkeypatch.setenv("ROS_PACKAGE_PATH", f"{tmp_path / 'nowhere'}:{tmp_path / 'ws' / 'src'}")
    robot = setup_robot(tmp_path, "package://tiny_description/meshes/arm.obj")
    assert loaded_size(robot) == pytest.approx(0.2)


def test_ament_prefix_path(tmp_path, monkeypatch):
    write_package(tmp_path / "install" / "share" / "tiny_description", "tiny_description", 0.3)
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(tmp_path / "install"))
    robot = setup_robot(tmp_path, "package://tiny_description/meshes/arm.obj")
    assert loaded_size(robot) == pytest.approx(0.3)


def test_environment_before_urdf_folders(tmp_path, monkeypatch):
    write_package(tmp_path / "install" / "share" / "tiny_description", "tiny_description", 0.3)
    write_package(tmp_path / "tiny_description", "tiny_description", 0.4)
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(tmp_path / "install"))
    robot = setup_robot(tmp_path, "package://tiny_description/meshes/arm.obj", urdf_dir="tiny_description/urdf")
    assert loaded_size(robot) == pytest.approx(0.3)


def test_search_up_from_the_urdf(tmp_path):
    # URDF inside its package (pkg/urdf/tiny.urdf): found by walking up to the package.xml
    write_package(tmp_path / "src" / "tiny_pkg_folder", "tiny_description", 0.4)
    robot = setup_robot(tmp_path, "package://tiny_description/meshes/arm.obj", urdf_dir="src/tiny_pkg_folder/urdf")
    assert loaded_size(robot) == pytest.approx(0.4)
    # a sibling folder named like the package, further up
    write_mesh(tmp_path / "tiny_other" / "meshes" / "arm.obj", 0.6)
    robot = setup_robot(tmp_path, "package://tiny_other/meshes/arm.obj", urdf_dir="deep/er/urdf")
    assert loaded_size(robot) == pytest.approx(0.6)


def test_file_uri_and_relative(tmp_path):
    mesh = write_mesh(tmp_path / "abs" / "arm.obj", 0.7)
    assert loaded_size(setup_robot(tmp_path, f"file://{mesh}")) == pytest.approx(0.7)
    write_mesh(tmp_path / "robot" / "m" / "arm.obj", 0.8)
    assert loaded_size(setup_robot(tmp_path, "m/arm.obj")) == pytest.approx(0.8)


def test_unresolved_mesh_lists_places_tried(tmp_path, monkeypatch):
    (tmp_path / "mine").mkdir()
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "ws"))
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(tmp_path / "install"))
    robot = setup_robot(tmp_path, "package://tiny_description/meshes/arm.obj",
                        "packages: {tiny_description: mine}\n")
    with pytest.raises(UserError) as err:
        link_geometries(load_robot(robot))
    msg = str(err.value)
    assert "link arm: collision mesh package://tiny_description/meshes/arm.obj not found" in msg
    assert f"robot YAML packages: {tmp_path / 'mine' / 'meshes' / 'arm.obj'}" in msg
    assert f"ROS_PACKAGE_PATH {tmp_path / 'ws'}" in msg
    assert f"AMENT_PREFIX_PATH {tmp_path / 'install'}" in msg
    assert f"above the URDF: {tmp_path / 'robot' / 'tiny_description' / 'meshes' / 'arm.obj'}" in msg
    assert "\n" not in msg


def test_packages_field_checked(tmp_path):
    robot = setup_robot(tmp_path, "m/arm.obj", "packages: {tiny_description: missing_folder}\n")
    with pytest.raises(UserError, match=r"tiny.yaml: packages: tiny_description: folder .*missing_folder not found"):
        load_robot(robot)
    robot = setup_robot(tmp_path, "m/arm.obj", "packages: [a, b]\n")
    with pytest.raises(UserError, match=r"packages: expected a mapping package name -> folder"):
        load_robot(robot)


def test_dask_bundle_names_environment_packages(tmp_path, monkeypatch):
    """A node without this machine's ROS_PACKAGE_PATH still finds the meshes the bundle carries."""
    from hyperplan.executors.dask import make_bundle
    write_package(tmp_path / "ws" / "src" / "desc_folder", "tiny_description", 0.2)
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "ws" / "src"))
    setup_robot(tmp_path, "package://tiny_description/meshes/arm.obj")   # tiny.yaml, named by p.yaml
    (tmp_path / "scene.yaml").write_text("objects: []\n")
    problem = tmp_path / "p.yaml"
    problem.write_text("robot: tiny.yaml\nscene: scene.yaml\nstart: [0.0]\ngoal: [0.5]\n")
    bundle = make_bundle([str(problem)])
    monkeypatch.delenv("ROS_PACKAGE_PATH")
    unpacked = bundle.unpack(tmp_path / "node")
    robot_copy = unpacked / bundle.problems[0].replace("p.yaml", "tiny.yaml")
    assert loaded_size(robot_copy) == pytest.approx(0.2)
    assert load_robot(robot_copy).packages["tiny_description"].is_relative_to(unpacked)
