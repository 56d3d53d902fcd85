"""metavol.animate and metavol animate --positions: the scene's own animation and particle sequences."""
import csv
import json

import numpy as np
import pytest

import metavol
from conftest import cli, data


def params_table(path, frames, balls):
    radii, densities = np.zeros((frames, balls)), np.zeros((frames, balls))
    for row in csv.DictReader(open(path)):
        f, i = int(row["frame"]), int(row["ball"])
        radii[f, i], densities[f, i] = float(row["radius"]), float(row["density"])
    return radii, densities


def compare_with_cli(run, tmp_path, *args):
    out, _ = cli("animate", *args, "--params", tmp_path / "p.csv", "--json", "--quiet")
    j = json.loads(out)
    radii, densities = params_table(tmp_path / "p.csv", j["frames"], run.radii.shape[1])
    assert np.array_equal(run.radii, radii) and np.array_equal(run.densities, densities)
    assert (run.volumes[0], run.volumes[-1]) == (j["volume_first"], j["volume_last"])
    assert (run.drift_last, run.drift_max, run.leaf_edge) == (j["drift_last"], j["drift_max"], j["leaf_edge"])
    return j


def test_the_scenes_own_animation_is_the_command_lines(tmp_path, has_cli):
    path = data("fig3-animation.json")
    run = metavol.animate(metavol.Scene.load(path), frames=8)
    assert run.radii.shape == (8, 5) and run.densities.shape == (8, 5) and run.volumes.shape == (8,)
    assert len(run.sets) == 8 and all(s.dtype == np.int64 for s in run.sets[0])
    compare_with_cli(run, tmp_path, path, "--frames", 8)


def drag(scene, frames, ball, to):
    """Ball `ball` dragged in a straight line to `to` over the frames; the others stay."""
    p = np.repeat(scene.centers[None, :, :], frames, axis=0)
    t = np.linspace(0, 1, frames)[:, None]
    p[:, ball, :] = (1 - t) * scene.centers[ball] + t * np.asarray(to)
    return p


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_positions_are_the_command_lines_positions_file(tmp_path, has_cli, dtype):
    path = data("fig3-five-balls.json")
    s = metavol.Scene.load(path)
    p = drag(s, 6, 3, [4.0, 2.0, 0.0]).astype(dtype)
    np.save(tmp_path / "p.npy", p)
    run = metavol.animate(s, positions=p, mode="local", tolerance=1e-4)
    j = compare_with_cli(run, tmp_path, path, "--positions", tmp_path / "p.npy", "--mode", "local")
    assert j["frames"] == 6 and j["mode"] == "local"
    assert abs(run.drift_max) <= 1e-4


def test_preservation_keeps_what_mode_none_loses():
    s = metavol.Scene.load(data("fig3-five-balls.json"))
    p = drag(s, 5, 3, [6.0, 3.0, 0.0])
    kept, lost = metavol.animate(s, positions=p), metavol.animate(s, positions=p, mode="none")
    assert kept.drift_max <= 1e-4 < lost.drift_max
    assert np.array_equal(lost.radii, np.repeat(s.radii[None], 5, axis=0))


def test_a_scene_may_carry_its_positions(tmp_path):
    s0 = metavol.Scene.load(data("fig3-five-balls.json"))
    p = drag(s0, 4, 3, [4.0, 2.0, 0.0])
    s = metavol.Scene(centers=s0.centers, radii=s0.radii, densities=s0.densities, positions=p)
    assert s.frames == 4 and np.array_equal(s.positions, p) and not s.positions.flags.writeable
    assert np.array_equal(s.centers_at(3), p[3])
    assert np.array_equal(metavol.animate(s).radii, metavol.animate(s0, positions=p).radii)
    with pytest.raises(ValueError, match="array in memory"):
        s.to_json()
    s.save(str(tmp_path / "carried.json"))
    assert np.array_equal(np.load(tmp_path / "carried.positions.npy"), p)
    assert np.array_equal(metavol.Scene.load(str(tmp_path / "carried.json")).positions, p)


def test_positions_are_read_in_place():
    s = metavol.Scene.load(data("fig3-five-balls.json"))
    p = drag(s, 3, 0, [1.0, 0, 0])
    carried = metavol.Scene(centers=s.centers, radii=s.radii, densities=s.densities, positions=p)
    assert np.shares_memory(carried.positions, p)
    single = p.astype(np.float32)
    assert np.shares_memory(metavol.Scene(centers=s.centers, radii=1.0, densities=1.0, positions=single).positions,
                            single)


