"""Gymnasium-style racing environments on traction's levels (docs/python.md).

``RaceEnv`` follows Gymnasium's ``Env`` API (``reset(seed=None, options=None) ->
(obs, info)``, ``step(action) -> (obs, reward, terminated, truncated, info)``)
without needing gymnasium: when gymnasium is importable it subclasses
``gymnasium.Env``, its spaces are ``gymnasium.spaces``, ``VectorRaceEnv`` is a
``gymnasium.vector.VectorEnv`` and the ids ``traction/City-v0``,
``traction/Random-v0`` (and the others in ``ENV_IDS``) are registered;
otherwise the spaces are the small ``Box`` and ``Discrete`` below and
``make(id)`` knows the same ids.

Tracks: a bundled level by name, a level file, a ``traction.Level``, or
``"random"``: a new generated track (``style`` circuit, rally or city; the
same as ``traction generate``) each episode, from the episode's seed.

Actions are CarRacing-v3's: continuous float32 ``[steer -1..1 (full left..full
right), gas 0..1, brake 0..1]`` (``handbrake 0..1`` fourth with
``handbrake=True``), or with ``continuous=False`` its 5 discrete ones (0
nothing, 1 steer right, 2 steer left, 3 gas, 4 brake; 5 reverse with
``discrete_reverse=True``). Braking slower than 0.5 m/s engages reverse: the
brake then drives backwards until it is let go or the gas is pressed.

Observations: ``obs="state"``, a float32 vector (``obs_names``, bounds in
``observation_space``); ``obs="pixels"``, 96x96x3 uint8 heading-up pictures.

Reward per step: ``progress_weight`` x metres along the lap minus
``time_cost`` x simulated seconds minus ``wall_penalty`` per impact. Episodes
terminate after ``laps`` laps (or when stuck, with ``stuck_seconds``) and are
truncated after ``max_steps`` (default: ``max_seconds``, or twice the laps at
the level's predicted pace).
"""
from __future__ import annotations

import math
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _traction

try:  # Gymnasium's API when it is there; the same shapes and dtypes without.
    import gymnasium as _gym  # type: ignore
    from gymnasium import spaces as _spaces  # type: ignore

    _EnvBase: Any = _gym.Env
    try:
        from gymnasium.vector import VectorEnv as _VectorBase  # type: ignore
        from gymnasium.vector import AutoresetMode as _AutoresetMode  # type: ignore
    except ImportError:  # gymnasium < 1.0
        _VectorBase = object
        _AutoresetMode = None
except ImportError:  # pragma: no cover - gymnasium is optional
    _gym = None
    _spaces = None
    _EnvBase = object
    _VectorBase = object
    _AutoresetMode = None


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
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x: Any) -> bool:
        a = np.asarray(x)
        return a.shape == self.shape and bool(np.all(a >= self.low)) and bool(np.all(a <= self.high))

    def __repr__(self) -> str:
        return f"Box({self.shape}, {self.dtype})"


class Discrete:
    """The integers 0..n-1 (what ``gymnasium.spaces.Discrete`` says)."""

    def __init__(self, n: int, seed: Optional[int] = None):
        self.n = int(n)
        self.shape: Tuple[int, ...] = ()
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed: Optional[int] = None) -> None:
        self._rng = np.random.default_rng(seed)

    def sample(self) -> np.int64:
        return np.int64(self._rng.integers(0, self.n))

    def contains(self, x: Any) -> bool:
        a = np.asarray(x)
        return a.shape == () and a.dtype.kind in "iu" and 0 <= int(a) < self.n

    def __repr__(self) -> str:
        return f"Discrete({self.n})"


class MultiDiscrete(Box):
    """n copies of Discrete(k), as an int64 box (the batched Discrete without gymnasium)."""

    def __init__(self, n: int, k: int):
        super().__init__(0, k - 1, (n,), np.int64)
        self.nvec = np.full(n, k, dtype=np.int64)


