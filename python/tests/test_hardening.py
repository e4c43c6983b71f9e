"""Hardening v3 from Python (issue 37, items 3-5; the scripts of
shared/hardening/v3/python/ as tests): what Python holds owns its data or
keeps its World alive; one thread at a time per World, RaceEnv and
VectorRaceEnv (a second one gets RuntimeError); every count, index, seed and
option bounded before any work, with the documented exception."""
import gc
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import traction


def churn():
    """Fills freed memory with other bytes (what made the old dangling pointers read garbage)."""
    gc.collect()
    return [b"\xff" * n for n in range(16, 4096, 8) for _ in range(4)]


@pytest.fixture
def world_and_car():
    w = traction.World(traction.load_level("offroad"), tick_hz=60)
    car = w.add_vehicle(traction.load_vehicle("buggy"), spawn=0)
    return w, car


def test_a_state_and_its_tyres_outlive_the_world(world_and_car):
    w, car = world_and_car
    w.set_input(car, throttle=1.0)
    w.step(30)
    s = w.state(car)
    tyres = s.tyres
    before = (s.speed_mps, [(t.surface, t.mu, t.load_n) for t in tyres])
    del w
    junk = churn()
    assert (s.speed_mps, [(t.surface, t.mu, t.load_n) for t in tyres]) == before
    assert s.tyres[0].surface in ("dirt", "gravel", "grass") and len(junk) > 0


def test_surface_changes_outlive_the_world(world_and_car):
    w, car = world_and_car
    changes = []
    for _ in range(600):
        w.set_input(car, throttle=1.0)
        w.step(1)
        changes += list(w.surface_changes())
    assert changes
    names = [(c.from_surface, c.to_surface, c.tyre, c.vehicle) for c in changes]
    del w
    churn()
    assert [(c.from_surface, c.to_surface, c.tyre, c.vehicle) for c in changes] == names
    assert all(a and b for a, b, *_ in names)


def test_events_contacts_rays_levels_and_vehicles_outlive_the_world():
    level = traction.load_level("city")
    w = traction.World(level, tick_hz=60)
    car = w.add_vehicle("buggy", spawn=0)
    events, contacts = [], []
    for _ in range(900):  # full lock and throttle: into the outer wall, over the first checkpoint
        w.set_input(car, throttle=1.0, steer=1.0)
        w.step(1)
        events += list(w.events())
        contacts += list(w.contacts())
    x, y, _ = w.spawn_pose(0)
    ray = next(r for r in (w.ray_cast((x, y), (x + dx, y + dy)) for dx, dy in ((500, 0), (-500, 0), (0, 500), (0, -500)))
               if r is not None)
    lv = w.level
    kept = ([(e.kind, e.tick, e.vehicle) for e in events], [(c.a, c.b, c.impulse_ns) for c in contacts],
            (ray.body, ray.point, ray.fraction), lv.name, lv.to_json())
    del w, level
    churn()
    assert ([(e.kind, e.tick, e.vehicle) for e in events], [(c.a, c.b, c.impulse_ns) for c in contacts],
            (ray.body, ray.point, ray.fraction), lv.name, lv.to_json()) == kept
    assert contacts and ray is not None
    vehicle = traction.load_vehicle("buggy")
    w2 = traction.World(traction.load_level("snow"))
    w2.add_vehicle(vehicle)
    del w2
    churn()
    assert vehicle.mass_kg > 0 and "buggy" in vehicle.to_json()


def test_an_env_state_outlives_its_world_and_the_env():
    env = traction.RaceEnv(level="random", style="rally")
    env.reset(seed=0)
    s = env.state()
    level = env.level
    env.reset(seed=1)  # a new World and a new level: the old ones are gone
    before = [(t.surface, t.mu) for t in s.tyres]
    del env
    churn()
    assert [(t.surface, t.mu) for t in s.tyres] == before == [("dirt", pytest.approx(0.68))] * 4
    assert level.name.startswith("rally ")


