"""Reference PPO for traction's RaceEnv: PyTorch (Debian's python3-torch, which
`bash tools/build.sh deps-train` installs; no test needs it), the state
observation, a new generated track for every episode.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_ppo.py [--steps 2000000] [--out ppo.csv]

Clipped-objective PPO (Schulman et al. 2017) with a Gaussian policy over the
continuous [steer, gas, brake] (squashed: tanh for the steer, a sigmoid for
gas and brake), a separate value network, GAE(lambda) advantages,
observations scaled by their bounds and rewards by a running return
scale. The envs: VectorRaceEnv(--envs, level="random", style=--style), the
next-step autoreset of Gymnasium 1.0 (the step after a finished episode
resets that env, its reward 0, and is left out of the loss). Prints (and
with --out writes) reward per episode against env steps and wall time;
at the end, laps completed on 20 held-out tracks (seeds never trained on)
within each one's default time limit, driving the policy's mean action.
"""
import argparse
import csv
import sys
import time

import numpy as np

import traction

try:
    import torch
    from torch import nn
except ImportError:  # pragma: no cover - only deps-train installs it
    sys.exit("train_ppo.py needs PyTorch: bash tools/build.sh deps-train (Debian's python3-torch)")

HELD_OUT = range(1_000_000, 1_000_020)