def _box(low: Any, high: Any, shape: Tuple[int, ...], dtype: Any) -> Any:
    if _spaces is not None:
        return _spaces.Box(low=low, high=high, shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


LevelLike = Union[str, "_traction.Level"]
VehicleLike = Union[str, "_traction.Vehicle"]

_OPTIONS = (
    "ticks_per_step", "tick_hz", "num_rays", "ray_fov_deg", "ray_length_m", "randomize_start",
    "start_jitter_m", "start_jitter_rad", "progress_weight", "time_cost", "wall_penalty", "pixel_size",
    "pixel_view_m", "pixel_car_y", "pixel_hud", "render_width", "render_height", "max_seconds", "stuck_seconds",
    "track_length_m", "randomize_grip", "randomize_mass", "randomize_power", "randomize_tyre_peak",
    "randomize_colors",
)
_INT_OPTIONS = ("ticks_per_step", "num_rays", "pixel_size", "render_width", "render_height")
_BOOL_OPTIONS = ("randomize_start", "pixel_hud", "randomize_colors")
# domain_randomize=True: CarRacing's idea, the car and the ground each episode.
_DOMAIN_RANDOMIZE = {"randomize_grip": 0.2, "randomize_mass": 0.1, "randomize_power": 0.15,
                     "randomize_tyre_peak": 0.1, "randomize_colors": True}
RENDER_MODES = ("rgb_array", "human")
MAX_SEED = 2 ** 64


def _check_seed(seed: Any, what: str = "seed") -> Optional[int]:
    """None, or an int in 0 .. 2**64 - 1 (numpy integers too; no bool, no float)."""
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"{what} must be a non-negative int below 2**64 or None, got {seed!r}")
    s = int(seed)
    if not 0 <= s < MAX_SEED:
        raise ValueError(f"{what} must be within 0 .. 2**64 - 1, got {s}")
    return s


def _int_in(v: Any, lo: int, hi: int, what: str) -> int:
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
        raise TypeError(f"{what} must be an int, got {v!r}")
    if not lo <= int(v) <= hi:
        raise ValueError(f"{what} must be within {lo}..{hi}, got {int(v)}")
    return int(v)


def _finite(v: Any, what: str) -> float:
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, float, np.integer, np.floating)):
        raise TypeError(f"{what} must be a number, got {v!r}")
    f = float(v)
    if not math.isfinite(f):
        raise ValueError(f"{what} must be finite, got {f}")
    return f


def _level_of(level: Any) -> Optional["_traction.Level"]:
    """A Level for a name, path or Level; None for "random"."""
    if isinstance(level, _traction.Level):
        return level
    if isinstance(level, str):
        return None if level == "random" else _traction.load_level(level)
    raise TypeError(f"level must be a name, a path, a traction.Level or 'random', got {level!r}")


def _config(level: Any, vehicle: VehicleLike, obs: str, laps: int, max_steps: Optional[int], opponents: int,
            handbrake: bool, continuous: bool, discrete_reverse: bool, style: str, domain_randomize: bool,
            opponent_skill: Any, options: Dict[str, Any]) -> "_traction.EnvConfig":
    if obs not in ("state", "pixels"):
        raise ValueError(f"obs must be 'state' or 'pixels', got {obs!r}")
    ve = vehicle if isinstance(vehicle, _traction.Vehicle) else _traction.load_vehicle(vehicle)
    c = _traction.EnvConfig(_level_of(level), ve)
    c.style = style
    c.pixels = obs == "pixels"
    c.laps = _int_in(laps, 1, 1000, "laps")
    c.max_steps = 0 if max_steps is None else _int_in(max_steps, 1, 10 ** 9, "max_steps")
    c.opponents = _int_in(opponents, 0, 255, "opponents")
    c.handbrake = bool(handbrake)
    c.discrete = not bool(continuous)
    c.discrete_reverse = bool(discrete_reverse)
    if isinstance(opponent_skill, (tuple, list)):
        lo, hi = (_finite(x, "opponent_skill") for x in opponent_skill)
    else:
        lo = hi = _finite(opponent_skill, "opponent_skill")
    c.opponent_skill_lo, c.opponent_skill_hi = lo, hi
    merged = dict(_DOMAIN_RANDOMIZE) if domain_randomize else {}
    merged.update(options)
    for k, v in merged.items():
        if k not in _OPTIONS:
            raise TypeError(f"unknown RaceEnv option {k!r} (one of {', '.join(_OPTIONS)})")
        if k in _BOOL_OPTIONS:
            v = bool(v)
        elif k in _INT_OPTIONS:
            v = _int_in(v, -2 ** 31, 2 ** 31 - 1, k)
        else:
            v = _finite(v, k)
        setattr(c, k, v)
    c.check()
    return c


