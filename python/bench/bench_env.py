"""Throughput of RaceEnv and VectorRaceEnv (docs/performance.md, "Python").

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_env.py [--quick]

Also: VectorRaceEnv(64) with the default threads (traction.default_env_threads),
and a reset onto a new generated track (RaceEnv(level="random"): generation,
level and World), without opponents and with one (its course).

Random actions (pre-drawn), episodes of max_steps=1000 (resets included),
the city level, the buggy, 60 Hz, one World tick per step. Prints steps/s
and the Python overhead per RaceEnv.step (its time less the same step's
C++ work, measured as VectorRaceEnv(64, threads=1)'s per env)."""
import sys
import time

import numpy as np

import traction


def best_of(runs, f):
    return min(f() for _ in range(runs))


def single(obs, steps):
    env = traction.RaceEnv(obs=obs, max_steps=1000)
    actions = np.random.default_rng(0).uniform([-1, 0, 0], [1, 1, 1], size=(steps, 3)).astype(np.float32)
    env.reset(seed=0)

    def run():
        t = time.perf_counter()
        for a in actions:
            _, _, te, tr, _ = env.step(a)
            if te or tr:
                env.reset()
        return time.perf_counter() - t

    return steps / best_of(3, run)


def vector(n, threads, steps, obs="state"):
    vec = traction.VectorRaceEnv(n, obs=obs, max_steps=1000, threads=threads)
    actions = np.random.default_rng(0).uniform([-1, 0, 0], [1, 1, 1], size=(steps, n, 3)).astype(np.float32)
    vec.reset(seed=0)

    def run():
        t = time.perf_counter()
        for a in actions:
            vec.step(a)
        return time.perf_counter() - t

    return n * steps / best_of(3, run)


def random_resets(n, style="circuit", opponents=0):
    """Mean wall and process CPU time of a reset onto a new generated track (seeds 0..n-1)."""
    env = traction.RaceEnv(level="random", style=style, opponents=opponents)
    env.reset(seed=10_000)  # warm up
    t, c = time.perf_counter(), time.process_time()
    for s in range(n):
        env.reset(seed=s)
    return (time.perf_counter() - t) / n, (time.process_time() - c) / n


def world_ticks(ticks):
    w = traction.World(traction.load_level("city"))
    car = w.add_vehicle("buggy")
    w.set_input(car, throttle=0.5, steer=0.2)

    def run():
        t = time.perf_counter()
        w.step(ticks)
        return time.perf_counter() - t

    return ticks / best_of(3, run)


def main():
    quick = "--quick" in sys.argv
    k = 5 if quick else 1
    ticks = world_ticks(60000 // k)
    state = single("state", 40000 // k)
    pixels = single("pixels", 10000 // k)
    cxx = vector(64, 1, 600 // k)
    vec = vector(64, 2, 1500 // k)
    vec_pixels = vector(64, 2, 100 // k, obs="pixels")
    vec_default = vector(64, 0, 1500 // k)
    resets = {st: random_resets(40 // k, st) for st in ("circuit", "rally", "city")}
    course = random_resets(max(2, 6 // k), "circuit", opponents=1)
    overhead_us = 1e6 / state - 1e6 / cxx
    print(f"World.step, city, 1 buggy:          {ticks:10,.0f} ticks/s  ({1e6 / ticks:.2f} us)")
    print(f"RaceEnv state, single:               {state:10,.0f} steps/s  ({1e6 / state:.1f} us a step)")
    print(f"  its C++ work (VectorRaceEnv(64), 1 thread): {cxx:,.0f} env-steps/s ({1e6 / cxx:.1f} us);"
          f" Python overhead {overhead_us:.1f} us a step")
    print(f"RaceEnv pixels 96x96x3, single:      {pixels:10,.0f} steps/s  ({1e6 / pixels:.1f} us a step)")
    print(f"VectorRaceEnv(64) state, 2 threads:  {vec:10,.0f} env-steps/s")
    print(f"VectorRaceEnv(64) pixels, 2 threads: {vec_pixels:10,.0f} env-steps/s")
    print(f"VectorRaceEnv(64) state, default ({traction.default_env_threads()} thread(s) now): {vec_default:10,.0f} env-steps/s")
    for st, (wall, cpu) in resets.items():
        print(f"reset onto a new {st:7s} track, no opponents: {1e3 * wall:6.1f} ms wall, {1e3 * cpu:6.1f} ms CPU")
    print(f"reset onto a new circuit with 1 opponent (its course): {1e3 * course[0]:6.0f} ms wall, {1e3 * course[1]:6.0f} ms CPU")
    return 0


if __name__ == "__main__":
    sys.exit(main())
