"""Small evolution runs for the genome and run-file tests: a copy of one of
launch/configs/ with fewer generations, islands and members (and, where
asked, shorter fitness phases), evolved by the command line."""
import re
import subprocess
from pathlib import Path


def small_config(source, folder, name, *, generations=2, islands=2, population=6, settle=None, duration=None,
                 replace=(), copy=None):
    """launch/configs/NAME copied into FOLDER (as COPY, else NAME) with the
    [run] and [fitness] values given; its body.scene made absolute. Returns
    the copy's path."""
    text = (Path(source) / "launch" / "configs" / name).read_text()
    values = {"generations": generations, "islands": islands, "population": population, "settle": settle,
              "duration": duration}
    for key, value in values.items():
        if value is not None:
            text, n = re.subn(rf"(?m)^{key} = [^#\n]*", f"{key} = {value}   ", text, count=1)
            assert n == 1, f"{name} has no {key}"
    text = text.replace('scene = "../../scenes/', f'scene = "{Path(source) / "scenes"}/')
    for old, new in replace:
        assert old in text, f"{name} has no {old!r}"
        text = text.replace(old, new)
    path = Path(folder) / (copy or name)
    path.write_text(text)
    return path


def evolve(cli, config, out, *args):
    """`springbok evolve --config CONFIG --out OUT ARGS...`, which must succeed."""
    done = cli("evolve", "--config", config, "--out", out, "--threads", "1", *args, check=False)
    assert done.returncode == 0, done.stderr
    return done


def start_evolve(binary, config, out, *args):
    """The same, in the background: the Popen."""
    return subprocess.Popen([binary, "evolve", "--config", str(config), "--out", str(out), "--threads", "1",
                             *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