def _spaces_for(c: "_traction.EnvConfig") -> Tuple[Any, Any]:
    if c.discrete:
        n = 6 if c.discrete_reverse else 5
        action_space = _spaces.Discrete(n) if _spaces is not None else Discrete(n)
    else:
        n_act = 4 if c.handbrake else 3
        low = np.array([-1.0, 0.0, 0.0, 0.0][:n_act], dtype=np.float32)
        action_space = _box(low, np.ones(n_act, dtype=np.float32), (n_act,), np.float32)
    if c.pixels:
        observation_space = _box(0, 255, (c.pixel_size, c.pixel_size, 3), np.uint8)
    else:
        lo, hi = c.obs_bounds()
        observation_space = _box(np.array(lo, np.float32), np.array(hi, np.float32), (len(lo),), np.float32)
    return observation_space, action_space


def _action_array(action: Any, c: "_traction.EnvConfig", shape: Tuple[int, ...], what: str = "action",
                  check_finite: bool = True) -> np.ndarray:
    """The action(s) as float32, checked: shape, a real dtype, a discrete index in range, finite (the
    single env's C++ checks that itself before it steps: check_finite=False skips the copy here)."""
    if type(action) is np.ndarray and action.dtype == np.float32 and action.shape == shape and not c.discrete:
        a = action  # the common case: nothing to convert
    else:
        a = np.asarray(action)
        if a.dtype.kind not in "fiub":
            raise TypeError(f"{what} must be real numbers, got dtype {a.dtype}")
        if a.shape != shape:
            raise ValueError(f"{what} must have shape {shape}, got {a.shape}")
        if c.discrete:
            n = 6 if c.discrete_reverse else 5
            if a.dtype.kind == "f" and not np.all(a == np.floor(a)):
                raise ValueError(f"{what}: a discrete action is an int 0..{n - 1}, got {action!r}")
            if np.any(a < 0) or np.any(a >= n):
                raise ValueError(f"{what}: a discrete action is 0..{n - 1}, got {action!r}")
        a = a.astype(np.float32)
    if check_finite and not np.isfinite(a).all():
        raise ValueError(f"{what} must be finite, got {action!r}")
    return a.reshape(-1) if a.ndim != 1 else a


def _pickled(v: Any) -> Any:
    """Level and Vehicle objects as their JSON, for pickling."""
    if isinstance(v, _traction.Level):
        return ("__level__", v.to_json(), v.source)
    if isinstance(v, _traction.Vehicle):
        return ("__vehicle__", v.to_json(), v.source)
    if isinstance(v, list):
        return [_pickled(x) for x in v]
    return v


def _unpickled(v: Any) -> Any:
    if isinstance(v, tuple) and len(v) == 3 and v[0] == "__level__":
        return _traction.level_from_json(v[1], v[2])
    if isinstance(v, tuple) and len(v) == 3 and v[0] == "__vehicle__":
        return _traction.vehicle_from_json(v[1], v[2])
    if isinstance(v, list):
        return [_unpickled(x) for x in v]
    return v


def _reset_level(options: Optional[Dict[str, Any]]) -> Tuple[Any, bool, Optional[int]]:
    """(Level or None, random, track seed) that reset's options ask for."""
    if options is None:
        return None, False, None
    if not isinstance(options, dict):
        raise TypeError(f"options must be a dict or None, got {options!r}")
    unknown = set(options) - {"level", "seed"}
    if unknown:
        raise ValueError(f"unknown reset option(s) {sorted(unknown)} (known: 'level', 'seed')")
    level, random = None, False
    if "level" in options:
        level = _level_of(options["level"])
        random = level is None
    return level, random, _check_seed(options.get("seed"), "options['seed']")