def hammer(target, threads=4):
    errors = []

    def run():
        try:
            target()
        except RuntimeError as e:
            errors.append(str(e))

    ts = [threading.Thread(target=run) for _ in range(threads)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    return errors


def test_a_second_thread_in_an_env_gets_runtime_error():
    env = traction.RaceEnv(level="city")
    env.reset(seed=0)
    errors = hammer(lambda: [env.step([0.3, 1.0, 0.0]) for _ in range(3000)])  # 3000 steps each: they meet
    assert errors and all("RaceEnv is in use by another thread" in e for e in errors)
    env.step([0.0, 1.0, 0.0])  # still whole
    vec = traction.VectorRaceEnv(8, threads=2)
    vec.reset(seed=0)
    a = np.tile(np.array([0, 1, 0], np.float32), (8, 1))
    errors = hammer(lambda: [vec.step(a) for _ in range(300)])
    assert errors and all("VectorRaceEnv is in use by another thread" in e for e in errors)
    vec.step(a)


def test_a_second_thread_in_a_world_gets_runtime_error():
    w = traction.World(traction.load_level("city"))
    buggy = traction.load_vehicle("buggy")
    for i in range(4):
        w.add_vehicle(buggy, spawn=i)
    errors = []
    import time

    deadline = time.monotonic() + 20.0

    def worker(f):  # until some thread has met another (the GIL lets them in only while one steps)
        while not errors and time.monotonic() < deadline:
            try:
                f()
            except RuntimeError as e:
                errors.append(str(e))

    jobs = [lambda: w.step(100), lambda: w.step(100),
            lambda: w.remove_vehicle(w.add_vehicle(buggy, pose=(150.0, 100.0, 0.0))),
            lambda: w.restore_state_bytes(w.save_state_bytes())]
    ts = [threading.Thread(target=worker, args=(f,)) for f in jobs]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert errors and all("World is in use by another thread: one thread at a time per World" in e for e in errors)
    w.step(1)


def test_counts_are_bounded_before_any_work():
    for n in (0, -1, 10 ** 6, 2 ** 31, 2 ** 63):
        with pytest.raises(ValueError, match="num_envs"):
            traction.VectorRaceEnv(n)
    for t in (-1, 65, 10 ** 6, 2 ** 40):
        with pytest.raises(ValueError, match="threads"):
            traction.VectorRaceEnv(2, threads=t)
    for kw in (dict(max_steps=-1), dict(max_steps=0), dict(laps=0), dict(num_rays=10 ** 6), dict(num_rays=-1),
               dict(ticks_per_step=0), dict(ticks_per_step=10 ** 9), dict(pixel_size=100000), dict(pixel_size=2048),
               dict(opponents=1000), dict(opponents=-1), dict(opponents=4), dict(render_width=10 ** 6)):
        with pytest.raises(ValueError):
            traction.RaceEnv(level="city", **kw)


def test_options_are_finite():
    for kw in (dict(ray_length_m=float("nan")), dict(ray_length_m=1e308), dict(ray_fov_deg=1e9), dict(tick_hz=1e9),
               dict(tick_hz=float("nan")), dict(pixel_view_m=0), dict(pixel_view_m=float("inf")),
               dict(start_jitter_m=1e9), dict(start_jitter_rad=float("nan")), dict(progress_weight=float("nan")),
               dict(time_cost=float("inf")), dict(wall_penalty=float("-inf")), dict(max_seconds=float("nan")),
               dict(stuck_seconds=-1.0), dict(opponent_skill=float("nan")), dict(opponent_skill=(0.9, 0.1))):
        with pytest.raises(ValueError):
            traction.RaceEnv(level="city", **kw)
    with pytest.raises(TypeError):
        traction.RaceEnv(level="city", time_cost="1")
    for level in ("/dev/zero", "../../../../etc/passwd"):
        with pytest.raises(traction.LoadError):
            traction.RaceEnv(level=level)


def test_many_envs_raise_memory_error_not_a_crash(tmp_path):
    if "asan" in os.environ.get("LD_PRELOAD", ""):
        pytest.skip("the sanitizer build: ASan's shadow memory does not fit under an address-space limit")
    code = ("import resource, traction\n"
            "resource.setrlimit(resource.RLIMIT_AS, (1500 * 2**20, resource.RLIM_INFINITY))\n"
            "try:\n"
            "    traction.VectorRaceEnv(10000)\n"
            "except MemoryError as e:\n"
            "    print('MemoryError', e)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.startswith("MemoryError VectorRaceEnv: 10000 envs need about ") and "MB are available" in r.stdout


def test_indices_seeds_and_closed_envs():
    vec = traction.VectorRaceEnv(4, threads=1)
    vec.reset(seed=0)
    for i in (5, -1, 4, 2 ** 64):
        with pytest.raises(IndexError):
            vec.info(i)
        with pytest.raises(IndexError):
            vec.level(i)
    env = traction.RaceEnv()
    with pytest.raises(RuntimeError, match="before reset"):
        env.step([0, 1, 0])
    for s in (-1, 2 ** 64):
        with pytest.raises(ValueError):
            env.reset(seed=s)
    with pytest.raises(TypeError):
        env.reset(seed=1.5)
    env.reset(seed=0)
    env.close()
    with pytest.raises(RuntimeError, match="after close"):
        env.step([0, 1, 0])
    vec.close()
    with pytest.raises(RuntimeError, match="after close"):
        vec.reset(seed=0)


# Issue 37, point 2: a car put where it does not fit is refused by name, or
# moved to the nearest free place this side of the walls; never pushed out
# through a wall.
def test_add_vehicle_refuses_a_car_on_another_and_nearest_moves_it():
    w = traction.World(traction.load_level("city"))
    buggy = traction.load_vehicle("buggy")
    first = w.add_vehicle(buggy, spawn=0)
    with pytest.raises(ValueError) as e:
        w.add_vehicle(buggy, spawn=0)
    assert str(e.value) == ('World::addVehicle: a "buggy" (4.8 x 2.1 m) does not fit at (70, 8): '
                            'it overlaps vehicle id %d' % first)
    assert w.overlaps_at(buggy, w.spawn_pose(0)) == [("vehicle", first)]
    with pytest.raises(ValueError, match="place: "):
        w.add_vehicle(buggy, spawn=0, place="somewhere")
    cars = [w.add_vehicle(buggy, spawn=0, place="nearest") for _ in range(30)]
    assert len(set(cars)) == 30
    w.step(60)
    for car in [first] + cars:  # the city's outer wall is the box (0, 0)-(328, 228)
        x, y = w.state(car).position
        assert 0 < x < 328 and 0 < y < 228, (car, x, y)


def test_a_car_larger_than_the_street_is_refused_by_world_and_env():
    huge = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "hardening", "repros_v3", "spawns",
                        "mass_1_huge.vehicle.json")
    w = traction.World(traction.load_level("city"))
    for place in ("exact", "nearest"):
        with pytest.raises(ValueError, match=r'a "buggy" \(100 x 100 m\) does not fit at \(70, 8\): it overlaps wall id 0'):
            w.add_vehicle(huge, spawn=0, place=place)
    assert w.vehicles() == []
    with pytest.raises(ValueError, match="does not fit at"):
        traction.RaceEnv(level="city", vehicle=huge).reset(seed=1)
    with pytest.raises(ValueError, match="does not fit at"):
        traction.VectorRaceEnv(2, level="city", vehicle=huge).reset(seed=1)


def test_env_resets_start_every_car_where_it_fits_this_side_of_the_walls():
    # A 50 m jitter from spawn 0 (8 m from the outer wall) and three rivals
    # on the spawns the agent may stand on.
    env = traction.RaceEnv(level="city", opponents=3, start_jitter_m=50.0)
    for seed in range(40):
        env.reset(seed=seed)
        x, y = env.state().position
        assert 0 < x < 328 and 0 < y < 228, (seed, x, y)
    env.close()
