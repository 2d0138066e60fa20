"""Fixtures of the Python tests: the repository's paths and the `wobble` command line to
compare with (target/release/wobble, built if missing; WOBBLE_BIN overrides)."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
VEHICLES = ROOT / "vehicles"
REFERENCE = ROOT.parent / "shared" / "reference"


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `wobble` binary of this checkout."""
    given = os.environ.get("WOBBLE_BIN")
    if given:
        return Path(given)
    binary = ROOT / "target" / "release" / "wobble"
    if not binary.exists():
        subprocess.run(
            ["cargo", "build", "--release", "--bin", "wobble"], cwd=ROOT, check=True
        )
    return binary


@pytest.fixture(scope="session")
def run(cli):
    """Runs the command line with `args` from the repository root; returns the completed
    process (exit code checked by the caller)."""

    def run_cli(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(cli), *map(str, args)], cwd=ROOT, capture_output=True, text=True
        )

    return run_cli