class RaceEnv(_EnvBase):
    """One car racing round a traction level (module docstring: actions,
    observations, reward).

    ``RaceEnv(level="city", vehicle="buggy", obs="state"|"pixels", laps=1,
    max_steps=None, opponents=0, handbrake=False, continuous=True,
    discrete_reverse=False, style="circuit", render_mode=None,
    domain_randomize=False, opponent_skill=(0.5, 1.0), **options)``.
    ``level="random"``: a new generated track each episode (``style``
    circuit, rally or city). Options: ``ticks_per_step`` (1: World ticks per
    step, 60 Hz), ``tick_hz``, ``num_rays`` (9), ``ray_fov_deg`` (180),
    ``ray_length_m`` (50), ``randomize_start`` (True), ``start_jitter_m``
    (1.0), ``start_jitter_rad`` (0.1), ``progress_weight`` (1.0 per m),
    ``time_cost`` (3.0 per simulated s), ``wall_penalty`` (5.0 per impact),
    ``max_seconds``, ``stuck_seconds`` (0: off), ``track_length_m`` (0: the
    style's), ``randomize_grip``/``_mass``/``_power``/``_tyre_peak``
    (fractions, 0: off) and ``randomize_colors`` (``domain_randomize=True``
    sets them all), ``pixel_size`` (96), ``pixel_view_m`` (48),
    ``pixel_car_y`` (0.5; 0.7 puts the car low, most of the view ahead),
    ``pixel_hud`` (False), ``render_width`` (600), ``render_height`` (400).
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 60}

    def __init__(self, level: LevelLike = "city", vehicle: VehicleLike = "buggy", obs: str = "state", laps: int = 1,
                 max_steps: Optional[int] = None, opponents: int = 0, handbrake: bool = False,
                 continuous: bool = True, discrete_reverse: bool = False, style: str = "circuit",
                 render_mode: Optional[str] = None, domain_randomize: bool = False,
                 opponent_skill: Any = (0.5, 1.0), **options: Any):
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ValueError(f"render_mode must be None or one of {RENDER_MODES}, got {render_mode!r}")
        self._args = dict(level=level, vehicle=vehicle, obs=obs, laps=laps, max_steps=max_steps, opponents=opponents,
                          handbrake=handbrake, continuous=continuous, discrete_reverse=discrete_reverse, style=style,
                          render_mode=render_mode, domain_randomize=domain_randomize, opponent_skill=opponent_skill,
                          **options)
        self._config = _config(level, vehicle, obs, laps, max_steps, opponents, handbrake, continuous,
                               discrete_reverse, style, domain_randomize, opponent_skill, options)
        self._core = _traction.RaceEnvCore(self._config)
        self.observation_space, self.action_space = _spaces_for(self._config)
        self.obs_names: List[str] = [] if self._config.pixels else list(self._config.obs_names())
        self.render_mode = render_mode
        self._obs = np.zeros(self.observation_space.shape, dtype=self.observation_space.dtype)
        self._started = False
        self._closed = False
        self._window: Any = None
        if render_mode == "human":
            self._window = _HumanWindow()

    # Pickled as its arguments: the copy is a fresh environment (reset it).
    def __getstate__(self) -> Dict[str, Any]:
        return {k: _pickled(v) for k, v in self._args.items()}

    def __setstate__(self, state: Dict[str, Any]) -> None:
        args = {k: _unpickled(v) for k, v in state.items()}
        RaceEnv.__init__(self, **args)

    @property
    def config(self) -> "_traction.EnvConfig":
        return self._config

    @property
    def level(self) -> Optional["_traction.Level"]:
        """The current episode's level (a generated one with level='random'; None before the first reset then)."""
        return self._core.level

    @property
    def max_steps(self) -> int:
        """The current level's step limit (0 before the first reset of a random level)."""
        return self._core.max_steps

    def _live(self, what: str) -> None:
        if self._closed:
            raise RuntimeError(f"RaceEnv.{what} after close()")

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None
              ) -> Tuple[np.ndarray, Dict[str, Any]]:
        """A new episode. ``seed`` (an int in 0 .. 2**64 - 1) makes it the same as every other with that seed
        (the track too, with level='random'). ``options``: ``{"level": a name, path, Level or "random"}``
        switches the level from this episode on; ``{"seed": n}`` picks generated track n."""
        self._live("reset")
        seed = _check_seed(seed)
        level, random, track_seed = _reset_level(options)
        if seed is not None and _gym is not None:
            super().reset(seed=seed)
        self._core.reset(seed, self._obs, level, random, track_seed)
        self._started = True
        if self._window is not None:
            self._window.show(self._core.render())
        return self._obs.copy(), self._core.info()

    def step(self, action: Any) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        """One step (``ticks_per_step`` World ticks with the action held)."""
        self._live("step")
        if not self._started:
            raise RuntimeError("RaceEnv.step before reset")
        a = _action_array(action, self._config, self.action_space.shape, check_finite=False)
        reward, terminated, truncated = self._core.step(a, self._obs)
        if self._window is not None:
            self._window.show(self._core.render())
        return self._obs.copy(), reward, terminated, truncated, self._core.info()

    def expert_action(self) -> Any:
        """The bundled AI driver's action for the agent's car now (RaceDriver, docs/ai.md): a float32
        array, or an int with continuous=False. Its course is computed on first use in an episode (a
        fraction of a second; cached for fixed levels)."""
        self._live("expert_action")
        if not self._started:
            raise RuntimeError("RaceEnv.expert_action before reset")
        a = self._core.expert_action()
        return int(a[0]) if self._config.discrete else a

    def render(self) -> Optional[np.ndarray]:
        """render_mode "rgb_array": a chase-camera frame (render_height x render_width x 3 uint8) of the
        agent's car, for state and pixel observations alike; "human" draws it in the window; None without."""
        self._live("render")
        if self.render_mode is None or not self._started:
            return None
        frame = self._core.render()
        if self.render_mode == "human":
            self._window.show(frame)
            return None
        return frame

    def state(self) -> "_traction.VehicleState":
        """The agent's car's full state (SI units; a copy that owns its data)."""
        return self._core.state()

    def state_hash(self) -> str:
        return self._core.state_hash()

    def close(self) -> None:
        """Frees the World; step(), reset() and render() raise RuntimeError afterwards."""
        if self._window is not None:
            self._window.close()
            self._window = None
        self._closed = True


