"""Batch runs on Dask: a LocalCluster on the loopback (bounded: two workers,
a few replays, timeouts) gives what the CLI gives; the command's lines and
exit status; a parameter sweep."""
import json
import os
import subprocess
import sys

import pytest

import traction
from conftest import BUNDLED_REPLAYS, SOURCE_DIR, cli_summary

distributed = pytest.importorskip("distributed", reason="python3-distributed is not installed")


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      host="127.0.0.1") as cluster, Client(cluster, timeout="60s") as c:
        yield c


def test_sweep_equals_the_cli(client, cli, tmp_path):
    replays = BUNDLED_REPLAYS + ["tests/replays/city_brake.json"]
    rows = traction.sweep.run(replays, client)
    assert [r["replay"] for r in rows] == replays  # input order
    for r in rows:
        theirs = cli_summary(cli, r["replay"], tmp_path)
        assert r["state_hash"] == theirs["state_hash"]
        assert r["summary"] == theirs
        assert r["expect"] == "pass"


def test_braking_sweep_on_the_cluster(client):
    mus = [0.6, 0.9, 1.2]
    points = traction.sweep.braking_sweep(mus, client)
    assert [p["peak_mu"] for p in points] == mus
    distances = [p["distance_m"] for p in points]
    assert distances[0] > distances[1] > distances[2] > 10
    # Each point as it runs here.
    assert points[1] == traction.sweep.braking_distance(0.9)


def test_the_command_writes_a_line_per_replay(tmp_path):
    bad = tmp_path / "wrong_hash.json"
    bad.write_text(json.dumps({
        "format": "traction-replay", "version": 1, "level": "city", "tick_hz": 60, "ticks": 30,
        "expect": {"state_hash": "0000000000000000"},
        "cars": [{"vehicle": "buggy", "spawn": 0, "inputs": [{"tick": 0, "throttle": 1.0}]}]}))
    out = tmp_path / "out.jsonl"
    env = dict(os.environ)
    replays = [BUNDLED_REPLAYS[0], str(bad)]
    p = subprocess.run([sys.executable, "-m", "traction.sweep", "--local", "2", "--out", str(out), *replays],
                       cwd=SOURCE_DIR, env=env, timeout=120, capture_output=True, text=True)
    assert p.returncode == 1, p.stderr
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["replay"] for r in rows] == replays
    assert [r["expect"] for r in rows] == ["pass", "fail"]
    assert rows[0]["state_hash"] == traction.run_replay(BUNDLED_REPLAYS[0])["state_hash"]


def test_the_sweep_plot(tmp_path):
    points = [traction.sweep.braking_distance(mu) for mu in (0.8, 1.2)]
    png = tmp_path / "braking.png"
    traction.sweep.plot_braking(points, str(png))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
