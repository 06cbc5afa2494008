"""springbok.simulate_batch: many robots in one call, side by side in SIMD
lanes, each to the bits it has alone."""
import numpy as np
import pytest

import springbok


def lattice_robots(count, seed=1):
    """Same-shape 2 x 2 x 2-cell robots of random gaits."""
    rng = np.random.default_rng(seed)
    axis = np.arange(3) * 0.1
    nodes = np.array([[x, y, z] for z in axis for y in axis for x in axis])
    ends = np.array([(i, j) for i in range(27) for j in range(i + 1, 27)
                     if np.linalg.norm(nodes[i] - nodes[j]) < 0.1 * np.sqrt(3) + 1e-9])
    return [springbok.Scene.from_arrays(nodes, 0.1, ends, k=rng.uniform(5000, 15000, len(ends)),
                                        b=rng.uniform(0, 0.1, len(ends)), c=rng.uniform(0, 2 * np.pi, len(ends)),
                                        dt=1e-4, duration=0.4, damping=0.999, breathing_ramp=0.1,
                                        ground={"stiffness": 1e5, "mu_s": 1.0, "mu_k": 0.8})
            for _ in range(count)]


def test_a_batch_is_each_robot_run_alone_to_the_bit():
    robots = lattice_robots(9)
    batch = springbok.simulate_batch(robots, threads=2, final_state=True)
    assert batch["status"] == ["ok"] * 9 and max(batch["lanes"]) > 1   # they shared registers
    for i, robot in enumerate(robots):
        alone = springbok.simulate(robot, energy=False, every=4000)
        assert batch["displacement"][i] == alone.displacement
        assert np.array_equal(batch["positions"][i], alone.positions[-1])
        assert batch["steps"][i] == alone.steps


def test_threads_and_lanes_do_not_change_the_bits():
    robots = lattice_robots(6, seed=2)
    one = springbok.simulate_batch(robots, threads=1)
    two = springbok.simulate_batch(robots, threads=2, share_lanes=False)
    assert np.array_equal(one["displacement"], two["displacement"]) and set(two["lanes"]) == {1}
    assert one["spring_evals_per_s"] > 0


def test_a_diverged_robot_is_nan_and_said_so(source):
    walker = springbok.Scene.from_file(str(source / "scenes/walking_cube.toml"))
    text = (source / "scenes/bouncing_cube.toml").read_text()
    wild = springbok.Scene.from_toml(text.replace("dt = 1e-4", "dt = 5e-3\nallow_unstable_dt = true", 1))
    batch = springbok.simulate_batch([walker, wild], duration=1.0)
    assert batch["status"][0] == "ok"
    assert batch["status"][1] == "diverged" and np.isnan(batch["displacement"][1]) and batch["cause"][1]
    with pytest.raises(springbok.DivergedError, match=r"scenes\[1\]"):
        springbok.simulate_batch([walker, wild], duration=1.0, raise_on_divergence=True)


def test_a_bad_scene_in_a_batch_is_named_by_its_index(source):
    walker = springbok.Scene.from_file(str(source / "scenes/walking_cube.toml"))
    with pytest.raises(ValueError, match=r"scenes\[0\]: .*stability limit"):
        springbok.simulate_batch([walker], dt=5e-2)
    with pytest.raises(TypeError):
        springbok.simulate_batch([walker, "not a scene"])


def test_trajectories_are_each_robots_frames_run_alone():
    robots = lattice_robots(5, seed=3)
    batch = springbok.simulate_batch(robots, threads=2, every=500)
    assert len(batch["trajectories"]) == 5
    for i, robot in enumerate(robots):
        alone = springbok.simulate(robot, energy=False, every=500)
        frames = batch["trajectories"][i]
        assert np.array_equal(frames.positions, alone.positions) and np.array_equal(frames.times, alone.times)
        assert frames.displacement == alone.displacement == batch["displacement"][i]
    with pytest.raises(ValueError, match="every: must be >= 1"):
        springbok.simulate_batch(robots, every=0)