class _HumanWindow:
    """render_mode="human": frames shown in a window (an SDL window through traction.Canvas), when a display exists."""

    def __init__(self) -> None:
        import os

        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise RuntimeError("render_mode='human' needs a display (DISPLAY or WAYLAND_DISPLAY); use 'rgb_array'")
        self._window = _traction.Window("traction")

    def show(self, frame: np.ndarray) -> None:
        self._window.show(frame)

    def close(self) -> None:
        self._window.close()


def _merge_infos(infos: Sequence[Optional[Dict[str, Any]]], n: int) -> Dict[str, Any]:
    """Per-env info dicts as Gymnasium's vector envs give them: each key an array over the envs and
    "_key" the mask of those that have it."""
    out: Dict[str, Any] = {}
    for i, info in enumerate(infos):
        if info is None:
            continue
        for k, v in info.items():
            if k not in out:
                dtype = {bool: np.bool_, int: np.int64, float: np.float64}.get(type(v), object)
                out[k] = np.zeros(n, dtype=dtype) if dtype is not object else np.empty(n, dtype=object)
                out["_" + k] = np.zeros(n, dtype=np.bool_)
            try:
                out[k][i] = v
            except (OverflowError, TypeError, ValueError):  # a seed past int64, a list: as objects
                out[k] = out[k].astype(object)
                out[k][i] = v
            out["_" + k][i] = True
    return out


