"""hyperplan show: an offscreen PNG of a problem."""

import pytest

pytest.importorskip("matplotlib")

from hyperplan.cli import main  # noqa: E402

PNG = b"\x89PNG\r\n\x1a\n"


def test_show_writes_a_png(root, tmp_path):
    out = tmp_path / "view.png"
    assert main(["show", str(root / "scenes" / "problems" / "fetch_box.yaml"), "--output", str(out),
                 "--width", "320", "--height", "240", "--highlight", "Can1"]) == 0
    data = out.read_bytes()
    assert data.startswith(PNG) and len(data) > 5000
    import struct
    assert struct.unpack(">II", data[16:24]) == (320, 240)


def test_show_errors(root, tmp_path, capsys):
    problem = str(root / "scenes" / "problems" / "fetch_box.yaml")
    assert main(["show", problem, "--output", str(tmp_path / "view.jpg")]) == 2
    assert "expected a .png" in capsys.readouterr().err
    assert main(["show", problem, "--output", str(tmp_path / "v.png"), "--highlight", "Nope"]) == 2
    assert "no object 'Nope'" in capsys.readouterr().err
