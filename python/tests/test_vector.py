"""VectorRaceEnv: N worlds on a thread pool equal N single RaceEnvs, with
Gymnasium's auto-reset (next-step by default, as Gymnasium >= 1.0; same-step
as an option), into one preallocated array; per-env levels; bad indices."""
import numpy as np
import pytest

import traction


@pytest.mark.parametrize("obs_kind", ["state", "pixels"])
def test_same_step_vector_env_equals_single_envs(obs_kind):
    n, steps, seed = 5, 160, 100
    kwargs = dict(level="city", obs=obs_kind, max_steps=60)  # several auto-resets
    vec = traction.VectorRaceEnv(n, threads=2, autoreset_mode="same_step", **kwargs)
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
                assert infos["_final_obs"][i] and infos["_final_info"][i]
                assert np.array_equal(infos["final_obs"][i], o)
                assert infos["final_info"]["state_hash"][i] == info["state_hash"]
                assert infos["final_info"]["steps"][i] == 60
                o, _ = env.reset()  # auto-reset: the generator goes on
            assert np.array_equal(obs[i], o), (t, i)
            assert vec.state_hash(i) == env.state_hash()
    assert resets >= n * 2


def test_next_step_autoreset_as_gymnasium_1():
    n, seed = 3, 7
    vec = traction.VectorRaceEnv(n, max_steps=5, threads=1)
    assert vec.metadata["autoreset_mode"] in ("next_step",) or "NEXT_STEP" in str(vec.metadata["autoreset_mode"])
    single = traction.RaceEnv(max_steps=5)
    vec.reset(seed=seed)
    single.reset(seed=seed)
    a = np.tile(np.array([0.0, 1.0, 0.0], np.float32), (n, 1))
    for t in range(5):
        obs, r, te, tr, infos = vec.step(a)
        o, r0, te0, tr0, info = single.step(a[0])
        assert np.array_equal(obs[0], o) and r[0] == r0
    # The 5th step truncated every env: its obs is the last one, its info the episode's.
    assert tr.all() and not te.any()
    assert infos["_steps"].all() and list(infos["steps"]) == [5] * n
    assert infos["state_hash"][0] == info["state_hash"]
    # The next step resets them (the actions ignored): reward 0, not done, a first obs.
    obs, r, te, tr, infos = vec.step(a)
    o, _ = single.reset()
    assert np.array_equal(obs[0], o) and (r == 0).all() and not (te | tr).any() and infos == {}
    assert vec.info(0)["steps"] == 0


def test_vector_env_spaces_bad_actions_and_indices():
    vec = traction.VectorRaceEnv(3, threads=2)
    assert vec.single_action_space.shape == (3,)
    assert vec.action_space.shape == (3, 3) and vec.observation_space.shape == (3, len(vec.obs_names))
    vec.reset(seed=0)
    for bad in (np.zeros((2, 3), np.float32), np.zeros((3,)), np.zeros((3, 3, 1)), np.zeros((3, 4)),
                np.full((3, 3), np.nan)):
        with pytest.raises(ValueError):
            vec.step(bad)
    with pytest.raises(TypeError):
        vec.step(np.zeros((3, 3), dtype=object))
    obs, r, *_ = vec.step(np.zeros((3, 3), np.float32))
    assert r.shape == (3,) and r.dtype == np.float64
    assert vec.info(0)["steps"] == 1 and vec.info(2)["steps"] == 1
    for bad in (3, 5, -1, 2 ** 70):
        with pytest.raises(IndexError):
            vec.info(bad)
        with pytest.raises(IndexError):
            vec.state_hash(bad)
    with pytest.raises(TypeError):
        vec.info(1.5)


def test_per_env_levels_and_skills():
    city = traction.load_level("city")
    vec = traction.VectorRaceEnv(3, level=[city, "snow", "random"], style="rally", opponents=1,
                                 opponent_skill=[0.2, (0.5, 0.7), 1.0], threads=1)
    vec.reset(seed=4)
    assert [vec.level(i).name for i in range(2)] == [city.name, traction.load_level("snow").name]
    assert vec.level(2).name.startswith("rally ")
    assert vec.info(2)["track_seed"] == traction.RaceEnv(level="random", style="rally").reset(seed=6)[1]["track_seed"]
    with pytest.raises(ValueError):
        traction.VectorRaceEnv(3, level=["city", "snow"])


def test_thread_and_env_counts_bounded():
    for bad in (-1, 65, 10 ** 6, 2 ** 40):
        with pytest.raises(ValueError):
            traction.VectorRaceEnv(2, threads=bad)
    for bad in (0, -1, 10 ** 6, 2 ** 63):
        with pytest.raises(ValueError):
            traction.VectorRaceEnv(bad)
    assert 1 <= traction.default_env_threads() <= 64
    assert traction.VectorRaceEnv(2).threads == traction.default_env_threads()
