"""Shared fixtures: the exported FMUs, built once per test session."""
import subprocess
import sys

import pytest


@pytest.fixture(scope="session")
def fmu_dir(tmp_path_factory):
    """Folder with every FMU of the default build (Waves.fmu with 56 query points).

    Built by ``moorcosim build-fmus`` in a child process: a test that ran an FMU in this process
    has put the FMU's bundled pythonfmu (without binaries) first on sys.path.
    """
    out = tmp_path_factory.mktemp("fmus")
    subprocess.run([sys.executable, "-m", "moorcosim.orchestrator.cli", "build-fmus", "--out", str(out)], check=True,
                   capture_output=True)
    return out
