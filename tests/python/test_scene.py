"""metavol.Scene: from files, from arrays, and the errors of both, as the command line reports them."""
import numpy as np
import pytest

import metavol
from conftest import cli, data


def three_balls():
    c = np.array([[0.0, 0, 0], [1.5, 0, 0], [5, 0, 0]])
    return metavol.Scene(centers=c, radii=np.array([1.0, 1, 0.8]), densities=np.ones(3), threshold=0.25)


def test_load_reads_a_bundled_scene():
    s = metavol.Scene.load(data("sheet-38.json"))
    assert len(s) == 38 and s.kernel == "murakami" and s.threshold == 0.6
    assert s.centers.shape == (38, 3) and s.radii.shape == (38,) and s.densities.shape == (38,)
    assert s.frames == 1 and s.positions is None


def test_arrays_make_the_same_scene_as_its_file(tmp_path):
    s = three_balls()
    path = tmp_path / "three.json"
    s.save(str(path))
    again = metavol.Scene.load(str(path))
    assert np.array_equal(again.centers, s.centers) and np.array_equal(again.radii, s.radii)
    assert again.to_json() == s.to_json()


def test_radii_and_densities_may_be_one_number():
    s = metavol.Scene(centers=np.zeros((4, 3)), radii=1.2, densities=1.0)
    assert np.array_equal(s.radii, np.full(4, 1.2))


def test_every_member_of_the_format_is_taken():
    axes = np.array([[0.5, 0, 0], [0, 0, 0]])
    tracks = [(1, np.array([0, 9]), np.array([[3.0, 0, 0], [1.0, 0, 0]]))]
    s = metavol.Scene(centers=np.array([[0.0, 0, 0], [3, 0, 0]]), radii=1.0, densities=2.0, kernel="blender",
                      threshold=0.6, axes=axes, name="bar", frames=10, tracks=tracks, mode="local",
                      coefficients=[4, 2], tolerance=1e-3)
    assert s.name == "bar" and s.frames == 10 and s.mode == "local" and s.coefficients == [4, 2]
    assert np.array_equal(s.axes, axes)
    assert np.array_equal(s.centers_at(9)[1], [1.0, 0, 0])
    ball, frames, centers = s.tracks[0]
    assert ball == 1 and list(frames) == [0, 9] and centers.shape == (2, 3)
    assert '"version": 2' in s.to_json()


@pytest.mark.parametrize("kwargs, message", [
    (dict(radii=np.array([1.0, -1, 1])), "radii[1]: must be > 0, got -1"),
    (dict(densities=np.array([1.0, 1, np.nan])), "densities[2]: must be finite"),
    (dict(centers=np.array([[0.0, 0, 0], [0, np.inf, 0], [0, 0, 0]])), "centers[1, 1]: must be finite"),
    (dict(centers=np.zeros((3, 2))), "centers: must have shape (N, 3), got (3, 2)"),
    (dict(radii=np.ones(2)), "radii: must have shape (3,) like centers, got (2,)"),
    (dict(kernel="blinn"), 'kernel: unknown kernel "blinn"'),
    (dict(threshold=0.0), "threshold: must be > 0"),
    (dict(mode="fast"), 'mode: must be none, global or local, got "fast"'),
    (dict(coefficients=[0, 1]), "coefficients[0]"),
    (dict(tolerance=-1.0), "tolerance: must be > 0"),
    (dict(axes=np.array([[1e-200, 0, 0], [0, 0, 0], [0, 0, 0]])), "axes[0]: must be [0, 0, 0] or at least"),
    (dict(centers=np.array([["a", "b", "c"]] * 3)), "centers: must be an array of numbers"),
    (dict(tracks=[(7, [0], [[0.0, 0, 0]])]), "tracks[0].ball: ball 7 is out of range (the scene has 3 balls)"),
    (dict(tracks=[(0, [5, 2], [[0.0, 0, 0]] * 2)]), "tracks[0].frames[1]: frames must be strictly increasing: 2 follows 5"),
])
def test_bad_arrays_raise_value_error_naming_the_array(kwargs, message):
    args = dict(centers=np.zeros((3, 3)), radii=np.ones(3), densities=np.ones(3))
    args.update(kwargs)
    with pytest.raises(ValueError) as e:
        metavol.Scene(**args)
    assert message in str(e.value)


def test_a_bad_file_raises_what_the_command_line_prints(tmp_path, has_cli):
    path = tmp_path / "bad.json"
    path.write_text('{"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25,'
                    ' "balls": [{"center": [0, 0, 0], "radius": -1, "density": 1}]}')
    with pytest.raises(ValueError) as e:
        metavol.Scene.load(str(path))
    _, err = cli("volume", path, expect=2)
    assert err.strip() == "metavol: " + str(e.value)
    assert str(e.value).endswith("balls[0].radius: must be > 0, got -1")


def test_a_missing_file_is_a_value_error():
    with pytest.raises(ValueError, match="nowhere.json"):
        metavol.Scene.load("/nowhere.json")
