"""springbok.Simulation steps a scene a few steps at a time with the kernel
`simulate` runs: the same bits whatever the chunks; actuation set from Python
is the scene's own breathing when it says the same; divergence is reported
and ends the stepping; bad actuation is refused naming the argument."""
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import springbok


@pytest.fixture(scope="module")
def cube_text(source):
    return (source / "scenes/walking_cube.toml").read_text()


@pytest.fixture(scope="module")
def cube(cube_text):
    return springbok.Scene.from_toml(cube_text, "walking_cube.toml")


@pytest.fixture(scope="module")
def still_cube(cube_text):
    """The walking cube with no breathing (b = 0 on every spring, the phases kept)."""
    text, count = re.subn(r"(?m)^b = .*$", "b = 0.0", cube_text)
    assert count == 28
    return springbok.Scene.from_toml(text, "still_cube.toml")


def stepped(scene, chunks, **settings):
    sim = springbok.Simulation(scene, **settings)
    for n in chunks:
        assert sim.step(n) == "ok"
    return sim


# ---------------------------------------------------------------------------
# step by step is the built-in run

@pytest.mark.parametrize("integrator", ["", "verlet", "rk4", "implicit_euler"])
def test_steps_in_chunks_are_the_runs_bits(cube, integrator):
    r = springbok.simulate(cube, duration=0.5, integrator=integrator)
    sim = stepped(cube, [1, 9, 990, 4000], integrator=integrator)
    assert sim.steps == r.steps == 5000
    assert sim.t == r.t_end
    assert np.array_equal(sim.positions, r.positions[-1])
    assert list(sim.com) == list(r.com_end)


def test_stepping_is_the_command_lines_com_end(cli, source, cube):
    expected = json.loads(cli("simulate", source / "scenes/walking_cube.toml", "--duration", "0.8", "--json").stdout)
    sim = stepped(cube, [3000, 1, 4999])
    assert (sim.steps, sim.t) == (expected["steps"], expected["t_end"])
    assert list(sim.com) == expected["com_end"]


def test_the_energy_ledger_is_the_runs(cube):
    r = springbok.simulate(cube, duration=0.3)
    sim = stepped(cube, [1000, 2000])
    e = sim.energy()
    ledger = {term: values[-1] for term, values in r.ledger.items()}
    for term in ("kinetic", "gravity", "spring", "ground", "total", "dissipated", "actuation"):
        assert e[term] == ledger[term], term
    without = springbok.Simulation(cube, energy=False)
    without.step(3000)
    assert np.array_equal(without.positions, sim.positions)   # the ledger only watches
    assert "actuation" not in without.energy() and without.energy()["total"] == e["total"]


def test_views_follow_the_state_and_copies_do_not(cube):
    sim = springbok.Simulation(cube)
    x, vz, before = sim.x, sim.vz, sim.positions
    assert x.shape == (8,) and not x.flags.writeable and sim.positions.shape == (8, 3)
    with pytest.raises(ValueError):
        x[0] = 1.0
    sim.step(500)
    assert np.array_equal(x, sim.positions[:, 0]) and np.array_equal(vz, sim.velocities[:, 2])
    assert not np.array_equal(before, sim.positions)           # a copy stays as it was
    assert np.allclose(sim.com, sim.positions.mean(axis=0))    # equal masses
    del sim
    assert np.isfinite(x).all()                                # the view keeps the simulation alive


# ---------------------------------------------------------------------------
# actuation from Python against the scene's breathing

def test_breathing_set_from_python_is_the_scenes_to_the_bit(cube, still_cube):
    reference = stepped(cube, [6000])
    sim = springbok.Simulation(still_cube)
    sim.set_actuation(b=cube.b, c=cube.c)                       # turns breathing on after the build
    sim.step(6000)
    assert np.array_equal(sim.positions, reference.positions)
    assert np.array_equal(sim.b, cube.b) and np.array_equal(sim.c, cube.c)


def test_breathing_turned_off_and_on_between_steps(cube):
    sim = springbok.Simulation(cube)
    sim.step(2000)
    sim.set_actuation(b=0.0)                                    # one number for every spring
    sim.step(2000)
    sim.set_actuation(np.arange(28), b=cube.b)
    sim.step(2000)
    assert not np.array_equal(sim.positions, stepped(cube, [6000]).positions)
    # the same changes as whole arrays, b and c together: the same bits
    again = springbok.Simulation(cube)
    again.step(2000)
    again.set_actuation(b=np.zeros(28))
    again.step(2000)
    again.set_actuation(b=cube.b, c=cube.c)
    again.step(2000)
    assert np.array_equal(sim.positions, again.positions)


def test_setting_what_is_already_there_changes_no_bit(cube):
    sim = springbok.Simulation(cube, integrator="verlet")       # verlet keeps its forces between steps
    for _ in range(30):
        sim.set_actuation(rest=sim.rest, b=sim.b, c=sim.c)
        sim.step(100)
    assert np.array_equal(sim.positions, stepped(cube, [3000], integrator="verlet").positions)


