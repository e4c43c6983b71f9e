"""RL v2 (issue 33): a new track for every seed, and the conventions an RL user
expects of CarRacing: generated tracks, reverse off a wall, the expert, the
time limit, discrete actions, pickling, checked seeds, actions and render
modes, tight bounds, domain randomisation, the pixels' HUD and colours."""
import concurrent.futures
import hashlib
import math
import os
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import traction
from conftest import CLI_ENV
from traction.env import ENV_IDS, make

STYLES = ("circuit", "rally", "city")
# 30 seeds a style; fewer in the sanitizer build (TRACTION_TEST_SEEDS), where ASan slows the AI laps.
SEEDS = range(int(os.environ.get("TRACTION_TEST_SEEDS", "30")))


@pytest.fixture(scope="module")
def generated():
    return {(st, s): traction.generate_level(s, st) for st in STYLES for s in SEEDS}


def test_generated_tracks_pass_check_strict_and_are_all_different(generated, cli, tmp_path):
    texts = {k: lv.to_json() for k, lv in generated.items()}
    assert len(set(texts.values())) == len(texts)
    files = []
    for (st, s), text in texts.items():
        f = tmp_path / f"{st}_{s}.json"
        f.write_text(text)
        files.append(str(f))
    r = subprocess.run([cli, "check", "--strict", "--quiet", *files], capture_output=True, text=True, timeout=120,
                       env=CLI_ENV)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "warning" not in r.stdout + r.stderr


def test_the_ai_laps_every_generated_track(generated):
    buggy = traction.load_vehicle("buggy")
    # Two at a time: ai_lap releases the GIL.
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        laps = dict(zip(generated, pool.map(lambda lv: traction.ai_lap(lv, buggy, 300.0), generated.values())))
    missed = [k for k, t in laps.items() if t is None]
    assert not missed, missed
    assert all(30.0 < t < 200.0 for t in laps.values()), laps


def test_same_seed_same_bytes_in_two_processes_and_as_the_cli_writes(cli):
    code = ("import hashlib, traction; print(' '.join(hashlib.sha256(traction.generate_level(s, st).to_json()"
            ".encode()).hexdigest()[:16] for st in ('circuit', 'rally', 'city') for s in (0, 5, 2**64 - 1)))")
    other = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                           env=dict(os.environ), timeout=120).stdout.split()
    here = [hashlib.sha256(traction.generate_level(s, st).to_json().encode()).hexdigest()[:16]
            for st in STYLES for s in (0, 5, 2 ** 64 - 1)]
    assert other == here
    out = subprocess.run([cli, "generate", "--seed", "5", "--style", "rally", "--out", "-"], capture_output=True,
                         check=True, timeout=60, env=CLI_ENV).stdout.decode()
    assert out == traction.generate_level(5, "rally").to_json()


def test_a_random_level_per_seed_and_reset_options():
    env = traction.RaceEnv(level="random", style="city")
    assert env.level is None and env.max_steps == 0
    _, info = env.reset(seed=11)
    first = env.level.to_json()
    assert info["level"].startswith("city ") and isinstance(info["track_seed"], int)
    _, info2 = env.reset(seed=11)
    assert env.level.to_json() == first and info2["state_hash"] == info["state_hash"]
    env.reset(seed=12)
    assert env.level.to_json() != first
    env.reset(seed=0, options={"seed": 5})
    assert env.level.to_json() == traction.generate_level(5, "city").to_json()
    env.reset(options={"level": "snow"})
    assert env.level.name == traction.load_level("snow").name
    env.reset(options={"level": "random", "seed": 5})
    assert env.level.to_json() == traction.generate_level(5, "city").to_json()
    with pytest.raises(ValueError):
        env.reset(options={"bogus": 1})
    with pytest.raises(ValueError):
        env.reset(options={"seed": -1})


