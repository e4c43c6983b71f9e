"""Gymnasium-style racing environments on traction's levels (docs/python.md).

``RaceEnv`` follows Gymnasium's ``Env`` API (``reset(seed=None, options=None) ->
(obs, info)``, ``step(action) -> (obs, reward, terminated, truncated, info)``)
without needing gymnasium: when gymnasium is importable it subclasses
``gymnasium.Env`` and its spaces are ``gymnasium.spaces.Box``; otherwise they
are the small ``Box`` below (shape, dtype, low, high, ``sample()``,
``contains()``).

Actions are CarRacing-v3's continuous ones: float32 ``[steer -1..1 (full
left..full right), gas 0..1, brake 0..1]``, and ``handbrake 0..1`` fourth with
``handbrake=True``.

Observations:

* ``obs="state"``: a float32 vector, ``RaceEnv.obs_names`` names each entry:
  speed (m/s), yaw rate (rad/s, + counter-clockwise), body slip angle (rad),
  front wheels' steering angle (rad), the four wheel speeds omega*r (m/s; FL,
  FR, RL, RR), the peak adhesion mu under each wheel, ``num_rays`` range
  finders (m, from the body's edge to the first wall, obstacle, prop or car,
  ``ray_length_m`` when none; spread over ``ray_fov_deg`` from the car's right
  to its left), the next checkpoint's direction in the car's frame (cos, sin)
  and distance (m), and progress (laps along the lap's line, fractional).
* ``obs="pixels"``: 96x96x3 uint8 from the offscreen renderer, centred on the
  car and turned heading-up (the car drives up the picture), ``pixel_view_m``
  metres across.

Reward per step: ``progress_weight`` x metres gained along the lap's line
(the level's driving line, else its checkpoints; going backwards costs) minus
``time_cost`` minus ``wall_penalty`` for each impact with a wall or obstacle
that began in the step. Defaults 1.0, 0.05, 5.0. An episode terminates after
``laps`` laps (or when the car's state went non-finite) and is truncated after
``max_steps`` steps. ``info`` carries ``state_hash`` (as the CLI prints it),
``lap_times`` (s), ``surfaces`` (under each wheel), ``progress_m``, ``laps``,
``next_checkpoint``, ``steps``, ``wall_hits``, ``episode_reward``,
``speed_mps``.

Seeds give identical episodes: the seed decides the randomised start (up to
``start_jitter_m`` along and across the spawn, ``start_jitter_rad`` of
heading) and the opponents' skill and line; ``reset()`` without a seed goes on
with the generator.
"""
from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _traction

try:  # Gymnasium's API when it is there; the same shapes and dtypes without.
    import gymnasium as _gym  # type: ignore
    from gymnasium import spaces as _spaces  # type: ignore

    _EnvBase: Any = _gym.Env
except ImportError:  # pragma: no cover - gymnasium is optional
    _gym = None
    _spaces = None
    _EnvBase = object


class Box:
    """A box of shape ``shape`` and dtype ``dtype`` between ``low`` and ``high``
    (what ``gymnasium.spaces.Box`` says, for when gymnasium is not installed)."""

    def __init__(self, low: Any, high: Any, shape: Tuple[int, ...], dtype: Any, seed: Optional[int] = None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed: Optional[int] = None) -> None:
        self._rng = np.random.default_rng(seed)

    def sample(self) -> np.ndarray:
        if self.dtype.kind in "ui":
            return self._rng.integers(self.low, self.high, endpoint=True, dtype=self.dtype)
        lo = np.maximum(self.low, -1e6)
        hi = np.minimum(self.high, 1e6)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x: Any) -> bool:
        a = np.asarray(x)
        return a.shape == self.shape and bool(np.all(a >= self.low)) and bool(np.all(a <= self.high))

    def __repr__(self) -> str:
        return f"Box({self.shape}, {self.dtype})"


