"""A numpy baseline for traction's RaceEnv: the cross-entropy method (CEM) on a
linear policy over the state observation, trained on generated tracks (a new
one per candidate and iteration) and scored on held-out seeds.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_cem.py [--quick] [--out curve.csv]

The policy: steer = tanh(w_s . x + b_s), gas and brake = sigmoid(...), with x
the observation scaled by its bounds. Each iteration samples `population`
parameter vectors from a diagonal Gaussian, runs each for `steps` steps on
its own generated track (VectorRaceEnv, one env per candidate, all in C++ on
the thread pool), keeps the best `elite` and refits the Gaussian to them.
Prints (and with --out writes) the learning curve: the mean and best return
against env steps and wall time; then laps completed on 20 held-out tracks
within the default time limit. --quick (the ctest test): a few iterations,
under a minute; it exits 1 unless the policy improved.
"""
import argparse
import csv
import sys
import time

import numpy as np

import traction

HELD_OUT = range(1_000_000, 1_000_020)  # seeds never trained on


def policy_actions(params, obs, scale):
    """params (P, (n+1)*3), obs (P, n): the P candidates' actions (P, 3)."""
    p, n = obs.shape
    w = params[:, : n * 3].reshape(p, n, 3)
    b = params[:, n * 3:]
    z = np.einsum("pn,pna->pa", obs / scale, w) + b
    steer = np.tanh(z[:, 0])
    gas = 1.0 / (1.0 + np.exp(-z[:, 1]))
    brake = 1.0 / (1.0 + np.exp(-z[:, 2]))
    return np.stack([steer, gas, brake], axis=1).astype(np.float32)


def evaluate(vec, params, scale, seed, steps):
    """Each candidate's return over `steps` steps from reset(seed) (one episode: max_steps = steps)."""
    obs, _ = vec.reset(seed=seed)
    total = np.zeros(vec.num_envs)
    alive = np.ones(vec.num_envs, dtype=bool)
    for _ in range(steps):
        obs, r, te, tr, _ = vec.step(policy_actions(params, obs, scale))
        total += r * alive
        alive &= ~(te | tr)
        if not alive.any():
            break
    return total


def held_out_laps(mean, style, scale):
    """Laps the mean policy completes on the held-out tracks within each one's default time limit."""
    params = np.tile(mean, (len(HELD_OUT), 1))
    return sum(traction.env.episode_laps(lambda obs: policy_actions(params, obs, scale), HELD_OUT[0], len(HELD_OUT),
                                         level="random", style=style))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="a few iterations (the test): exit 1 unless it improved")
    ap.add_argument("--iterations", type=int, default=30)
    ap.add_argument("--population", type=int, default=48)
    ap.add_argument("--elite", type=int, default=8)
    ap.add_argument("--steps", type=int, default=1500, help="steps per evaluation (25 s at 60 Hz)")
    ap.add_argument("--style", default="circuit", choices=("circuit", "rally", "city"))
    ap.add_argument("--out", help="write the learning curve as CSV")
    ap.add_argument("--no-held-out", action="store_true")
    args = ap.parse_args(argv)
    if args.quick:
        args.iterations, args.population, args.elite, args.steps = 6, 24, 5, 600

    rng = np.random.default_rng(0)
    vec = traction.VectorRaceEnv(args.population, level="random", style=args.style, max_steps=args.steps)
    low, high = vec.single_observation_space.low, vec.single_observation_space.high
    scale = np.maximum(np.abs(low), np.abs(high)).astype(np.float64)
    n = vec.single_observation_space.shape[0]
    dim = (n + 1) * 3
    mean = np.zeros(dim)
    mean[n * 3 + 1] = 1.0  # start leaning on the gas
    std = np.full(dim, 0.5)
    curve = []
    t0 = time.perf_counter()
    env_steps = 0
    for it in range(args.iterations):
        params = mean + std * rng.standard_normal((args.population, dim))
        returns = evaluate(vec, params, scale, seed=1000 * it, steps=args.steps)
        env_steps += args.population * args.steps
        elite = params[np.argsort(returns)[-args.elite:]]
        mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.02
        row = dict(iteration=it + 1, env_steps=env_steps, wall_s=round(time.perf_counter() - t0, 2),
                   mean_return=round(float(returns.mean()), 2), best_return=round(float(returns.max()), 2))
        curve.append(row)
        print(f"iteration {row['iteration']:3d}  env steps {env_steps:9,d}  {row['wall_s']:7.1f} s  "
              f"mean return {row['mean_return']:8.1f}  best {row['best_return']:8.1f}", flush=True)
    if args.out:
        with open(args.out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(curve[0]))
            w.writeheader()
            w.writerows(curve)
    if not args.no_held_out and not args.quick:
        print(f"held-out: {held_out_laps(mean, args.style, scale)} laps on {len(HELD_OUT)} tracks "
              f"(seeds {HELD_OUT[0]}..{HELD_OUT[-1]}, each within its default time limit)")
    if args.quick:
        first, last = curve[0]["mean_return"], curve[-1]["mean_return"]
        print(f"quick: mean return {first} -> {last}")
        return 0 if last > first + 10.0 else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
