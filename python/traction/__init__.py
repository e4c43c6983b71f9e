"""traction for Python: top-down vehicle dynamics on painted ground surfaces.

The core (levels, vehicles, the World, replays) is the C++ library bound with
pybind11; units are SI throughout (m, s, rad, m/s, N). See docs/python.md.

    import traction
    world = traction.World(traction.load_level("city"))
    car = world.add_vehicle(traction.load_vehicle("buggy"))
    world.set_input(car, throttle=1.0)
    world.step(60)                      # one second at 60 Hz, the GIL released
    print(world.state(car).speed_mps, world.state_hash())
"""
from . import _paths
from . import _traction
from ._traction import (  # noqa: F401  (the public API)
    Canvas,
    Contact,
    Event,
    Level,
    LoadError,
    Playback,
    RayHit,
    SurfaceChange,
    TyreState,
    Vehicle,
    VehicleState,
    World,
    ai_lap,
    bundled_levels,
    default_env_threads,
    generate_level,
    data_dirs,
    hash_to_hex,
    level_from_json,
    load_level,
    load_vehicle,
    run_replay,
    save_png,
    vehicle_from_json,
)

LoadError.__module__ = "traction"
_traction._add_data_dir(_paths.DATA_DIR)

from . import env  # noqa: E402
from .env import RaceEnv, VectorRaceEnv, make, make_vec  # noqa: E402,F401

__all__ = [
    "Canvas", "Contact", "Event", "Level", "LoadError", "Playback", "RayHit", "SurfaceChange", "TyreState", "Vehicle",
    "VehicleState", "World", "bundled_levels", "data_dirs", "hash_to_hex", "level_from_json", "load_level",
    "load_vehicle", "run_replay", "save_png", "vehicle_from_json", "env", "sweep", "RaceEnv", "VectorRaceEnv", "make",
    "generate_level", "make_vec", "ai_lap", "default_env_threads",
]
# The C++ library's version, from CMakeLists.txt's project(VERSION): one place for all.
__version__ = _traction.__version__


def __getattr__(name):  # traction.sweep on first use (it is also `python3 -m traction.sweep`)
    if name == "sweep":
        import importlib

        return importlib.import_module(".sweep", __name__)
    raise AttributeError(f"module 'traction' has no attribute {name!r}")