class VectorRaceEnv(_VectorBase):
    """``num_envs`` RaceEnvs stepped together in C++ on a thread pool, the GIL released:
    ``step(actions)`` with actions of shape (num_envs, 3 or 4) (or (num_envs,) ints with
    continuous=False) returns ``(obs, rewards, terminated, truncated, infos)``, obs one preallocated
    array of shape (num_envs, ...) that the next step overwrites (``copy=True`` returns a copy).

    ``autoreset_mode="next_step"`` (Gymnasium >= 1.0's default): an env that finished is reset by the
    next step, which ignores its action and returns the new episode's first obs with reward 0;
    ``"same_step"``: reset in the step that finished it, the last obs in ``infos["final_obs"]`` and its
    info in ``infos["final_info"]`` (masks ``_final_obs``, ``_final_info``). ``reset(seed=s)`` seeds env
    i with s + i. ``level`` may be a list, one per env (each a name, path, Level or "random"), and so
    may ``opponent_skill``. ``threads`` 0 (the default): a pool of one per core
    (traction.default_env_threads()) that measures, as it runs, whether stepping on it beats the
    calling thread alone, and uses the faster (``active_threads``); at most 64."""

    def __init__(self, num_envs: int, level: Any = "city", vehicle: VehicleLike = "buggy", obs: str = "state",
                 laps: int = 1, max_steps: Optional[int] = None, opponents: int = 0, handbrake: bool = False,
                 continuous: bool = True, discrete_reverse: bool = False, style: str = "circuit",
                 domain_randomize: bool = False, opponent_skill: Any = (0.5, 1.0), threads: int = 0,
                 copy: bool = False, autoreset_mode: str = "next_step", **options: Any):
        n = _int_in(num_envs, 1, 100000, "num_envs")
        _int_in(threads, 0, 64, "threads")
        if autoreset_mode not in ("next_step", "same_step"):
            raise ValueError(f"autoreset_mode must be 'next_step' or 'same_step', got {autoreset_mode!r}")
        self._args = dict(num_envs=num_envs, level=level, vehicle=vehicle, obs=obs, laps=laps, max_steps=max_steps,
                          opponents=opponents, handbrake=handbrake, continuous=continuous,
                          discrete_reverse=discrete_reverse, style=style, domain_randomize=domain_randomize,
                          opponent_skill=opponent_skill, threads=threads, copy=copy, autoreset_mode=autoreset_mode,
                          **options)
        levels = list(level) if isinstance(level, (list, tuple)) else [level] * n
        if len(levels) != n:
            raise ValueError(f"level: one per env ({n}), got {len(levels)}")
        skills = list(opponent_skill) if isinstance(opponent_skill, list) else [opponent_skill] * n
        if len(skills) != n:
            raise ValueError(f"opponent_skill: one per env ({n}) as a list, got {len(skills)}")
        ve = vehicle if isinstance(vehicle, _traction.Vehicle) else _traction.load_vehicle(vehicle)
        loaded: Dict[str, Any] = {}
        configs = []
        for lv, sk in zip(levels, skills):
            if isinstance(lv, str) and lv != "random":  # load each named level once
                lv = loaded.setdefault(lv, _traction.load_level(lv))
            configs.append(_config(lv, ve, obs, laps, max_steps, opponents, handbrake, continuous,
                                   discrete_reverse, style, domain_randomize, sk, options))
        self._config = configs[0]
        self._core = _traction.VectorEnvCore(configs, int(threads), autoreset_mode)
        self.num_envs = n
        self.autoreset_mode = autoreset_mode
        self.metadata = {"render_modes": [], "autoreset_mode":
                         (_AutoresetMode.NEXT_STEP if autoreset_mode == "next_step" else _AutoresetMode.SAME_STEP)
                         if _AutoresetMode is not None else autoreset_mode}
        self.render_mode = None
        self.single_observation_space, self.single_action_space = _spaces_for(self._config)
        so, sa = self.single_observation_space, self.single_action_space
        self.observation_space = _box(np.broadcast_to(so.low, (n,) + so.shape), np.broadcast_to(so.high, (n,) + so.shape),
                                      (n,) + so.shape, so.dtype)
        if self._config.discrete:
            k = 6 if self._config.discrete_reverse else 5
            self.action_space = (_spaces.MultiDiscrete(np.full(n, k)) if _spaces is not None else MultiDiscrete(n, k))
        else:
            self.action_space = _box(np.broadcast_to(sa.low, (n,) + sa.shape), np.broadcast_to(sa.high, (n,) + sa.shape),
                                     (n,) + sa.shape, sa.dtype)
        self.obs_names: List[str] = [] if self._config.pixels else list(self._config.obs_names())
        shape = (n,) + so.shape
        self._obs = np.zeros(shape, dtype=so.dtype)
        self._final = np.zeros(shape, dtype=so.dtype)
        self._rewards = np.zeros(n, dtype=np.float64)
        self._terminated = np.zeros(n, dtype=np.bool_)
        self._truncated = np.zeros(n, dtype=np.bool_)
        self._reset_now = np.zeros(n, dtype=np.bool_)
        self._copy = copy
        self._started = False
        self._closed = False

    def __getstate__(self) -> Dict[str, Any]:
        return {k: _pickled(v) for k, v in self._args.items()}

    def __setstate__(self, state: Dict[str, Any]) -> None:
        args = {k: _unpickled(v) for k, v in state.items()}
        VectorRaceEnv.__init__(self, **args)

    @property
    def threads(self) -> int:
        """Threads in the pool."""
        return self._core.threads

    @property
    def active_threads(self) -> int:
        """Threads the last step ran on (threads=0: 1 while one alone measured faster)."""
        return self._core.active_threads

    def _live(self, what: str) -> None:
        if self._closed:
            raise RuntimeError(f"VectorRaceEnv.{what} after close()")

    def _index(self, index: Any) -> int:
        if isinstance(index, (bool, np.bool_)) or not isinstance(index, (int, np.integer)):
            raise TypeError(f"env index must be an int, got {index!r}")
        if not 0 <= int(index) < self.num_envs:
            raise IndexError(f"env index {int(index)} out of range 0..{self.num_envs - 1}")
        return int(index)

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None
              ) -> Tuple[np.ndarray, Dict[str, Any]]:
        """Every env's new episode; ``seed`` s gives env i the seed s + i (s + num_envs - 1 below 2**64);
        options as RaceEnv.reset's (the level for every env)."""
        self._live("reset")
        seed = _check_seed(seed)
        if seed is not None and seed + self.num_envs - 1 >= MAX_SEED:
            raise ValueError(f"seed + num_envs - 1 must be below 2**64, got {seed} + {self.num_envs - 1}")
        level, random, track_seed = _reset_level(options)
        self._core.reset(seed, self._obs, level, random, track_seed)
        self._started = True
        return (self._obs.copy() if self._copy else self._obs), {}

    def step(self, actions: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, Dict[str, Any]]:
        self._live("step")
        if not self._started:
            raise RuntimeError("VectorRaceEnv.step before reset")
        shape = (self.num_envs,) + tuple(self.single_action_space.shape)
        a = _action_array(actions, self._config, shape, "actions")
        self._core.step(a, self._obs, self._rewards, self._terminated, self._truncated, self._final, self._reset_now)
        infos: Dict[str, Any] = {}
        done = self._terminated | self._truncated
        if done.any():
            finished = np.flatnonzero(done)
            if self.autoreset_mode == "same_step":
                final = np.empty(self.num_envs, dtype=object)
                for i in finished:
                    final[i] = self._final[i].copy()
                infos["final_obs"] = final
                infos["_final_obs"] = done.copy()
                per_env: List[Optional[Dict[str, Any]]] = [None] * self.num_envs
                for i in finished:
                    per_env[i] = self._core.final_info(int(i))
                infos["final_info"] = _merge_infos(per_env, self.num_envs)
                infos["_final_info"] = done.copy()
            else:
                per_env = [None] * self.num_envs
                for i in finished:
                    per_env[i] = self._core.info(int(i))
                infos.update(_merge_infos(per_env, self.num_envs))
        if self._copy:
            return self._obs.copy(), self._rewards.copy(), self._terminated.copy(), self._truncated.copy(), infos
        return self._obs, self._rewards, self._terminated, self._truncated, infos

    def info(self, index: int) -> Dict[str, Any]:
        """Environment ``index``'s info (as RaceEnv's); IndexError for a bad index."""
        return self._core.info(self._index(index))

    def level(self, index: int) -> Optional["_traction.Level"]:
        """Environment ``index``'s current level."""
        return self._core.level(self._index(index))

    def expert_actions(self) -> np.ndarray:
        """Each env's AI driver action (RaceEnv.expert_action), shape (num_envs, ...)."""
        self._live("expert_actions")
        if not self._started:
            raise RuntimeError("VectorRaceEnv.expert_actions before reset")
        a = self._core.expert_actions()
        return a[:, 0].astype(np.int64) if self._config.discrete else a

    def state_hash(self, index: int) -> str:
        return self._core.state_hash(self._index(index))

    def close(self, **kwargs: Any) -> None:
        self._closed = True


