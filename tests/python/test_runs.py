"""springbok.open_run: a finished run, a split run and a run being written read
as `springbok inspect` reads them, the evaluations table as numpy, the
champion as a genome and a scene; damaged and foreign files refused."""
import json
import os
import shutil
import time

import h5py
import numpy as np
import pytest

import springbok
from run_helpers import evolve, small_config, start_evolve

BINARY = os.environ.get("SPRINGBOK_BINARY")


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("runs")


@pytest.fixture(scope="module")
def config(source, folder):
    return small_config(source, folder, "gait.toml", generations=4, islands=2, population=6, settle=0.3,
                        duration=0.6, replace=[("every = 5", "every = 2")])


@pytest.fixture(scope="module")
def finished(cli, config, folder):
    out = folder / "whole.h5"
    evolve(cli, config, out, "--summary", folder / "whole.json", "--champion-scene", folder / "champion.toml")
    return out


def summary_part(document):
    """What a run's summary and its inspect document share, timings aside."""
    return {k: document[k] for k in ("run", "generations", "migrations", "champion", "final_populations",
                                     "evaluations", "invalid")}


def same_evaluations(a, b):
    for column in ("id", "generation", "island", "parents", "age", "valid", "body_length", "steps", "cause"):
        assert np.array_equal(a[column], b[column]), column
    assert np.array_equal(a["fitness"], b["fitness"], equal_nan=True)
    assert np.array_equal(a["distance"], b["distance"], equal_nan=True)


# ------------------------------------------------------------------ a finished run

def test_the_document_is_inspects(cli, finished):
    run = springbok.open_run(finished)
    assert run.document == json.loads(cli("inspect", "--json", finished).stdout)
    assert run.document["running"] is None and run.complete and run.generations_done == 4
    assert run.files == [str(finished)]
    assert springbok.open_run(str(finished)).document == run.document   # a str as a path


def test_the_evaluations_table_is_the_history_files(finished):
    run = springbok.open_run(finished)
    table = run.evaluations
    assert table.dtype.names == ("id", "generation", "island", "parents", "age", "valid", "fitness", "distance",
                                 "body_length", "cause", "worker", "thread_s", "steps")
    assert len(table) == run.document["evaluations"] == len(run.genomes())
    assert np.count_nonzero(~table["valid"]) == run.document["invalid"]
    with h5py.File(str(finished).replace(".h5", ".history.h5"), "r") as h:
        e = h["evaluations"]
        for column in ("id", "generation", "island", "parents", "age", "body_length", "worker", "thread_s", "steps"):
            assert np.array_equal(table[column], e[column][:]), column
        valid = e["valid"][:] == 1
        assert np.array_equal(table["valid"], valid)
        assert np.array_equal(table["fitness"][valid], e["fitness"][:][valid])
        assert np.all(np.isnan(table["fitness"][~valid]))
    # generation by generation, each in id order; generation 0 has no parents
    assert np.all(np.diff(table["generation"].astype(np.int64)) >= 0)
    first = table[table["generation"] == 0]
    assert np.all(first["parents"] == 2**64 - 1) and np.all(np.diff(first["id"].astype(np.float64)) > 0)
    assert np.all(table["parents"][table["generation"] > 0, 0] < 2**64 - 1)
    assert run.evaluations is table   # read once, kept


def test_the_champion_is_a_genome_and_the_scene_evolve_wrote(finished, folder):
    run = springbok.open_run(finished)
    champion, document = run.champion, run.document["champion"]
    assert champion["name"] == document["id"] and champion["fitness"] == document["fitness"]
    assert champion["parents"] == [int(p) for p in run.evaluations["parents"][run.evaluations["id"] == champion["id"]][0]
                                   if p != 2**64 - 1]
    row = int(np.flatnonzero(run.evaluations["id"] == champion["id"])[0])
    assert np.array_equal(champion["genome"], run.genomes()[row])
    assert champion["fitness"] == np.nanmax(run.evaluations["fitness"])
    scene = run.champion_scene()
    assert scene.text == (folder / "champion.toml").read_text()
    assert run.config.evaluate([champion["genome"]])["fitness"][0] == champion["fitness"]
    assert run.config.decode(champion["genome"]).to_toml() == scene.to_toml()


