"""``skinage render``: images written whole (PNG, EXR), the grid's layout, mesh files, and every bad input
as one line naming the flag, exit code 2, and no image."""

import numpy as np
import pytest
from PIL import Image

from skinage.cli import main

FAST = ["--photons", "500", "--samples", "1500", "--threads", "2", "--quiet"]

TETRAHEDRON = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"


def test_patch_writes_png_and_exr(tmp_path):
    import OpenEXR

    png, exr = tmp_path / "p.png", tmp_path / "p.exr"
    assert main(["render", "patch", *FAST, "--width", "32", "--height", "24", "--out", str(png), "--exr", str(exr)]) == 0
    image = np.asarray(Image.open(png))
    assert image.shape == (24, 32, 3) and image.std() > 0
    with OpenEXR.File(str(exr)) as f:
        rgb = f.channels()["RGB"].pixels
    assert rgb.shape == (24, 32, 3) and rgb.dtype == np.float32 and np.isfinite(rgb).all()
    assert not list(tmp_path.glob(".*partial*"))


def test_patch_with_variation(tmp_path):
    out = tmp_path / "v.png"
    assert main(["render", "patch", *FAST, "--variation", "0.4", "--variation-size", "3", "--width", "24",
                 "--height", "24", "--out", str(out)]) == 0
    assert np.asarray(Image.open(out)).shape == (24, 24, 3)


def test_grid_has_a_cell_per_type_and_age(tmp_path):
    import OpenEXR

    out, exr = tmp_path / "g.png", tmp_path / "g.exr"
    assert main(["render", "grid", "--skin-types", "I,IV", "--ages", "30,80", *FAST, "--width", "24", "--height", "20",
                 "--out", str(out), "--exr", str(exr)]) == 0
    h, w, _ = np.asarray(Image.open(out)).shape
    assert w > 2 * 24 and h > 2 * 20  # the cells and their labels
    with OpenEXR.File(str(exr)) as f:
        assert f.channels()["RGB"].pixels.shape == (h, w, 3)


def test_mesh_file_and_scale_warnings(tmp_path, capsys):
    obj = tmp_path / "t.obj"
    obj.write_text(TETRAHEDRON)
    out = tmp_path / "m.png"
    assert main(["render", "mesh", str(obj), "--scale-mm", "20", *FAST, "--width", "16", "--height", "16",
                 "--out", str(out)]) == 0
    assert out.is_file() and "warning" not in capsys.readouterr().err
    for scale in ("0.1", "5000"):  # 0.17 mm and 8.7 m across
        assert main(["render", "mesh", str(obj), "--scale-mm", scale, *FAST, "--width", "8", "--height", "8",
                     "--out", str(out)]) == 0
        assert "warning: the mesh is" in capsys.readouterr().err


@pytest.mark.parametrize("args, flag", [
    (["patch", "--width", "0"], "--width"),
    (["patch", "--width", "16385"], "--width"),
    (["patch", "--height", "tall"], "--height"),
    (["patch", "--samples", "0"], "--samples"),
    (["patch", "--samples", "-3"], "--samples"),
    (["patch", "--spp", "0"], "--spp"),
    (["patch", "--exposure", "0"], "--exposure"),
    (["patch", "--exposure", "-1"], "--exposure"),
    (["patch", "--exposure", "nan"], "--exposure"),
    (["patch", "--light", "1,2"], "--light"),
    (["patch", "--light", "0,0,0"], "--light"),
    (["patch", "--light", "@0,0,0"], "--light"),
    (["patch", "--light", "@1e300,0,0"], "--light"),
    (["patch", "--light", "nan,0,1"], "--light"),
    (["patch", "--light", "1e308,1e308,0"], "--light"),
    (["mesh", "{tmp}/flat.obj", "--scale-mm", "1"], "FILE"),
    (["patch", "--seed", "-1"], "--seed"),
    (["patch", "--width", "8", "--height", "8", "--spp", "257"], "--spp"),
    (["patch", "--threads", "0"], "--threads"),
    (["patch", "--age", "200"], "--age"),
    (["patch", "--exr", "{tmp}/x.png"], "--exr"),
    (["patch", "--variation", "0.95"], "--variation"),
    (["patch", "--variation", "-0.1"], "--variation"),
    (["mesh", "--shape", "ear", "--variation", "0.2", "--variation-size", "0"], "--variation-size"),
    (["grid", "--skin-types", "VII"], "--skin-types"),
    (["grid", "--skin-types", "III-I"], "--skin-types"),
    (["grid", "--ages", "30"], "--ages"),
    (["grid", "--width", "9000"], "--width"),
    (["mesh"], "FILE"),
    (["mesh", "--shape", "cube"], "--shape"),
    (["mesh", "--shape", "ear", "--scale-mm", "2"], "--scale-mm"),
    (["mesh", "{tmp}/garbage.obj", "--scale-mm", "1"], "FILE"),
    (["mesh", "{tmp}/points.obj", "--scale-mm", "1"], "FILE"),
    (["mesh", "{tmp}/missing.ply", "--scale-mm", "1"], "FILE"),
    (["mesh", "{tmp}/t.obj"], "--scale-mm"),
    (["mesh", "{tmp}/t.obj", "--scale-mm", "-2"], "--scale-mm"),
    (["mesh", "{tmp}/t.obj", "--scale-mm", "inf"], "--scale-mm"),
])
def test_bad_input_is_one_line_and_no_image(tmp_path, capsys, args, flag):
    (tmp_path / "garbage.obj").write_bytes(b"\x00\x01 not a mesh \xff" * 10)
    (tmp_path / "points.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n")
    (tmp_path / "flat.obj").write_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")  # one face of zero area
    (tmp_path / "t.obj").write_text(TETRAHEDRON)
    out = tmp_path / "out.png"
    argv = ["render", *[a.format(tmp=tmp_path) for a in args], "--photons", "500", "--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {flag}"), err
    assert not out.exists() and not list(tmp_path.glob(".*partial*"))


@pytest.mark.parametrize("args, flag", [
    (["patch", "--photons", "500"], "--photons='500'"),
    (["grid", "--photons", "500"], "--photons='500'"),
    (["patch", "--variation", "0.3"], "--variation='0.3'"),
    (["mesh", "--shape", "ear", "--variation", "0.3"], "--variation='0.3'"),
    (["patch", "--layers", "3"], "--layers='3'"),
    (["patch", "--set", "thickness_hd_mm=3"], "--set='thickness_hd_mm=3'"),
    (["patch", "--melanin-fraction", "0.1"], "--melanin-fraction='0.1'"),
    (["patch", "--variation-size", "2"], "--variation-size='2'"),
    (["patch", "--age", "40"], "DB="),  # no database there
    (["grid", "--ages", "30,80"], "DB="),
])
def test_from_refuses_the_run_flags_by_name(tmp_path, capsys, args, flag):
    """With --from the profile is read, not run: the flags of a run are refused before anything is read."""
    out = tmp_path / "out.png"
    argv = ["render", *args, "--from", str(tmp_path / "missing.zarr"), "--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {flag}"), err
    assert not out.exists()


def test_out_must_be_a_png(tmp_path, capsys):
    assert main(["render", "patch", "--out", str(tmp_path / "x.jpg")]) == 2
    assert capsys.readouterr().err.startswith("error: --out")