def test_braking_at_a_standstill_backs_off_a_wall():
    env = traction.RaceEnv(level="city", randomize_start=False, max_steps=5000)
    obs, info = env.reset(seed=0)
    names = env.obs_names
    # Full right lock and throttle: into the outer wall, until pinned there.
    for _ in range(600):
        obs, r, te, tr, info = env.step([1.0, 1.0, 0.0])
        if info["wall_hits"] and info["speed_mps"] < 0.3:
            break
    for _ in range(60):  # held against it
        obs, r, te, tr, info = env.step([1.0, 1.0, 0.0])
    assert info["wall_hits"] >= 1 and info["speed_mps"] < 1.0
    pinned = np.array(env.state().position)
    for _ in range(240):  # 4 s of brake alone
        obs, r, te, tr, info = env.step([0.0, 0.0, 1.0])
    assert info["reversing"]
    assert np.linalg.norm(np.array(env.state().position) - pinned) >= 2.0
    assert env.state().gear == -1
    # The gas takes it forward again.
    for _ in range(120):
        obs, r, te, tr, info = env.step([0.0, 1.0, 0.0])
    assert not info["reversing"] and env.state().gear >= 1 and env.state().local_velocity[0] > 1.0


def test_the_expert_laps_the_city_within_the_default_episode():
    env = traction.RaceEnv(level="city")
    env.reset(seed=0)
    # Twice the lap at the level's predicted pace along its driving line.
    assert env.max_steps == math.ceil(2 * env._core.pace_s * 60)
    steps = 0
    while True:
        _, r, te, tr, info = env.step(env.expert_action())
        steps += 1
        if te or tr:
            break
    assert te and not tr and info["laps"] == 1
    assert steps < env.max_steps and 45.0 < info["lap_times"][0] < 70.0


def test_discrete_actions_as_car_racing():
    env = traction.RaceEnv(continuous=False, randomize_start=False)
    assert env.action_space.n == 5
    assert traction.RaceEnv(continuous=False, discrete_reverse=True).action_space.n == 6
    env.reset(seed=0)
    for _ in range(60):
        _, _, _, _, info = env.step(3)  # gas
    assert info["speed_mps"] > 3.0
    for bad in (5, -1, 2.5, np.array([1, 2])):
        with pytest.raises(ValueError):
            env.step(bad)
    env.step(np.int64(4))
    assert isinstance(env.expert_action(), int)


def test_envs_pickle_as_their_configuration():
    city = traction.load_level("city")
    env = traction.RaceEnv(level=city, laps=2, opponents=1, time_cost=1.5)
    copy = pickle.loads(pickle.dumps(env))
    assert copy.config.laps == 2 and copy.config.time_cost == 1.5 and copy.config.opponents == 1
    o1, i1 = env.reset(seed=3)
    o2, i2 = copy.reset(seed=3)
    assert np.array_equal(o1, o2) and i1["state_hash"] == i2["state_hash"]
    vec = traction.VectorRaceEnv(2, level=["city", "random"], threads=1)
    vcopy = pickle.loads(pickle.dumps(vec))
    a, _ = vec.reset(seed=1)
    b, _ = vcopy.reset(seed=1)
    assert np.array_equal(a, b) and vcopy.num_envs == 2


def test_seeds_are_non_negative_ints_below_2_64():
    env = traction.RaceEnv()
    for bad in (-1, 2 ** 64, 2 ** 100):
        with pytest.raises(ValueError):
            env.reset(seed=bad)
    for bad in (1.5, "x", float("nan"), True, [1]):
        with pytest.raises(TypeError):
            env.reset(seed=bad)
    a = env.reset(seed=2 ** 64 - 1)[1]["state_hash"]
    assert env.reset(seed=np.uint64(2 ** 64 - 1))[1]["state_hash"] == a
    assert env.reset(seed=0)[1]["state_hash"] != a
    vec = traction.VectorRaceEnv(3, threads=1)
    with pytest.raises(ValueError):
        vec.reset(seed=2 ** 64 - 2)  # env 2 would need 2**64


def test_actions_are_shape_and_type_checked():
    env = traction.RaceEnv()
    env.reset(seed=0)
    for bad in (np.zeros((3, 3)), [], [0.1, 0.2], [0.1, 0.2, 0.3, 0.4], [[0, 1, 0]], [np.nan, 1, 0], [np.inf, 1, 0]):
        with pytest.raises(ValueError):
            env.step(bad)
    for bad in (None, ["a", "b", "c"], np.array([1j, 2, 3]), np.array([object(), 1, 2], dtype=object)):
        with pytest.raises(TypeError):
            env.step(bad)
    env.step(np.array([0.1, 1, 0], dtype=np.float16))
    env.step(np.zeros((3, 5))[:, 2])  # not contiguous: copied


