"""Throughput of RaceEnv and VectorRaceEnv (docs/performance.md, "Python").

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_env.py [--quick]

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
    overhead_us = 1e6 / state - 1e6 / cxx
    print(f"World.step, city, 1 buggy:          {ticks:10,.0f} ticks/s  ({1e6 / ticks:.2f} us)")
    print(f"RaceEnv state, single:               {state:10,.0f} steps/s  ({1e6 / state:.1f} us a step)")
    print(f"  its C++ work (VectorRaceEnv(64), 1 thread): {cxx:,.0f} env-steps/s ({1e6 / cxx:.1f} us);"
          f" Python overhead {overhead_us:.1f} us a step")
    print(f"RaceEnv pixels 96x96x3, single:      {pixels:10,.0f} steps/s  ({1e6 / pixels:.1f} us a step)")
    print(f"VectorRaceEnv(64) state, 2 threads:  {vec:10,.0f} env-steps/s")
    print(f"VectorRaceEnv(64) pixels, 2 threads: {vec_pixels:10,.0f} env-steps/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
