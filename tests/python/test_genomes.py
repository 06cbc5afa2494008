"""springbok.load_config and springbok.Config: configs read with the command
line's checks and messages, random genomes as evolve draws them, decoding, and
evaluation giving, bit for bit, the fitness `springbok evolve` records."""
import os

import numpy as np
import pytest

import springbok
from run_helpers import evolve, small_config


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("genomes")


@pytest.fixture(scope="module")
def gait(source, folder):
    return small_config(source, folder, "gait.toml", generations=2, population=6, settle=0.3, duration=0.6)


@pytest.fixture(scope="module")
def gait_run(cli, gait, folder):
    out = folder / "gait.h5"
    evolve(cli, gait, out)
    return springbok.open_run(out)


# ------------------------------------------------------------------ configs

def test_a_config_says_what_it_runs(source, gait):
    c = springbok.load_config(gait)
    cube = springbok.Scene.from_file(str(source / "scenes" / "walking_cube.toml"))
    assert c.kind == "gait" and c.source == str(gait)
    assert (c.islands, c.population, c.generations, c.seed) == (2, 6, 2, 1)
    assert (c.settle, c.duration, c.fitness_unit) == (0.3, 0.6, "m")
    assert c.genome_length == 3 * cube.n_springs + 1
    assert c.robust == [] and c.robust_rule == "least"
    robust = springbok.load_config(source / "launch" / "configs" / "gait_robust.toml")
    assert robust.robust == ["friction_normal", "spring_noise"]
    assert springbok.load_config(source / "launch" / "configs" / "morphology_small.toml").genome_length is None


def test_a_config_that_cannot_be_opened_is_an_os_error(folder):
    with pytest.raises(FileNotFoundError, match="missing.toml: cannot open the config file"):
        springbok.load_config(folder / "missing.toml")
    with pytest.raises(IsADirectoryError):
        springbok.load_config(folder)


def test_a_bad_config_is_a_value_error_with_the_command_lines_message(cli, source, folder):
    bad = small_config(source, folder, "gait.toml", population=-3, copy="bad.toml")
    line = next(i for i, t in enumerate(bad.read_text().splitlines(), 1) if t.startswith("population"))
    with pytest.raises(ValueError) as caught:
        springbok.load_config(bad)
    message = str(caught.value)
    assert message.startswith(f"{bad}:{line}:"), message
    assert "run.population" in message or "population" in message.split(":")[3], message
    refused = cli("evolve", "--config", bad, check=False)
    assert refused.returncode != 0 and message in refused.stderr, refused.stderr


def test_a_body_the_genome_space_cannot_use_is_a_value_error(source, folder):
    text = (source / "launch" / "configs" / "gait.toml").read_text()
    scene = folder / "lonely.toml"
    scene.write_text('[[masses]]\nposition = [0.0, 0.0, 0.1]\nm = 0.1\n[simulation]\ndt = 1e-4\nduration = 1.0\n')
    config = folder / "lonely_config.toml"
    config.write_text(text.replace('scene = "../../scenes/walking_cube.toml"', f'scene = "{scene}"'))
    with pytest.raises(ValueError):
        springbok.load_config(config)


# ------------------------------------------------------------------ genomes

def test_random_genomes_are_evolves_generation_0(gait, gait_run):
    c = springbok.load_config(gait)
    table, genomes = gait_run.evaluations, gait_run.genomes()
    for island in range(c.islands):
        drawn = c.random_genomes(c.population, island=island)
        assert drawn.shape == (c.population, c.genome_length) and drawn.dtype == np.float64
        first = [genomes[i] for i in np.flatnonzero((table["generation"] == 0) & (table["island"] == island))]
        assert np.array_equal(drawn, np.stack(first))
    assert np.array_equal(c.random_genomes(3), c.random_genomes(3))
    assert not np.array_equal(c.random_genomes(3, seed=2), c.random_genomes(3))
    assert c.random_genomes(0).shape == (0, c.genome_length)
    for g in c.random_genomes(4):
        c.check(g)


def test_a_gait_genome_is_k_then_b_then_c_then_omega(gait):
    c = springbok.load_config(gait)
    g = c.random_genomes(1)[0]
    n = (c.genome_length - 1) // 3
    scene = c.decode(g)
    assert scene.n_springs == n
    assert np.array_equal(scene.k, g[:n]) and np.array_equal(scene.b, g[n:2 * n]) and np.array_equal(scene.c, g[2 * n:3 * n])
    assert scene.omega == g[-1]
    assert scene.duration == pytest.approx(c.settle + c.duration)


@pytest.mark.parametrize("name, keys", [
    ("materials.toml", {"k", "b", "c", "cell_material", "omega"}),
    ("morphology_small.toml", {"k", "b", "c", "cells", "omega"}),
    ("morphology_spheres.toml", {"k", "b", "c", "x", "y", "z", "radius", "material", "omega"}),
    ("morphology_cppn.toml", {"k", "b", "c", "node_id", "node_activation", "link_innovation", "link_from",
                              "link_to", "link_weight", "link_enabled", "omega"}),
])
def test_the_other_kinds_are_dicts_of_arrays_that_round_trip(source, name, keys):
    c = springbok.load_config(source / "launch" / "configs" / name)
    genomes = c.random_genomes(3)
    assert isinstance(genomes, list) and len(genomes) == 3
    for g in genomes:
        assert set(g) == keys and isinstance(g["omega"], float)
        c.check(g)
        # a genome given back is the genome it was: the same scene, bit for bit
        again = {k: (np.array(v) if isinstance(v, np.ndarray) else v) for k, v in g.items()}
        assert c.decode(again).to_toml() == c.decode(g).to_toml()


# ------------------------------------------------------------------ evaluation, bit for bit