def test_render_modes_checked_and_rgb_array_for_state_observations(monkeypatch):
    with pytest.raises(ValueError):
        traction.RaceEnv(render_mode="bogus")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(RuntimeError, match="needs a display"):
        traction.RaceEnv(render_mode="human")
    assert traction.RaceEnv().render() is None
    env = traction.RaceEnv(render_mode="rgb_array", render_width=320, render_height=200)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (200, 320, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 8  # a picture, not a blank
    assert (frame == 255).all(axis=2).sum() > 50  # the agent's car, white, in the chase camera


def test_observations_stay_within_tight_bounds():
    env = traction.RaceEnv(level="random", style="rally", max_steps=400)
    space = env.observation_space
    assert np.isfinite(space.low).all() and np.isfinite(space.high).all()
    rng = np.random.default_rng(0)
    obs, _ = env.reset(seed=1)
    assert space.contains(obs)
    for _ in range(400):
        obs, r, te, tr, _ = env.step(rng.uniform([-1, 0, 0], [1, 1, 1]).astype(np.float32))
        assert space.contains(obs)
        if te or tr:
            break


def test_domain_randomisation_by_the_seed():
    env = traction.RaceEnv(domain_randomize=True, randomize_start=False)
    mu = env.obs_names.index("mu_fl")
    a = env.reset(seed=1)[0][mu]
    b = env.reset(seed=2)[0][mu]
    assert env.reset(seed=1)[0][mu] == a and a != b and a != pytest.approx(0.85)
    masses = set()
    for s in range(3):
        env.reset(seed=s)
        for _ in range(30):
            env.step([0, 1, 0])
        masses.add(round(env.state().speed_mps, 6))
    assert len(masses) == 3  # mass and power differ: so does the speed after 0.5 s
    with pytest.raises(ValueError):
        traction.RaceEnv(randomize_grip=1.5)


def test_stuck_terminates_when_asked():
    env = traction.RaceEnv(stuck_seconds=2.0)
    env.reset(seed=0)
    for k in range(1, 200):
        _, _, te, tr, info = env.step([0, 0, 0])
        if te:
            break
    assert te and info["stuck"] and k == 120


def test_pixels_hud_strip_the_car_low_and_apart_in_grayscale():
    env = traction.RaceEnv(obs="pixels", pixel_hud=True, pixel_car_y=0.75, randomize_start=False)
    env.reset(seed=0)
    for _ in range(90):
        obs, *_ = env.step([0, 1, 0])
    strip = obs[84:]
    assert (strip.sum(axis=2) == 0).mean() > 0.6  # black, as CarRacing's
    assert ((strip == 255).all(axis=2)).sum() >= 2  # the speed bar (white), 1 px of 10 per 5 m/s
    white = (obs[:84] == 255).all(axis=2)
    rows = np.flatnonzero(white.any(axis=1))
    assert 62 <= rows.mean() <= 80  # the car low in the picture, most of it ahead
    gray = obs[:84].astype(float) @ [0.299, 0.587, 0.114]
    assert (np.abs(gray[~white] - 255) > 15).all()  # nothing else near the car's gray


def test_ids_and_make():
    assert {"traction/City-v0", "traction/Random-v0"} <= set(ENV_IDS)
    env = make("traction/Random-v0")
    env.reset(seed=0)
    assert env.level.name.startswith("circuit ")
    with pytest.raises(ValueError):
        make("traction/Nope-v0")


def test_step_after_close_is_an_error():
    env = traction.RaceEnv()
    env.reset(seed=0)
    env.close()
    env.close()
    for call in (lambda: env.step([0, 1, 0]), lambda: env.reset(seed=1), env.render):
        with pytest.raises(RuntimeError, match="after close"):
            call()
    vec = traction.VectorRaceEnv(2, threads=1)
    vec.reset(seed=0)
    vec.close()
    with pytest.raises(RuntimeError, match="after close"):
        vec.step(np.zeros((2, 3), np.float32))


def test_gymnasium_check_env_passes_when_gymnasium_is_there():
    gym = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env

    check_env(traction.RaceEnv(level="city"), skip_render_check=True)
    check_env(traction.RaceEnv(level="random", style="city", continuous=False), skip_render_check=True)
    env = gym.make("traction/City-v0")
    env.reset(seed=0)
    assert isinstance(traction.VectorRaceEnv(2, threads=1), gym.vector.VectorEnv)