def mlp(n_in, n_out, hidden=64):
    return nn.Sequential(nn.Linear(n_in, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(),
                         nn.Linear(hidden, n_out))


class Agent(nn.Module):
    def __init__(self, n_obs, n_act):
        super().__init__()
        self.pi = mlp(n_obs, n_act)
        self.v = mlp(n_obs, 1)
        self.log_std = nn.Parameter(torch.full((n_act,), -0.5))
        with torch.no_grad():  # start on the gas, off the brake (both at 0.5 the car stands still)
            self.pi[-1].bias.copy_(torch.tensor([0.0, 1.5, -2.0]))

    def dist(self, x):
        return torch.distributions.Normal(self.pi(x), self.log_std.exp())


def squash(u):
    """Pre-activations to the env's actions: steer tanh, gas and brake sigmoid."""
    a = np.empty_like(u, dtype=np.float32)
    a[:, 0] = np.tanh(u[:, 0])
    a[:, 1:] = 1.0 / (1.0 + np.exp(-u[:, 1:]))
    return a


def held_out_laps(agent, scale, style, ticks_per_step):
    """Laps the policy's mean action completes on the held-out tracks within each one's default time limit."""
    def policy(obs):
        with torch.no_grad():
            return squash(agent.pi(torch.as_tensor(obs / scale, dtype=torch.float32)).numpy())

    return sum(traction.env.episode_laps(policy, HELD_OUT[0], len(HELD_OUT), level="random", style=style,
                                         ticks_per_step=ticks_per_step))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=2_000_000, help="env steps in all")
    ap.add_argument("--envs", type=int, default=16)
    ap.add_argument("--rollout", type=int, default=256, help="steps per env between updates")
    ap.add_argument("--style", default="circuit", choices=("circuit", "rally", "city"))
    ap.add_argument("--ticks-per-step", type=int, default=4, help="World ticks an action is held (4: 15 Hz)")
    ap.add_argument("--lr", type=float, default=3e-4)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", help="write the learning curve as CSV")
    args = ap.parse_args(argv)

    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    vec = traction.VectorRaceEnv(args.envs, level="random", style=args.style, ticks_per_step=args.ticks_per_step,
                                 stuck_seconds=10.0)
    space = vec.single_observation_space
    scale = np.maximum(np.abs(space.low), np.abs(space.high))
    n_obs, n_act = space.shape[0], 3
    agent = Agent(n_obs, n_act)
    opt = torch.optim.Adam(agent.parameters(), lr=args.lr)
    gamma, lam, clip, epochs, minibatches = 0.99, 0.95, 0.2, 4, 8

    obs, _ = vec.reset(seed=args.seed)
    obs = obs.copy()
    ret_scale, ret_run = 1.0, np.zeros(args.envs)
    ep_return = np.zeros(args.envs)
    curve, t0, steps = [], time.perf_counter(), 0
    T, N = args.rollout, args.envs
    while steps < args.steps:
        b_obs = np.zeros((T, N, n_obs), np.float32)
        b_u = np.zeros((T, N, n_act), np.float32)
        b_logp = np.zeros((T, N), np.float32)
        b_rew = np.zeros((T, N), np.float32)
        b_done = np.zeros((T, N), np.float32)
        b_valid = np.ones((T, N), np.float32)  # 0 for a next-step reset (its action ignored)
        b_val = np.zeros((T + 1, N), np.float32)
        pending = np.zeros(N, dtype=bool)
        for t in range(T):
            x = torch.as_tensor(obs / scale, dtype=torch.float32)
            with torch.no_grad():
                d = agent.dist(x)
                u = d.sample()
                b_logp[t] = d.log_prob(u).sum(-1).numpy()
                b_val[t] = agent.v(x).squeeze(-1).numpy()
            b_obs[t], b_u[t] = x.numpy(), u.numpy()
            b_valid[t] = ~pending
            nobs, r, te, tr, infos = vec.step(squash(u.numpy()))
            done = te | tr
            ep_return += r
            ret_run = ret_run * gamma + r
            ret_scale = 0.99 * ret_scale + 0.01 * float(np.std(ret_run) + 1e-6)
            b_rew[t] = r / max(ret_scale, 1e-3)
            b_done[t] = te  # truncation bootstraps from the value (below: next obs' value)
            for i in np.flatnonzero(done):
                curve.append(dict(env_steps=steps + (t + 1) * N, wall_s=round(time.perf_counter() - t0, 1),
                                  episode_return=round(float(ep_return[i]), 1), laps=int(infos["laps"][i])))
                ep_return[i] = 0.0
                ret_run[i] = 0.0
            pending = done
            obs = nobs.copy()
        with torch.no_grad():
            b_val[T] = agent.v(torch.as_tensor(obs / scale, dtype=torch.float32)).squeeze(-1).numpy()
        adv = np.zeros((T, N), np.float32)
        last = np.zeros(N, np.float32)
        for t in reversed(range(T)):
            # A step whose next one is a reset ends its episode there: no bootstrap across it
            # (truncated episodes lose their tail's value: a small bias, kept simple).
            nxt = b_val[t + 1] * (1.0 - b_done[t]) * (b_valid[t + 1] if t + 1 < T else 1.0)
            delta = b_rew[t] + gamma * nxt - b_val[t]
            last = delta + gamma * lam * (1.0 - b_done[t]) * last * (b_valid[t + 1] if t + 1 < T else 1.0)
            adv[t] = last
        ret = adv + b_val[:T]
        mask = b_valid.reshape(-1) > 0
        X = torch.as_tensor(b_obs.reshape(-1, n_obs)[mask])
        U = torch.as_tensor(b_u.reshape(-1, n_act)[mask])
        LP = torch.as_tensor(b_logp.reshape(-1)[mask])
        A = torch.as_tensor(adv.reshape(-1)[mask])
        A = (A - A.mean()) / (A.std() + 1e-8)
        R = torch.as_tensor(ret.reshape(-1)[mask])
        for _ in range(epochs):
            for idx in torch.randperm(len(X)).chunk(minibatches):
                d = agent.dist(X[idx])
                ratio = (d.log_prob(U[idx]).sum(-1) - LP[idx]).exp()
                pg = -torch.min(ratio * A[idx], ratio.clamp(1 - clip, 1 + clip) * A[idx]).mean()
                vf = ((agent.v(X[idx]).squeeze(-1) - R[idx]) ** 2).mean()
                loss = pg + 0.5 * vf - 0.001 * d.entropy().sum(-1).mean()
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), 0.5)
                opt.step()
        steps += T * N
        recent = curve[-20:]
        if recent:
            print(f"env steps {steps:9,d}  {time.perf_counter() - t0:7.0f} s  episodes {len(curve):5d}  "
                  f"mean return (last 20) {np.mean([c['episode_return'] for c in recent]):8.1f}  "
                  f"laps {np.mean([c['laps'] for c in recent]):.2f}", flush=True)
    if args.out and curve:
        with open(args.out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(curve[0]))
            w.writeheader()
            w.writerows(curve)
    print(f"held-out: {held_out_laps(agent, scale, args.style, args.ticks_per_step)} laps on {len(HELD_OUT)} tracks")
    return 0


if __name__ == "__main__":
    sys.exit(main())