def recorded_against_evaluated(run, config, threads=1):
    table = run.evaluations
    mine = config.evaluate(run.genomes(), threads=threads)
    assert len(table) == len(mine["fitness"]) > 0
    assert np.array_equal(mine["valid"], table["valid"])
    assert mine["cause"] == list(table["cause"])
    ok = table["valid"]
    assert np.array_equal(mine["fitness"][ok], table["fitness"][ok])     # ==, bit for bit
    assert np.array_equal(mine["distance"][ok], table["distance"][ok])
    assert np.all(np.isnan(mine["fitness"][~ok]))
    assert np.array_equal(mine["steps"], table["steps"].astype(np.int64))
    return table, mine


def test_evaluation_is_what_evolve_records_for_a_gait(gait, gait_run):
    recorded_against_evaluated(gait_run, springbok.load_config(gait))
    recorded_against_evaluated(gait_run, gait_run.config, threads=2)


def test_evaluation_is_what_evolve_records_under_a_robust_rule(cli, source, folder):
    config = small_config(source, folder, "gait_robust_symmetric.toml", generations=1, population=4, settle=0.3,
                          duration=0.5)
    out = folder / "robust.h5"
    evolve(cli, config, out)
    c = springbok.load_config(config)
    assert c.robust_rule == "symmetric" and c.robust
    recorded_against_evaluated(springbok.open_run(out), c)


def test_evaluation_is_what_evolve_records_for_a_morphology(cli, source, folder):
    config = small_config(source, folder, "morphology_small.toml", generations=1, population=4, settle=0.3,
                          duration=0.5)
    out = folder / "morphology.h5"
    evolve(cli, config, out)
    table, mine = recorded_against_evaluated(springbok.open_run(out), springbok.load_config(config))
    assert np.array_equal(mine["body_length"], table["body_length"])


def test_a_diverged_evaluation_is_invalid_with_its_cause(source, folder):
    config = small_config(source, folder, "gait.toml", settle=0.2, duration=0.2, copy="diverging.toml",
                          replace=[("dt = 1e-4", "dt = 2e-2"), ("damping = 0.999", "damping = 1.0")])
    c = springbok.load_config(config)
    out = c.evaluate(c.random_genomes(2))
    assert not out["valid"].any()
    assert np.all(np.isnan(out["fitness"])) and np.all(np.isnan(out["distance"]))
    assert all("diverged" in cause for cause in out["cause"]), out["cause"]


# ------------------------------------------------------------------ refused genomes

def test_an_invalid_genome_is_refused_with_the_spaces_message(gait):
    c = springbok.load_config(gait)
    g = c.random_genomes(1)[0]
    bad = g.copy()
    bad[0] = 1e9
    with pytest.raises(ValueError, match=r"^genome: spring 0: k"):
        c.check(bad)
    with pytest.raises(ValueError, match=r"^genome: spring 0: k"):
        c.decode(bad)
    with pytest.raises(ValueError, match=r"^genomes\[1\]: spring 0: k"):
        c.evaluate([g, bad])


def test_wrong_shapes_dtypes_and_nans_are_named_by_argument(gait):
    c = springbok.load_config(gait)
    g = c.random_genomes(1)[0]
    with pytest.raises(ValueError, match=rf"^genome: expected an array of shape \({c.genome_length},\), got shape \(10,\)"):
        c.check(g[:10])
    nan = g.copy()
    nan[3] = np.nan
    with pytest.raises(ValueError, match=r"^genomes\[0\]: element 3 is NaN"):
        c.evaluate([nan])
    with pytest.raises(ValueError, match=r"^genome: expected numbers, got dtype <U"):
        c.check(np.array(["a"] * c.genome_length))
    with pytest.raises(ValueError, match=r"^genomes: expected a list of genomes or an array of shape"):
        c.evaluate(g)
    with pytest.raises(ValueError, match=r"^genome: expected numbers, got dtype object"):
        c.check({"k": g})   # a gait's genome is a vector
    with pytest.raises(ValueError, match=r"^genomes: expected a list of genomes, got int"):
        c.evaluate(5)
    with pytest.raises(ValueError, match=r"^threads: -1 is negative"):
        c.evaluate([g], threads=-1)


def test_a_dict_genome_with_a_key_missing_unknown_or_of_the_wrong_dtype_is_refused(source):
    c = springbok.load_config(source / "launch" / "configs" / "morphology_small.toml")
    g = c.random_genomes(1)[0]
    with pytest.raises(ValueError, match=r"^genome: no 'cells' \(this kind's genome has k, b, c, cells, omega\)"):
        c.check({k: v for k, v in g.items() if k != "cells"})
    with pytest.raises(ValueError, match=r"^genome: unknown key 'legs'"):
        c.check({**g, "legs": 4})
    with pytest.raises(ValueError, match=r"^genome\['cells'\]: expected integers, got dtype float64"):
        c.check({**g, "cells": g["cells"].astype(float)})
    with pytest.raises(ValueError, match=r"^genome\['k'\]: element 0 is infinite"):
        c.check({**g, "k": np.full_like(g["k"], np.inf)})
    with pytest.raises(ValueError, match=r"^genome\['cells'\]: element 0 is 4294967296, outside"):
        c.check({**g, "cells": np.full_like(g["cells"], 2**32, dtype=np.int64)})
    with pytest.raises(ValueError, match=r"^genome: expected a dict"):
        c.check(np.zeros(10))
    with pytest.raises(ValueError, match=r"^genomes: expected a batch"):
        c.evaluate(g)
    wrong = {**g, "cells": np.zeros(5, dtype=np.int32)}
    with pytest.raises(ValueError, match=r"^genome: "):   # the space's own message: its cell count
        c.check(wrong)