def zero_order_hold(cube, still_cube, hold, steps=10000):
    """The scene's breathing as rest lengths held for `hold` steps, each the value at the hold's middle."""
    sim = springbok.Simulation(still_cube)
    for _ in range(steps // hold):
        t = sim.t + (0.5 * hold * sim.dt if hold > 1 else 0.0)
        sim.set_actuation(rest=cube.rest * (1 + cube.b * np.sin(cube.omega * t + cube.c)))
        assert sim.step(hold) == "ok"
    return sim


def test_rest_lengths_held_each_control_step_approach_the_breathing(cube, still_cube):
    reference = stepped(cube, [10000])
    error = {hold: np.abs(zero_order_hold(cube, still_cube, hold).positions - reference.positions).max()
             for hold in (100, 10, 1)}
    # measured: 0.046 m, 0.0029 m and 2e-11 m (the last only rounding: L0 is evaluated as
    # rest (1 + b sin(wt + c)) here, as rest + rest b cos c sin wt + rest b sin c cos wt in the kernel)
    assert error[1] < 1e-9
    assert error[10] < 0.01
    assert error[100] > error[10] > error[1]


def test_the_ledger_books_rest_lengths_set_as_work(cube, still_cube):
    sim = springbok.Simulation(still_cube)
    e0 = sim.energy()["total"]
    worst = 0.0
    for _ in range(1000):
        t = sim.t + 5 * sim.dt
        sim.set_actuation(rest=cube.rest * (1 + cube.b * np.sin(cube.omega * t + cube.c)))
        sim.step(10)
        e = sim.energy()
        worst = max(worst, abs(e["total"] + e["dissipated"] - e["actuation"] - e0))
    work = abs(e0) + e["dissipated"] + abs(e["actuation"])
    # the jumps do 22 J at t = 0 alone; the built-in breathing's ledger is off by 0.22 J here
    assert e["actuation"] > 20.0 and worst < 0.02 * work


# ---------------------------------------------------------------------------
# divergence

def test_a_diverged_simulation_says_so_and_takes_no_more_steps(cube):
    sim = springbok.Simulation(cube, dt=3e-3, allow_unstable_dt=True)
    assert sim.step(10000) == "diverged"
    assert sim.status == "diverged" and sim.steps < 10000 and sim.t == pytest.approx(sim.steps * 3e-3)
    assert "t = " in sim.cause
    steps = sim.steps
    with pytest.raises(springbok.DivergedError, match="takes no more steps") as caught:
        sim.step(1)
    assert caught.value.time == sim.t and sim.steps == steps


def test_raise_on_divergence_raises_with_the_time(cube):
    sim = springbok.Simulation(cube, dt=3e-3, allow_unstable_dt=True, raise_on_divergence=True)
    with pytest.raises(springbok.DivergedError, match="^diverged: ") as caught:
        sim.step(10000)
    assert caught.value.time == sim.t > 0 and sim.status == "diverged"


# ---------------------------------------------------------------------------
# refused arguments

@pytest.mark.parametrize("call, message", [
    (lambda s: s.set_actuation(rest=np.ones(27)), r"rest: expected an array of shape \(28,\), got shape \(27,\)"),
    (lambda s: s.set_actuation(b=np.zeros((28, 1))), r"b: expected an array of shape \(28,\)"),
    (lambda s: s.set_actuation(c=["a"] * 28), r"c: expected numbers, got dtype"),
    (lambda s: s.set_actuation(c=np.full(28, np.nan)), r"c: element 0 is NaN"),
    (lambda s: s.set_actuation([0, 28], b=[0.1, 0.1]), r"springs: element 1 is 28, not a spring index"),
    (lambda s: s.set_actuation([-1], b=[0.1]), r"springs: element 0 is -1, not a spring index"),
    (lambda s: s.set_actuation([0.5], b=[0.1]), r"springs: expected integers"),
    (lambda s: s.set_actuation([1, 2], b=[0.1]), r"b: expected an array of shape \(2,\), got shape \(1,\)"),
    (lambda s: s.set_actuation([3], rest=[-0.1]), r"spring 3: rest length must be > 0"),
    (lambda s: s.set_actuation([5], b=[1.0]), r"spring 5: breathing amplitude b must satisfy \|b\| < 1"),
    (lambda s: s.set_actuation(), r"set_actuation: give rest, b or c"),
    (lambda s: s.step(-1), r"n: must be >= 0"),
])
def test_bad_arguments_are_refused_naming_them_and_change_nothing(cube, call, message):
    sim = springbok.Simulation(cube)
    sim.step(100)
    with pytest.raises(ValueError, match=message):
        call(sim)
    assert np.array_equal(sim.rest, cube.rest) and np.array_equal(sim.b, cube.b) and np.array_equal(sim.c, cube.c)
    sim.step(900)
    assert np.array_equal(sim.positions, stepped(cube, [1000]).positions)


def test_a_bad_scene_setting_is_refused_as_by_simulate(cube):
    with pytest.raises(ValueError, match="integrator"):
        springbok.Simulation(cube, integrator="leapfrog")


# ---------------------------------------------------------------------------
# the closed-loop example of docs/PYTHON.md

def test_the_closed_loop_example_stops_at_its_goal_where_open_loop_walks_past(source):
    out = subprocess.run([sys.executable, source / "docs/examples/closed_loop.py"], capture_output=True, text=True,
                         check=True, env=os.environ).stdout
    closed = re.search(r"stopped at x = ([\d.]+) m \(goal ([\d.]+) m\) after ([\d.]+) s, ([\d.]+) mm in the last second", out)
    open_loop = re.search(r"open loop: +x = ([\d.]+) m", out)
    assert closed and open_loop, out
    x, goal, t, last_mm = map(float, closed.groups())
    assert abs(x - goal) < 0.005 and last_mm < 3.0 and t == 10.0
    assert float(open_loop.group(1)) > goal + 0.05
