"""springbok.simulate runs the kernel `springbok simulate` runs: the same
bits, the same SIMD choice, the same files; and reports divergence as such."""
import json
import os
import subprocess
import sys
import threading

import h5py
import numpy as np
import pytest

import springbok

SCENES = ["walking_cube", "bouncing_cube", "anchored", "cable", "tetrahedra", "breathing_cube"]


def cli_json(cli, *args, env=None):
    return json.loads(cli("simulate", *args, "--json", env=env).stdout)


@pytest.mark.parametrize("name", SCENES)
@pytest.mark.parametrize("integrator", ["", "verlet", "rk4"])
def test_the_summary_is_the_command_lines_to_the_bit(cli, source, name, integrator):
    path = source / "scenes" / f"{name}.toml"
    extra = ["--duration", "0.7"] + (["--integrator", integrator] if integrator else [])
    expected = cli_json(cli, path, *extra)
    r = springbok.simulate(springbok.Scene.from_file(str(path)), duration=0.7, integrator=integrator)
    assert r.status == expected["status"] == "ok"
    assert (r.steps, r.t_end, r.dt, r.integrator) == (expected["steps"], expected["t_end"], expected["dt"], expected["integrator"])
    assert list(r.com_start) == expected["com_start"] and list(r.com_end) == expected["com_end"]
    assert r.displacement == expected["displacement"]
    assert r.energy == expected["energy"]
    assert r.simd == expected["simd"] and r.force_evaluations == expected["force_evaluations"]


def test_the_frames_are_the_trajectory_files_and_out_writes_that_file(cli, source, tmp_path):
    path = source / "scenes/walking_cube.toml"
    cli("simulate", path, "--duration", "0.5", "--every", "50", "--out", tmp_path / "cli.h5")
    r = springbok.simulate(springbok.Scene.from_file(str(path)), duration=0.5, every=50, velocities=True,
                           out=str(tmp_path / "py.h5"))
    with h5py.File(tmp_path / "cli.h5") as c, h5py.File(tmp_path / "py.h5") as p:
        assert np.array_equal(c["positions"][:], r.positions) and np.array_equal(c["velocities"][:], r.velocities)
        assert np.array_equal(c["time"][:], r.times)
        for term in ("kinetic", "gravity", "spring", "ground", "dissipated", "actuation"):
            assert np.array_equal(c["energy"][term][:], r.ledger[term]), term
        for name in ("positions", "velocities", "tension", "time"):
            assert np.array_equal(c[name][:], p[name][:]), name
        assert p.attrs["status"] == b"ok" or p.attrs["status"] == "ok"
    assert (tmp_path / "py.xdmf").exists()
    assert r.positions.shape == (101, 8, 3) and r.com.shape == (101, 3)
    assert np.allclose(r.com, r.positions.mean(axis=1))   # equal masses


def test_the_ledger_balances(source):
    r = springbok.simulate(springbok.Scene.from_file(str(source / "scenes/bouncing_cube.toml")), duration=1.0)
    ledger = r.ledger
    balance = ledger["total"] + ledger["dissipated"] - ledger["actuation"]
    assert abs(ledger["total"][0] - r.energy["initial"]) < 1e-12
    assert np.max(np.abs(balance - balance[0])) <= r.energy["max_rel_drift"] * abs(r.energy["initial"]) * (1 + 1e-9)
    assert r.energy["max_rel_drift"] < 0.05


def run_python(code, **env):
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**os.environ, **env})


@pytest.mark.parametrize("target", ["scalar", "sse4"])
def test_springbok_simd_chooses_the_target_and_the_bits_do_not_move(cli, source, target):
    path = source / "scenes/walking_cube.toml"
    code = ("import springbok, json; r = springbok.simulate(springbok.Scene.from_file(%r), duration=0.3);"
            "print(json.dumps([r.simd, list(r.com_end)]))" % str(path))
    run = run_python(code, SPRINGBOK_SIMD=target)
    assert run.returncode == 0, run.stderr
    simd, com_end = json.loads(run.stdout)
    assert simd == target and simd == cli_json(cli, path, "--duration", "0.3", env={"SPRINGBOK_SIMD": target})["simd"]
    assert com_end == list(springbok.simulate(springbok.Scene.from_file(str(path)), duration=0.3).com_end)
    bad = run_python(code, SPRINGBOK_SIMD="avx9")
    assert bad.returncode != 0 and "SPRINGBOK_SIMD" in bad.stderr and "avx9" in bad.stderr


