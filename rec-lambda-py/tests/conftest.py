"""Shared helpers of the rec_lambda tests."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def cli_binary():
    """The rec-lambda CLI to compare with: $REC_LAMBDA_CLI, else one cargo built in target/, else None."""
    env = os.environ.get("REC_LAMBDA_CLI")
    if env:
        return env
    for profile in ("release", "debug"):
        for target in (os.environ.get("CARGO_TARGET_DIR"), str(REPO / "target")):
            if target and (Path(target) / profile / "rec-lambda").exists():
                return str(Path(target) / profile / "rec-lambda")
    return shutil.which("rec-lambda")


@pytest.fixture
def cli():
    binary = cli_binary()
    if binary is None:
        if os.environ.get("CI"):
            pytest.fail("CI must build the rec-lambda CLI first (cargo build --bin rec-lambda) or set REC_LAMBDA_CLI")
        pytest.skip("no rec-lambda CLI built: cargo build --bin rec-lambda, or set REC_LAMBDA_CLI")

    def run(*args):
        return subprocess.run([binary, *map(str, args)], check=True, capture_output=True, text=True)

    return run