def episode_laps(policy: Any, first_seed: int, count: int, **kwargs: Any) -> List[int]:
    """Laps each of `count` episodes completes: VectorRaceEnv(count, **kwargs) reset with seed
    first_seed (env i: first_seed + i), `policy(obs) -> actions` for all envs at once, each env's first
    episode to its end (its default time limit unless kwargs say). How the training examples score a
    policy on held-out tracks (level="random" and seeds never trained on)."""
    vec = VectorRaceEnv(count, autoreset_mode="same_step", **kwargs)
    obs, _ = vec.reset(seed=first_seed)
    laps = [0] * count
    alive = np.ones(count, dtype=bool)
    while alive.any():
        obs, _, te, tr, infos = vec.step(policy(obs))
        for i in np.flatnonzero((te | tr) & alive):
            laps[i] = int(infos["final_info"]["laps"][i])
        alive &= ~(te | tr)
    return laps


# The ids, registered with gymnasium when it is there; make() knows them either way.
ENV_IDS: Dict[str, Dict[str, Any]] = {
    "traction/City-v0": {"level": "city"},
    "traction/Offroad-v0": {"level": "offroad"},
    "traction/Snow-v0": {"level": "snow"},
    "traction/Random-v0": {"level": "random", "style": "circuit"},
    "traction/RandomRally-v0": {"level": "random", "style": "rally"},
    "traction/RandomCity-v0": {"level": "random", "style": "city"},
}
if _gym is not None:
    for _id, _kwargs in ENV_IDS.items():
        if _id not in _gym.registry:
            _gym.register(id=_id, entry_point="traction.env:RaceEnv", kwargs=_kwargs)


def make(level: str = "city", **kwargs: Any) -> RaceEnv:
    """A RaceEnv on a level by name ('city', 'offroad', 'snow'), path, 'random', or an id of ENV_IDS
    ('traction/City-v0', 'traction/Random-v0', ...), with RaceEnv's keyword arguments."""
    if level in ENV_IDS:
        return RaceEnv(**{**ENV_IDS[level], **kwargs})
    if level.startswith("traction/"):
        raise ValueError(f"unknown env id {level!r} (one of {', '.join(ENV_IDS)})")
    return RaceEnv(level=level, **kwargs)


def make_vec(level: Any = "city", num_envs: int = 8, **kwargs: Any) -> VectorRaceEnv:
    """A VectorRaceEnv on a level by name, path, 'random', an id of ENV_IDS, or a list of levels."""
    if isinstance(level, str) and level in ENV_IDS:
        return VectorRaceEnv(num_envs, **{**ENV_IDS[level], **kwargs})
    return VectorRaceEnv(num_envs, level=level, **kwargs)


__all__ = ["Box", "Discrete", "ENV_IDS", "RaceEnv", "VectorRaceEnv", "episode_laps", "make", "make_vec"]
