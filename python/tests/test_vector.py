"""VectorRaceEnv: N worlds on a thread pool equal N single RaceEnvs, with
Gymnasium's same-step auto-reset, into one preallocated array."""
import numpy as np
import pytest

import traction


@pytest.mark.parametrize("obs_kind", ["state", "pixels"])
def test_vector_env_equals_single_envs(obs_kind):
    n, steps, seed = 5, 160, 100
    kwargs = dict(level="city", obs=obs_kind, max_steps=60)  # several auto-resets
    vec = traction.VectorRaceEnv(n, threads=2, **kwargs)
    singles = [traction.RaceEnv(**kwargs) for _ in range(n)]
    actions = np.random.default_rng(1).uniform([-1, 0, 0], [1, 1, 1], size=(steps, n, 3)).astype(np.float32)

    obs, _ = vec.reset(seed=seed)
    assert obs.shape == (n,) + singles[0].observation_space.shape
    assert obs.dtype == singles[0].observation_space.dtype
    buffer = obs
    single_obs = [env.reset(seed=seed + i)[0] for i, env in enumerate(singles)]
    assert np.array_equal(obs, np.stack(single_obs))
    resets = 0
    for t in range(steps):
        obs, rewards, terminated, truncated, infos = vec.step(actions[t])
        assert obs is buffer  # written in place, no copy per env
        for i, env in enumerate(singles):
            o, r, te, tr, info = env.step(actions[t, i])
            assert r == rewards[i] and te == terminated[i] and tr == truncated[i]
            if te or tr:
                resets += 1
                assert infos["_final_observation"][i]
                assert np.array_equal(infos["final_observation"][i], o)
                o, _ = env.reset()  # auto-reset: the generator goes on
            assert np.array_equal(obs[i], o), (t, i)
            assert vec.state_hash(i) == env.state_hash()
    assert resets >= n * 2


def test_vector_env_spaces_and_bad_actions():
    vec = traction.VectorRaceEnv(3, threads=2)
    assert vec.single_action_space.shape == (3,)
    assert vec.action_space.shape == (3, 3) and vec.observation_space.shape == (3, len(vec.obs_names))
    vec.reset(seed=0)
    with pytest.raises(ValueError):
        vec.step(np.zeros((2, 3), np.float32))
    obs, r, *_ = vec.step(np.zeros((3, 3), np.float32))
    assert r.shape == (3,) and r.dtype == np.float64
    assert vec.info(0)["steps"] == 1
