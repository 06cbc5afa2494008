"""springbok.Scene: read from files and text with the command line's checks
and messages, made of numpy arrays, and written back as TOML."""
import numpy as np
import pytest

import springbok


def cube_arrays(side=0.1):
    corners = np.array([[x, y, z] for z in (0, side) for y in (0, side) for x in (0, side)], dtype=float)
    ends = np.array([(i, j) for i in range(8) for j in range(i + 1, 8)])
    return corners, ends


def test_a_scene_file_reads_as_the_command_line_reads_it(source):
    scene = springbok.Scene.from_file(str(source / "scenes/walking_cube.toml"))
    assert (scene.n_masses, scene.n_springs) == (8, 28)
    assert scene.dt == 1e-4 and scene.duration == 10.0 and scene.integrator == "symplectic_euler"
    assert scene.positions.shape == (8, 3) and scene.spring_ends.shape == (28, 2)
    assert np.all(scene.k == 10000.0) and np.any(scene.b != 0.0)


def test_from_toml_gives_the_scene_its_file_gives(source):
    path = source / "scenes/breathing_cube.toml"
    a = springbok.Scene.from_file(str(path))
    b = springbok.Scene.from_toml(path.read_text(), "breathing_cube.toml")
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.rest, b.rest)
    assert b.source == "breathing_cube.toml"


def test_a_bad_scene_is_a_value_error_with_file_line_column_and_key(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[simulation]\ndt = 1e-4\nduration = 1.0\nintegrater = "rk4"\n\n[[mass]]\nposition = [0, 0, 0]\nmass = 1\n')
    with pytest.raises(ValueError) as python:
        springbok.Scene.from_file(str(bad))
    command_line = cli("simulate", bad, check=False)
    assert command_line.returncode == 2
    assert str(python.value) in command_line.stderr
    assert f"{bad}:4:1: simulation.integrater: unknown key" in str(python.value)


def test_a_missing_scene_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match="cannot open the scene file"):
        springbok.Scene.from_file(str(tmp_path / "none.toml"))
    with pytest.raises(IsADirectoryError):
        springbok.Scene.from_file(str(tmp_path))


def test_from_arrays_builds_the_scene_its_toml_describes():
    corners, ends = cube_arrays()
    scene = springbok.Scene.from_arrays(corners, 0.1, ends, k=10000.0, b=0.05, c=np.linspace(0, 1, 28),
                                        dt=1e-4, duration=0.5, damping=0.999, ground={"stiffness": 1e5})
    assert scene.n_masses == 8 and scene.n_springs == 28 and scene.ground
    assert np.array_equal(scene.positions, corners)
    assert np.array_equal(scene.c, np.linspace(0, 1, 28))   # every digit kept
    again = springbok.Scene.from_toml(scene.to_toml())
    for field in ("positions", "mass", "k", "rest", "b", "c", "cable", "dashpot", "spring_ends"):
        assert np.array_equal(getattr(scene, field), getattr(again, field)), field


def test_from_arrays_refuses_bad_arrays_naming_the_argument():
    corners, ends = cube_arrays()
    settings = dict(dt=1e-4, duration=0.1, k=1e4)
    cases = [
        (dict(positions=corners[:, :2]), "positions: expected an array of shape (n, 3), got shape (8, 2)"),
        (dict(positions=np.where(corners == 0, np.nan, corners)), "positions: element 0 is NaN"),
        (dict(positions=corners.astype(str)), "positions: expected numbers, got dtype <U"),
        (dict(springs=ends.astype(float)), "springs: expected integers, got dtype float64"),
        (dict(springs=ends[:, :1]), "springs: expected an array of shape (n, 2)"),
        (dict(k=np.ones(5)), "k: expected an array of shape (28,), got shape (5,)"),
        (dict(masses=np.full(8, np.inf)), "masses: element 0 is infinite"),
        (dict(fixed=np.ones(8) * 0.5), "fixed: expected booleans, got dtype float64"),
    ]
    for change, message in cases:
        args = dict(positions=corners, masses=0.1, springs=ends, **settings)
        args.update(change)
        with pytest.raises(ValueError) as error:
            springbok.Scene.from_arrays(args.pop("positions"), args.pop("masses"), args.pop("springs"), **args)
        assert message in str(error.value), (change.keys(), str(error.value))


def test_from_arrays_gets_the_scene_files_checks():
    corners, ends = cube_arrays()
    with pytest.raises(ValueError, match=r"<arrays>:\d+:\d+: simulation.dtt: unknown key"):
        springbok.Scene.from_arrays(corners, 0.1, ends, k=1e4, dtt=1e-4, duration=1)
    with pytest.raises(ValueError, match=r"spring\[3\]\.k: .*> 0"):
        springbok.Scene.from_arrays(corners, 0.1, ends, k=np.r_[np.ones(3), -1.0, np.ones(24)], dt=1e-4, duration=1)
    with pytest.raises(ValueError, match=r"spring\[0\]\.ends: both ends are mass 0"):
        springbok.Scene.from_arrays(corners, 0.1, np.array([[0, 0]]), k=1e4, dt=1e-4, duration=1)
    with pytest.raises(ValueError, match=r"spring\[0\]\.ends\[1\]: mass 9 does not exist"):
        springbok.Scene.from_arrays(corners, 0.1, np.array([[0, 9]]), k=1e4, dt=1e-4, duration=1)
    with pytest.raises(ValueError, match=r"simulation.dt.*stability limit"):
        springbok.Scene.from_arrays(corners, 0.1, ends, k=1e4, dt=1e-2, duration=1)
    with pytest.raises(ValueError, match=r"^k: required \(stiffness \[N/m\]\)"):
        springbok.Scene.from_arrays(corners, 0.1, ends, dt=1e-4, duration=1)
    with pytest.raises(ValueError, match="ground: expected True, False or a dict"):
        springbok.Scene.from_arrays(corners, 0.1, ends, k=1e4, dt=1e-4, duration=1, ground="yes")