def _box(low: Any, high: Any, shape: Tuple[int, ...], dtype: Any) -> Any:
    if _spaces is not None:
        return _spaces.Box(low=low, high=high, shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


LevelLike = Union[str, "_traction.Level"]
VehicleLike = Union[str, "_traction.Vehicle"]

_OPTIONS = (
    "ticks_per_step", "tick_hz", "num_rays", "ray_fov_deg", "ray_length_m", "randomize_start",
    "start_jitter_m", "start_jitter_rad", "progress_weight", "time_cost", "wall_penalty", "pixel_size",
    "pixel_view_m",
)


def _config(level: LevelLike, vehicle: VehicleLike, obs: str, laps: int, max_steps: int, opponents: int,
            handbrake: bool, options: Dict[str, Any]) -> "_traction.EnvConfig":
    if obs not in ("state", "pixels"):
        raise ValueError(f"obs must be 'state' or 'pixels', got {obs!r}")
    lv = level if isinstance(level, _traction.Level) else _traction.load_level(level)
    ve = vehicle if isinstance(vehicle, _traction.Vehicle) else _traction.load_vehicle(vehicle)
    c = _traction.EnvConfig(lv, ve)
    c.pixels = obs == "pixels"
    c.laps = int(laps)
    c.max_steps = int(max_steps)
    c.opponents = int(opponents)
    c.handbrake = bool(handbrake)
    for k, v in options.items():
        if k not in _OPTIONS:
            raise TypeError(f"unknown RaceEnv option {k!r} (one of {', '.join(_OPTIONS)})")
        setattr(c, k, v)
    return c


def _spaces_for(c: "_traction.EnvConfig") -> Tuple[Any, Any]:
    n_act = 4 if c.handbrake else 3
    low = np.array([-1.0, 0.0, 0.0, 0.0][:n_act], dtype=np.float32)
    high = np.ones(n_act, dtype=np.float32)
    action_space = _box(low, high, (n_act,), np.float32)
    if c.pixels:
        observation_space = _box(0, 255, (c.pixel_size, c.pixel_size, 3), np.uint8)
    else:
        n = len(c.obs_names())
        observation_space = _box(-np.inf, np.inf, (n,), np.float32)
    return observation_space, action_space


class RaceEnv(_EnvBase):
    """One car racing round a traction level (module docstring: actions,
    observations, reward).

    ``RaceEnv(level="city", vehicle="buggy", obs="state"|"pixels", laps=1,
    max_steps=3000, opponents=0, handbrake=False, **options)``; options:
    ``ticks_per_step`` (1: World ticks per step, 60 Hz), ``tick_hz``,
    ``num_rays`` (9), ``ray_fov_deg`` (180), ``ray_length_m`` (50),
    ``randomize_start`` (True), ``start_jitter_m`` (1.0), ``start_jitter_rad``
    (0.1), ``progress_weight`` (1.0 per m), ``time_cost`` (0.05 per step),
    ``wall_penalty`` (5.0 per impact), ``pixel_size`` (96), ``pixel_view_m`` (48).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 60}

    def __init__(self, level: LevelLike = "city", vehicle: VehicleLike = "buggy", obs: str = "state", laps: int = 1,
                 max_steps: int = 3000, opponents: int = 0, handbrake: bool = False,
                 render_mode: Optional[str] = None, **options: Any):
        self._config = _config(level, vehicle, obs, laps, max_steps, opponents, handbrake, options)
        self._core = _traction.RaceEnvCore(self._config)
        self.observation_space, self.action_space = _spaces_for(self._config)
        self.obs_names: List[str] = [] if self._config.pixels else list(self._config.obs_names())
        self.render_mode = render_mode
        self._obs = np.zeros(self.observation_space.shape, dtype=self.observation_space.dtype)
        self._started = False

    @property
    def config(self) -> "_traction.EnvConfig":
        return self._config

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None
              ) -> Tuple[np.ndarray, Dict[str, Any]]:
        """A new episode; ``seed`` (an int >= 0) makes it the same as every other with that seed."""
        if seed is not None and _gym is not None:
            super().reset(seed=seed)
        self._core.reset(None if seed is None else int(seed) & 0xFFFFFFFFFFFFFFFF, self._obs)
        self._started = True
        return self._obs.copy(), self._core.info()

    def step(self, action: Any) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        """One step (``ticks_per_step`` World ticks with the action held)."""
        if not self._started:
            raise RuntimeError("RaceEnv.step before reset")
        reward, terminated, truncated = self._core.step(action, self._obs)
        return self._obs.copy(), reward, terminated, truncated, self._core.info()

    def render(self) -> Optional[np.ndarray]:
        """The pixel observation (with ``obs="pixels"``), else None."""
        return self._obs.copy() if self._config.pixels else None

    def state(self) -> "_traction.VehicleState":
        """The agent's car's full state (SI units)."""
        return self._core.state()

    def state_hash(self) -> str:
        return self._core.state_hash()

    def close(self) -> None:
        pass


class VectorRaceEnv:
    """``num_envs`` RaceEnvs stepped together in C++ on a thread pool, the GIL
    released: ``step(actions)`` with actions of shape (num_envs, 3 or 4)
    returns ``(obs, rewards, terminated, truncated, infos)``, obs one
    preallocated array of shape (num_envs, ...) that the next step overwrites
    (``copy=True`` returns a copy). An environment that finishes is reset in
    the same step, as Gymnasium's vector environments do: its ``obs`` row is
    the new episode's first and ``infos["final_observation"][i]`` (with the
    mask ``infos["_final_observation"]``) the last one's. ``reset(seed=s)``
    seeds environment i with s + i. Takes RaceEnv's arguments, and ``threads``
    (0: one per core)."""

    def __init__(self, num_envs: int, level: LevelLike = "city", vehicle: VehicleLike = "buggy", obs: str = "state",
                 laps: int = 1, max_steps: int = 3000, opponents: int = 0, handbrake: bool = False,
                 threads: int = 0, copy: bool = False, **options: Any):
        self._config = _config(level, vehicle, obs, laps, max_steps, opponents, handbrake, options)
        self._core = _traction.VectorEnvCore(int(num_envs), self._config, int(threads))
        self.num_envs = int(num_envs)
        self.single_observation_space, self.single_action_space = _spaces_for(self._config)
        so, sa = self.single_observation_space, self.single_action_space
        self.observation_space = _box(np.broadcast_to(so.low, (self.num_envs,) + so.shape),
                                      np.broadcast_to(so.high, (self.num_envs,) + so.shape),
                                      (self.num_envs,) + so.shape, so.dtype)
        self.action_space = _box(np.broadcast_to(sa.low, (self.num_envs,) + sa.shape),
                                 np.broadcast_to(sa.high, (self.num_envs,) + sa.shape),
                                 (self.num_envs,) + sa.shape, sa.dtype)
        self.obs_names: List[str] = [] if self._config.pixels else list(self._config.obs_names())
        shape = (self.num_envs,) + so.shape
        self._obs = np.zeros(shape, dtype=so.dtype)
        self._final = np.zeros(shape, dtype=so.dtype)
        self._rewards = np.zeros(self.num_envs, dtype=np.float64)
        self._terminated = np.zeros(self.num_envs, dtype=np.bool_)
        self._truncated = np.zeros(self.num_envs, dtype=np.bool_)
        self._copy = copy
        self._started = False

    @property
    def threads(self) -> int:
        return self._core.threads

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None
              ) -> Tuple[np.ndarray, Dict[str, Any]]:
        self._core.reset(None if seed is None else int(seed), self._obs)
        self._started = True
        return (self._obs.copy() if self._copy else self._obs), {}

    def step(self, actions: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, Dict[str, Any]]:
        if not self._started:
            raise RuntimeError("VectorRaceEnv.step before reset")
        self._core.step(actions, self._obs, self._rewards, self._terminated, self._truncated, self._final)
        infos: Dict[str, Any] = {}
        done = self._terminated | self._truncated
        if done.any():
            final = np.empty(self.num_envs, dtype=object)
            for i in np.flatnonzero(done):
                final[i] = self._final[i].copy()
            infos["final_observation"] = final
            infos["_final_observation"] = done.copy()
        if self._copy:
            return self._obs.copy(), self._rewards.copy(), self._terminated.copy(), self._truncated.copy(), infos
        return self._obs, self._rewards, self._terminated, self._truncated, infos

    def info(self, index: int) -> Dict[str, Any]:
        """Environment ``index``'s info (as RaceEnv's)."""
        return self._core.info(int(index))

    def state_hash(self, index: int) -> str:
        return self._core.state_hash(int(index))

    def close(self) -> None:
        pass


def make(level: str = "city", **kwargs: Any) -> RaceEnv:
    """A RaceEnv on a level by name ('city', 'offroad', 'snow') or path, with RaceEnv's keyword arguments."""
    if level.startswith("traction/"):
        level = level[len("traction/"):]
    if level.endswith("-v0"):
        level = level[: -len("-v0")]
    return RaceEnv(level=level, **kwargs)


def make_vec(level: str = "city", num_envs: int = 8, **kwargs: Any) -> VectorRaceEnv:
    """A VectorRaceEnv on a level by name or path."""
    return VectorRaceEnv(num_envs, level=level, **kwargs)


__all__ = ["Box", "RaceEnv", "VectorRaceEnv", "make", "make_vec"]
