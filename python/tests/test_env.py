"""RaceEnv: spaces, shapes and dtypes, determinism by seed, the reward."""
import math

import numpy as np
import pytest

import traction
from traction.env import make


def scripted(obs, names):
    """Steer toward the next checkpoint at a modest speed, away from walls the
    range finders see close (no learning)."""
    i = names.index("checkpoint_cos")
    angle = math.atan2(obs[i + 1], obs[i])  # + to the left
    rays = obs[names.index("ray_m_0"):names.index("ray_m_0") + 9]  # from the car's right to its left
    right, ahead, left = rays[:3].min(), rays[3:6].min(), rays[6:].min()
    steer = -2.5 * angle  # steer -1 is full left
    if ahead < 25.0:  # a wall ahead: turn to the side with more room
        steer += (1.0 if rays[:4].mean() > rays[5:].mean() else -1.0) * (25.0 - ahead) / 10.0
    steer += 0.3 * (max(0.0, 4.0 - left) - max(0.0, 4.0 - right))
    speed = obs[names.index("speed_mps")]
    limit = 8.0 if ahead < 20.0 else 14.0
    gas = 0.6 if speed < limit else 0.0
    brake = 0.4 if speed > limit + 3.0 else 0.0
    return np.array([float(np.clip(steer, -1.0, 1.0)), gas, brake], dtype=np.float32)


def test_state_observation_shape_and_dtype():
    env = traction.RaceEnv(level="city", vehicle="buggy", obs="state")
    assert env.action_space.shape == (3,) and env.action_space.dtype == np.float32
    assert list(env.action_space.low) == [-1, 0, 0] and list(env.action_space.high) == [1, 1, 1]
    obs, info = env.reset(seed=0)
    assert obs.shape == env.observation_space.shape == (len(env.obs_names),)
    assert obs.dtype == np.float32
    assert env.observation_space.contains(obs)
    assert {"state_hash", "lap_times", "surfaces", "progress_m"} <= set(info)
    assert len(info["state_hash"]) == 16 and info["surfaces"] == ["asphalt"] * 4
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert obs.dtype == np.float32 and isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    names = env.obs_names
    assert names[:3] == ["speed_mps", "yaw_rate_rad_s", "body_slip_rad"]
    assert sum(n.startswith("ray_m_") for n in names) == 9
    assert all(0 < obs[names.index(f"ray_m_{k}")] <= 50 for k in range(9))
    assert obs[names.index("mu_fl")] == pytest.approx(0.85)  # asphalt


def test_pixel_observation_shape_and_dtype():
    env = make("city", obs="pixels")
    obs, _ = env.reset(seed=0)
    assert obs.shape == env.observation_space.shape == (96, 96, 3)
    assert obs.dtype == np.uint8
    # The car is drawn in the middle (car-centred), white: apart from the road,
    # the verge and the walls in grayscale too.
    centre = obs[44:52, 44:52].reshape(-1, 3).astype(int)
    assert (centre == 255).all(axis=1).sum() >= 10
    obs2, *_ = env.step([0.0, 1.0, 0.0])
    assert obs2.shape == (96, 96, 3) and obs2.dtype == np.uint8


def test_handbrake_adds_an_action():
    env = traction.RaceEnv(handbrake=True)
    assert env.action_space.shape == (4,)
    env.reset(seed=1)
    env.step(np.array([0.0, 1.0, 0.0, 1.0], dtype=np.float32))
    with pytest.raises(ValueError):
        env.step([0.0, 1.0, 0.0])


def run_episode(env, seed, actions):
    obs, info = env.reset(seed=seed)
    trace = [obs]
    rewards = []
    for a in actions:
        obs, r, te, tr, info = env.step(a)
        trace.append(obs)
        rewards.append(r)
        if te or tr:
            break
    return np.array(trace), rewards, info["state_hash"]


@pytest.mark.parametrize("obs_kind", ["state", "pixels"])
def test_a_seed_gives_the_same_episode(obs_kind):
    actions = np.random.default_rng(5).uniform([-1, 0, 0], [1, 1, 1], size=(300, 3)).astype(np.float32)
    a = run_episode(traction.RaceEnv(obs=obs_kind, opponents=1), 42, actions)
    b = run_episode(traction.RaceEnv(obs=obs_kind, opponents=1), 42, actions)
    assert np.array_equal(a[0], b[0]) and a[1] == b[1] and a[2] == b[2]
    c = run_episode(traction.RaceEnv(obs=obs_kind, opponents=1), 43, actions)
    assert not np.array_equal(a[0][0], c[0][0])  # another seed, another start


def test_reset_without_seed_goes_on_with_the_generator():
    env = traction.RaceEnv()
    first, _ = env.reset(seed=7)
    second, _ = env.reset()
    assert not np.array_equal(first, second)
    again, _ = env.reset(seed=7)
    assert np.array_equal(first, again)


def test_scripted_policy_beats_random():
    env = traction.RaceEnv(max_steps=900)
    names = env.obs_names
    rng = np.random.default_rng(0)

    def total(policy, seed):
        obs, _ = env.reset(seed=seed)
        r_sum = 0.0
        for _ in range(900):
            obs, r, te, tr, info = env.step(policy(obs))
            r_sum += r
            if te or tr:
                break
        return r_sum, info

    scripted_reward, info = total(lambda o: scripted(o, names), 1)
    random_reward, _ = total(lambda o: rng.uniform([-1, 0, 0], [1, 1, 1]).astype(np.float32), 1)
    assert info["next_checkpoint"] >= 1 and info["progress_m"] > 150
    assert scripted_reward > random_reward + 100


def test_reward_terms_are_configurable():
    # time_cost is per simulated second: the same task at any ticks_per_step.
    for ticks in (1, 4):
        env = traction.RaceEnv(time_cost=1.0, progress_weight=0.0, wall_penalty=0.0, randomize_start=False,
                               ticks_per_step=ticks)
        env.reset(seed=0)
        _, r, *_ = env.step([0, 1, 0])
        assert r == pytest.approx(-ticks / 60.0)
    with pytest.raises(TypeError):
        traction.RaceEnv(no_such_option=1)
    with pytest.raises(ValueError):
        traction.RaceEnv(obs="voxels")


def test_wall_contact_costs():
    env = traction.RaceEnv(randomize_start=False, time_cost=0.0, progress_weight=0.0, max_steps=400)
    env.reset(seed=0)
    hits = 0
    for _ in range(400):
        _, r, te, tr, info = env.step([1.0, 1.0, 0.0])  # full right: into the outer wall
        if r < 0:
            hits += 1
        if te or tr:
            break
    assert info["wall_hits"] >= 1 and hits >= 1


def test_laps_terminate_and_record_lap_times():
    env = traction.RaceEnv(laps=1, max_steps=8000)
    names = env.obs_names
    obs, _ = env.reset(seed=3)
    for _ in range(8000):
        obs, r, te, tr, info = env.step(scripted(obs, names))
        if te or tr:
            break
    assert te and not tr
    assert info["laps"] == 1 and len(info["lap_times"]) == 1 and 40 < info["lap_times"][0] < 130
    assert 0.95 < obs[names.index("progress_laps")] < 1.1 and info["progress_m"] > 1000
