"""The RaceEnv loop, training nothing: a scripted driver that steers toward
the next checkpoint, then N environments at once.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/race_loop.py
"""
import math

import numpy as np

import traction

env = traction.env.make("city", obs="state", max_steps=1500)
names = env.obs_names
obs, info = env.reset(seed=0)
total = 0.0
for step in range(1500):
    i = names.index("checkpoint_cos")
    angle = math.atan2(obs[i + 1], obs[i])               # + means the checkpoint is to the left
    rays = obs[names.index("ray_m_0"):names.index("ray_m_0") + 9]  # range finders, right to left, m
    ahead = rays[3:6].min()
    steer = -2.5 * angle                                 # steer -1 is full left (CarRacing's sign)
    if ahead < 25:                                       # a wall ahead: turn to where there is room
        steer += (1 if rays[:4].mean() > rays[5:].mean() else -1) * (25 - ahead) / 10
    steer = float(np.clip(steer, -1, 1))
    gas = 0.6 if obs[names.index("speed_mps")] < (8 if ahead < 20 else 14) else 0.0
    obs, reward, terminated, truncated, info = env.step(np.array([steer, gas, 0.0], np.float32))
    total += reward
    if terminated or truncated:
        break
print(f"one env: {info['steps']} steps, {info['progress_m']:.0f} m along the lap, reward {total:.1f}, "
      f"next checkpoint {info['next_checkpoint']}, state hash {info['state_hash']}")

# Eight at once, stepped in C++ on a thread pool; finished ones reset themselves.
vec = traction.VectorRaceEnv(8, level="city", max_steps=300)
obs, _ = vec.reset(seed=0)
rng = np.random.default_rng(0)
returns = np.zeros(vec.num_envs)
for _ in range(600):
    actions = rng.uniform([-1, 0, 0], [1, 1, 1], size=(vec.num_envs, 3)).astype(np.float32)
    obs, rewards, terminated, truncated, infos = vec.step(actions)
    returns += rewards
print(f"8 envs, random actions: mean return over 600 steps {returns.mean():.1f}; obs {obs.shape} {obs.dtype}")

# What the pixel observation looks like.
pix = traction.env.make("city", obs="pixels")
frame, _ = pix.reset(seed=0)
for _ in range(120):
    frame, *_ = pix.step([0.0, 1.0, 0.0])
traction.save_png(np.kron(frame, np.ones((3, 3, 1), np.uint8)), "race_loop_pixels.png")
print("pixels: race_loop_pixels.png (96x96 shown 3x)")