def test_the_simd_keyword_is_checked(source):
    scene = springbok.Scene.from_file(str(source / "scenes/walking_cube.toml"))
    assert springbok.simulate(scene, duration=0.1, simd="scalar").simd == "scalar"
    with pytest.raises(ValueError, match="simd"):
        springbok.simulate(scene, duration=0.1, simd="avx9")


def unstable_scene(source):
    return springbok.Scene.from_file(str(source / "scenes/bouncing_cube.toml"))


def test_a_diverged_run_is_reported_as_diverged_never_as_a_distance(cli, source):
    scene = unstable_scene(source)
    r = springbok.simulate(scene, dt=5e-3, allow_unstable_dt=True, duration=2.0)
    assert r.status == "diverged" and r.diverged and r.displacement is None and r.com_end is None
    assert r.cause and 0 < r.diverged_at <= 2.0
    expected = cli("simulate", source / "scenes/bouncing_cube.toml", "--dt", "5e-3", "--allow-unstable-dt",
                   "--duration", "2", "--json", check=False)
    assert expected.returncode == 3 and json.loads(expected.stdout)["cause"] == r.cause
    with pytest.raises(springbok.DivergedError) as error:
        springbok.simulate(scene, dt=5e-3, allow_unstable_dt=True, duration=2.0, raise_on_divergence=True)
    assert error.value.time == r.diverged_at and r.cause in str(error.value)
    assert isinstance(error.value, RuntimeError)


def test_overrides_are_refused_with_the_command_lines_words(source):
    scene = unstable_scene(source)
    with pytest.raises(ValueError, match="stability limit"):
        springbok.simulate(scene, dt=5e-3)
    with pytest.raises(ValueError, match="integrator: unknown integrator 'leapfrog'"):
        springbok.simulate(scene, integrator="leapfrog")
    with pytest.raises(ValueError, match="dt: must be > 0"):
        springbok.simulate(scene, dt=-1.0)
    with pytest.raises(ValueError, match="every: must be >= 1"):
        springbok.simulate(scene, every=0)


def test_out_refuses_a_missing_folder_before_running(source, tmp_path):
    with pytest.raises(Exception, match="out"):
        springbok.simulate(unstable_scene(source), out=str(tmp_path / "no" / "such.h5"))


def test_the_gil_is_released_while_it_steps(source):
    scene = springbok.Scene.from_file(str(source / "scenes/walking_cube.toml"))
    ticks, done = [], threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            done.wait(0.001)
    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = len(ticks)
        springbok.simulate_batch([scene] * 64, duration=10.0, threads=1)   # about half a second
        during = len(ticks) - before
    finally:
        done.set()
        counter.join()
    assert during > 50, during   # about 1 ms a tick while the GIL is free


def test_the_scenes_warnings_are_python_warnings(source):
    scene = springbok.Scene.from_file(str(source / "scenes/walking_cube.toml"))
    with pytest.warns(UserWarning, match="explicit_euler gains energy at every dt"):
        springbok.simulate(scene, integrator="explicit_euler", duration=0.01)


def test_to_toml_writes_a_file_the_command_line_runs_to_the_same_bits(cli, tmp_path):
    rng = np.random.default_rng(5)
    nodes = np.array([[x, y, z] for z in (0.0, 0.1) for y in (0.0, 0.1) for x in (0.0, 0.1)]) + rng.normal(0, 1e-3, (8, 3))
    ends = np.array([(i, j) for i in range(8) for j in range(i + 1, 8)])
    scene = springbok.Scene.from_arrays(nodes, rng.uniform(0.05, 0.15, 8), ends, k=rng.uniform(5e3, 2e4, 28),
                                        b=rng.uniform(0, 0.1, 28), c=rng.uniform(0, 6, 28), dashpot=0.5,
                                        dt="auto", duration=0.5, damping=0.999, ground=True)
    (tmp_path / "arrays.toml").write_text(scene.to_toml())
    expected = cli_json(cli, tmp_path / "arrays.toml")
    r = springbok.simulate(scene)
    assert r.dt == expected["dt"] and list(r.com_end) == expected["com_end"] and r.energy == expected["energy"]