# ------------------------------------------------------------------ a split run

def test_a_split_runs_files_read_as_the_one_run(config, finished, folder):
    migrants = folder / "migrants"
    jobs = [start_evolve(BINARY, config, folder / f"job{g}.h5", "--group", f"{g}/2", "--migrants", migrants)
            for g in (1, 0)]
    for job in jobs:
        _, err = job.communicate(timeout=120)
        assert job.returncode == 0, err
    whole = springbok.open_run(finished)
    split = springbok.open_run([folder / "job1.h5", folder / "job0.h5"])
    assert split.files == [str(folder / "job0.h5"), str(folder / "job1.h5")]   # group order
    assert summary_part(split.document) == summary_part(whole.document)
    assert split.document["files"] == split.files
    same_evaluations(split.evaluations, whole.evaluations)
    for a, b in zip(split.genomes(), whole.genomes()):
        assert np.array_equal(a, b)
    one = springbok.open_run(folder / "job1.h5")
    assert one.document["group"] == {"index": 1, "count": 2}
    assert set(one.evaluations["island"]) == {1}
    with pytest.raises(ValueError, match="group 0 is missing"):
        springbok.open_run([folder / "job1.h5", folder / "job1.h5"])


# ------------------------------------------------------------------ a run being written

def test_a_run_read_while_it_is_written_goes_on_undisturbed(source, cli, folder):
    config = small_config(source, folder, "gait.toml", generations=20, population=8)
    quiet = folder / "quiet.h5"
    evolve(cli, config, quiet, "--summary", folder / "quiet.json")
    out = folder / "read.h5"
    writer = start_evolve(BINARY, config, out, "--summary", folder / "read.json")
    reads_while_running, generations = 0, []
    while writer.poll() is None:
        if not out.exists():
            time.sleep(0.01)
            continue
        run = springbok.open_run(out)
        assert len(run.evaluations) == run.document["evaluations"]
        generations.append(run.generations_done)
        if run.document["running"] is not None:
            assert run.document["running"]["pid"] == writer.pid
            reads_while_running += 1
    _, err = writer.communicate()
    assert writer.returncode == 0, err
    assert reads_while_running >= 1 and generations == sorted(generations)
    assert (folder / "read.json").read_text() == (folder / "quiet.json").read_text()
    assert springbok.open_run(out).complete


# ------------------------------------------------------------------ refused files

def test_a_missing_file_is_file_not_found(folder):
    with pytest.raises(FileNotFoundError, match="nothing.h5: no such run file"):
        springbok.open_run(folder / "nothing.h5")


def test_a_foreign_file_is_a_run_file_error(source, folder):
    with pytest.raises(springbok.RunFileError):
        springbok.open_run(source / "scenes" / "walking_cube.toml")
    other = folder / "other.h5"
    with h5py.File(other, "w") as f:
        f["x"] = np.arange(3)
    with pytest.raises(springbok.RunFileError, match="other.h5"):
        springbok.open_run(other)
    assert issubclass(springbok.RunFileError, OSError)


def test_a_damaged_run_file_or_history_is_a_run_file_error(finished, folder):
    cut = folder / "cut.h5"
    data = finished.read_bytes()
    cut.write_bytes(data[:len(data) // 2])
    with pytest.raises(springbok.RunFileError, match="cut.h5"):
        springbok.open_run(cut)
    orphan = folder / "orphan.h5"
    shutil.copy(finished, orphan)
    history = str(finished).replace(".h5", ".history.h5")
    shutil.move(history, history + ".away")
    try:
        with pytest.raises(springbok.RunFileError, match="history"):
            springbok.open_run(orphan)
    finally:
        shutil.move(history + ".away", history)


def test_files_that_are_not_one_run_are_a_value_error(cli, config, finished, folder):
    with pytest.raises(ValueError, match="no run file given"):
        springbok.open_run([])
    other = folder / "seed2.h5"
    evolve(cli, config, other, "--seed", "2", "--generations", "0")
    with pytest.raises(ValueError, match="hold 2 runs, not one"):
        springbok.open_run([finished, other])
