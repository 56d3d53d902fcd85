"""Scene.volume, graph, mesh and mesh_volume: the command line's numbers, bit for bit."""
import numpy as np
import pytest

import metavol
from conftest import cli_json, data


@pytest.mark.parametrize("certified", [False, True])
def test_volume_is_the_command_lines_bit_for_bit(has_cli, certified):
    path = data("sheet-38.json")
    v = metavol.Scene.load(path).volume(rel_error=1e-4 if not certified else 1e-3, certified=certified)
    j = cli_json("volume", path, "--rel-error", "1e-4" if not certified else "1e-3", "--quiet",
                 *(["--certified"] if certified else []))
    assert (v.volume, v.lower, v.upper, v.estimated_error, v.depth, v.converged, v.certified) == (
        j["volume"], j["lower"], j["upper"], j["estimated_error"], j["depth"], j["converged"], j["certified"])
    assert (v.cells_inside, v.cells_visited, v.evaluations, v.passes) == (
        j["cells"]["inside"], j["cells"]["visited"], j["evaluations"], j["passes"])


def test_certified_volume_encloses_the_sphere():
    # One Murakami ball, q = 1, R = 1, T0 = 0.25: the sphere of radius s0 with (1 - s0^2)^2 = 0.25.
    s = metavol.Scene(centers=np.zeros((1, 3)), radii=1.0, densities=1.0, threshold=0.25)
    truth = 4 / 3 * np.pi * np.sqrt(0.5) ** 3
    v = s.volume(rel_error=1e-3, certified=True)
    assert v.certified and v.converged and v.lower <= truth <= v.upper
    assert (v.upper - v.lower) / 2 <= 1e-3 * v.lower


def test_volume_of_arrays_is_that_of_the_saved_file(tmp_path, has_cli):
    rng = np.random.default_rng(24)
    s = metavol.Scene(centers=rng.uniform(-2, 2, (20, 3)), radii=rng.uniform(0.8, 1.2, 20), densities=1.0)
    s.save(str(tmp_path / "s.json"))
    assert s.volume().volume == cli_json("volume", tmp_path / "s.json", "--quiet")["volume"]


def test_graph_is_the_command_lines(has_cli):
    path = data("fig3-five-balls.json")
    g = metavol.Scene.load(path).graph()
    j = cli_json("graph", path)
    assert g.edges.dtype == np.int64 and g.edges.shape == (len(j["edges"]), 2)
    assert g.edges.tolist() == j["edges"]
    assert [c.tolist() for c in g.components] == j["components"]
    assert all(c.dtype == np.int64 for c in g.components)
    assert g.adjacency.tolist() == j["adjacency"] and g.connection == j["connection"]


@pytest.mark.skipif(not metavol.has_mesh, reason="built without the mesh module")
def test_mesh_and_its_cgal_volume_are_the_command_lines(tmp_path, has_cli):
    path = data("fig3-five-balls.json")
    s = metavol.Scene.load(path)
    verts, faces = s.mesh(resolution=48)
    assert verts.dtype == np.float64 and verts.shape[1] == 3
    assert faces.dtype == np.int64 and faces.shape[1] == 3 and faces.max() < len(verts)
    j = cli_json("mesh", path, "--resolution", 48, "--out", tmp_path / "m.ply", "--quiet")
    assert len(faces) == j["mesh"]["triangles"] and len(verts) == j["mesh"]["points"]
    assert s.mesh_volume(resolution=48) == j["mesh"]["volume_cgal"]


def test_bad_options_raise_value_error():
    s = metavol.Scene.load(data("sheet-38.json"))
    with pytest.raises(ValueError, match='criterion: must be tight, range or interval, got "exact"'):
        s.volume(criterion="exact")
    with pytest.raises(ValueError, match="frame: 3 is not a frame of the scene, which has 1 frame"):
        s.graph(frame=3)
    with pytest.raises(ValueError, match="rel_error: must be > 0"):
        s.volume(rel_error=0)


def test_a_budget_refusal_is_a_runtime_error():
    s = metavol.Scene.load(data("sheet-38.json"))
    with pytest.raises(RuntimeError, match="term_budget"):
        s.volume(rel_error=1e-6, term_budget=1e5)
