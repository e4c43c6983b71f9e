"""Shared fixtures: the source tree, the CLI (TRACTION_CLI, set by ctest), and
the CLI's summary of a replay for comparing with traction.run_replay."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("TRACTION_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BUNDLED_REPLAYS = sorted(str(p.relative_to(SOURCE_DIR)) for p in (SOURCE_DIR / "levels" / "replays").glob("*.json"))


# The environment for the traction command: without the sanitizer build's
# preloaded ASan runtime, which its own (static) one must not meet.
CLI_ENV = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}


@pytest.fixture(autouse=True)
def _in_source_dir(monkeypatch):
    monkeypatch.chdir(SOURCE_DIR)


@pytest.fixture(scope="session")
def cli():
    exe = os.environ.get("TRACTION_CLI")
    if not exe or not Path(exe).exists():
        pytest.skip("TRACTION_CLI is not set to the traction command (ctest sets it)")
    return exe


def cli_summary(cli, replay, tmp_path):
    """What `traction run REPLAY --summary OUT` writes, as a dict."""
    out = Path(tmp_path) / (Path(replay).stem + ".summary.json")
    subprocess.run([cli, "run", replay, "--quiet", "--summary", str(out)], cwd=SOURCE_DIR, check=False,
                   stdout=subprocess.DEVNULL, timeout=120, env=CLI_ENV)
    return json.loads(out.read_text())
