"""What every test of the Python module shares: the command line it compares
with, the source tree's scenes and configs, and the module itself."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("SPRINGBOK_SOURCE", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("SPRINGBOK_BINARY", str(SOURCE / "build" / "springbok"))


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture(scope="session")
def cli():
    """Runs `springbok ARGS...`; returns the CompletedProcess (text)."""
    def run(*args, check=True, env=None):
        return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, check=check,
                              env={**os.environ, **(env or {})})
    return run