def test_a_scene_file_names_its_positions_file(tmp_path, has_cli):
    s0 = metavol.Scene.load(data("fig3-five-balls.json"))
    np.save(tmp_path / "p.npy", drag(s0, 4, 3, [4.0, 2.0, 0.0]))
    doc = json.loads(s0.to_json())
    doc["animation"] = {"positions": "p.npy"}
    (tmp_path / "s.json").write_text(json.dumps(doc))
    s = metavol.Scene.load(str(tmp_path / "s.json"))
    assert s.frames == 4
    assert cli("animate", tmp_path / "s.json", "--json", "--quiet")[0]
    again = metavol.Scene.load(str(tmp_path / "s.json"))
    assert np.array_equal(again.positions, s.positions)


def test_bad_positions_raise_value_error():
    s = metavol.Scene.load(data("fig3-five-balls.json"))
    with pytest.raises(ValueError, match=r"positions: must have shape \(frames, N, 3\), got \(4, 5\)"):
        metavol.animate(s, positions=np.zeros((4, 5)))
    with pytest.raises(ValueError, match=r"positions: holds 4 balls per frame .* the scene has 5"):
        metavol.animate(s, positions=np.zeros((3, 4, 3)))
    p = drag(s, 3, 0, [1.0, 0, 0])
    p[2, 1, 0] = np.nan
    with pytest.raises(ValueError, match=r"positions\[2, 1, 0\]: must be finite"):
        metavol.animate(s, positions=p)
    with pytest.raises(ValueError, match='mode: must be none, global or local, got "all"'):
        metavol.animate(s, mode="all")


def npy(header, payload=b""):
    text = header.encode()
    pad = 64 - (10 + len(text) + 1) % 64
    text += b" " * pad + b"\n"
    return b"\x93NUMPY\x01\x00" + len(text).to_bytes(2, "little") + text + payload


@pytest.mark.parametrize("content, reason", [
    (b"not a numpy file at all", "not a NumPy .npy file"),
    (npy("{'descr': '<i8', 'fortran_order': False, 'shape': (2, 5, 3), }", bytes(240)),
     "dtype <i8: positions must be float32 or float64"),
    (npy("{'descr': '>f8', 'fortran_order': False, 'shape': (2, 5, 3), }", bytes(240)), "big-endian"),
    (npy("{'descr': '<f8', 'fortran_order': True, 'shape': (2, 5, 3), }", bytes(240)), "fortran_order is True"),
    (npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 15), }", bytes(240)),
     "shape (2, 15): positions must have shape (frames, balls, 3)"),
    (npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 5, 3), }", bytes(100)),
     "shape (2, 5, 3) needs 240 bytes of data, the file holds 100"),
    (npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 4, 3), }", bytes(192)), "holds 4 balls per frame"),
    (npy("{'descr': '<f8', 'fortran_order': False, }"), "malformed .npy header"),
    (b"\x93NUMPY\x01\x00\xff\x00{'descr'", "the .npy header is truncated"),
])
def test_the_command_line_refuses_a_bad_positions_file(tmp_path, has_cli, content, reason):
    bad = tmp_path / "bad.npy"
    bad.write_bytes(content)
    _, err = cli("animate", data("fig3-five-balls.json"), "--positions", bad, "--csv", tmp_path / "o.csv", expect=2)
    assert err.startswith(f"metavol: {bad}: ") and reason in err, err
    assert not (tmp_path / "o.csv").exists()


@pytest.mark.skipif(not metavol.has_mesh, reason="built without the mesh module")
def test_export_writes_the_frames_the_positions_place(tmp_path, has_cli):
    s = metavol.Scene.load(data("fig3-five-balls.json"))
    p = drag(s, 4, 3, [4.0, 2.0, 0.0])
    np.save(tmp_path / "p.npy", p)
    out, _ = cli("animate", data("fig3-five-balls.json"), "--positions", tmp_path / "p.npy", "--export",
                 tmp_path / "series", "--export-resolution", 16, "--json", "--quiet")
    assert json.loads(out)["export"]["frames"] == 4
    last = metavol.Scene.load(str(tmp_path / "series" / "frame_0003.json"))
    assert np.array_equal(last.centers, p[3])
