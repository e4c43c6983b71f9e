"""Batch runs on Dask (python3-distributed): replays and parameter sweeps, each
point a task (docs/python.md, "Batch runs on Dask").

From the shell::

    python3 -m traction.sweep --local 2 --out results.jsonl levels/replays/*.json
    python3 -m traction.sweep --scheduler tcp://10.0.0.5:8786 REPLAYS...

writes one JSON line per replay, in the order given: ``replay`` (as given),
``state_hash`` (16 hex digits, as ``traction run`` prints it), ``summary``
(what ``traction run --summary`` writes for it) and ``expect`` (``"pass"`` or
``"fail"``: its expect block and the finite checks), or ``error`` for a file
that does not load. Exit status 0 when every replay passes, 1 when one fails,
2 when one does not load.

From Python::

    from dask.distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        rows = traction.sweep.run(["levels/replays/city_lap.json"], client)
        points = traction.sweep.braking_sweep([0.6, 0.8, 1.0, 1.2], client)

The functions a task runs live in this module, so workers import them (a
script that starts a LocalCluster needs the ``if __name__ == "__main__":``
guard: the workers are new processes that import it).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from typing import Any, Dict, Iterable, List, Optional, Sequence

import traction

# ---- tasks (run on the workers) ------------------------------------------------


def run_one(replay: str, path: Optional[str] = None) -> Dict[str, Any]:
    """One replay's line: plays ``path`` (default ``replay``), names it ``replay``."""
    try:
        summary = traction.run_replay(path or replay)
    except (traction.LoadError, ValueError, OSError) as e:
        return {"replay": replay, "error": str(e)}
    summary["replay"] = replay  # as given (the worker may have seen an absolute path)
    return {
        "replay": replay,
        "state_hash": summary["state_hash"],
        "summary": summary,
        "expect": "pass" if summary.get("expect", {}).get("passed", True) else "fail",
    }


_STRIP = {
    "format": "traction-level", "version": 1, "name": "brake_strip",
    "spawns": [{"position": [0, 0], "heading_deg": 0}],
}


def braking_distance(peak_mu: float, vehicle: str = "buggy", speed_mps: float = 27.72,
                     tick_hz: float = 120.0) -> Dict[str, float]:
    """Braking distance, m, and time, s, of ``vehicle`` with its tyres' ``peak_mu``
    replaced, from ``speed_mps`` on open asphalt with the brake pedal fully down
    (and the clutch's creep off: the throttle closed), to below 0.05 m/s."""
    d = json.loads(traction.load_vehicle(vehicle).to_json())
    d["tyres"]["peak_mu"] = float(peak_mu)
    car_def = traction.vehicle_from_json(json.dumps(d), f"{vehicle} (peak_mu {peak_mu})")
    world = traction.World(traction.level_from_json(json.dumps(_STRIP), "brake_strip"), tick_hz=tick_hz)
    car = world.add_vehicle(car_def)
    world.reset_vehicle(car, (0.0, 0.0), 0.0, velocity=(speed_mps, 0.0))
    world.set_input(car, brake=1.0)
    limit = int(120 * tick_hz)
    for _ in range(limit):
        world.step()
        if world.state(car).speed_mps < 0.05:
            break
    x, y = world.state(car).position
    return {"peak_mu": float(peak_mu), "speed_mps": speed_mps, "distance_m": math.hypot(x, y),
            "time_s": world.time_s, "state_hash": world.state_hash()}


# ---- on a client ----------------------------------------------------------------


def _progress_wanted() -> bool:
    """As the traction command's progress line: on a terminal, or as TRACTION_PROGRESS says."""
    env = os.environ.get("TRACTION_PROGRESS", "")
    return env[:1] != "0" if env else sys.stderr.isatty()


def _gather(client: Any, futures: List[Any], what: str) -> List[Any]:
    """The futures' results in order; on a terminal, once it has taken 2 s,
    a line on stderr counting the tasks done ("traction.sweep: 12 of 40
    replays"), rewritten in place and cleared at the end."""
    if not _progress_wanted() or not futures:
        return client.gather(futures)
    from dask.distributed import as_completed

    start, last, shown = time.monotonic(), 0.0, 0
    for done, _ in enumerate(as_completed(futures), 1):
        now = time.monotonic()
        if now - start >= 2.0 and now - last >= 0.2:
            line = f"traction.sweep: {done} of {len(futures)} {what}"
            sys.stderr.write("\r" + line.ljust(shown))
            sys.stderr.flush()
            last, shown = now, len(line)
    if shown:
        sys.stderr.write("\r" + " " * shown + "\r")
        sys.stderr.flush()
    return client.gather(futures)


def run(replays: Sequence[str], client: Any) -> List[Dict[str, Any]]:
    """Each replay a task on the Dask ``client``; the lines in input order."""
    replays = list(replays)
    paths = [os.path.abspath(r) for r in replays]
    futures = client.map(run_one, replays, paths, pure=False)
    return _gather(client, futures, "replays")


def sweep(function: Any, points: Iterable[Any], client: Any, **kwargs: Any) -> List[Any]:
    """``function(point, **kwargs)`` for each point, each a task; results in order.
    The function must be importable by the workers (defined in a module)."""
    futures = [client.submit(function, p, pure=False, **kwargs) for p in points]
    return _gather(client, futures, "points")


def braking_sweep(mus: Iterable[float], client: Any, **kwargs: Any) -> List[Dict[str, float]]:
    """braking_distance for each tyre peak μ, each a task."""
    return sweep(braking_distance, list(mus), client, **kwargs)


def plot_braking(points: Sequence[Dict[str, float]], path: str, width: int = 640, height: int = 420) -> None:
    """A PNG of braking distance against tyre μ, drawn with traction's own
    renderer (traction.Canvas; no matplotlib)."""
    c = traction.Canvas(width, height, (255, 255, 255))
    left, right, top, bottom = 70, 20, 40, 50
    xs = [p["peak_mu"] for p in points]
    ys = [p["distance_m"] for p in points]
    x0, x1 = min(xs), max(xs)
    y1 = max(ys) * 1.1
    x1 = x1 if x1 > x0 else x0 + 1

    def px(x: float) -> float:
        return left + (x - x0) / (x1 - x0) * (width - left - right)

    def py(y: float) -> float:
        return height - bottom - y / y1 * (height - top - bottom)

    axis, grid, ink = (60, 60, 60), (225, 225, 225), (200, 40, 40)
    for k in range(6):  # grid and numbers
        yv = y1 * k / 5
        c.line((left, py(yv)), (width - right, py(yv)), 1, grid)
        label = f"{yv:.0f}"
        c.text(left - 8 - traction.Canvas.text_width(label), int(py(yv)) - 3, label, axis)
    for xv in xs:
        c.line((px(xv), top), (px(xv), height - bottom), 1, grid)
        label = f"{xv:.2f}"
        c.text(int(px(xv)) - traction.Canvas.text_width(label) // 2, height - bottom + 8, label, axis)
    c.line((left, top), (left, height - bottom), 2, axis)
    c.line((left, height - bottom), (width - right, height - bottom), 2, axis)
    c.polyline([(px(x), py(y)) for x, y in zip(xs, ys)], 2, ink)
    for x, y in zip(xs, ys):
        c.fill_circle((px(x), py(y)), 4, ink)
    speed = points[0]["speed_mps"] if points else 0.0
    title = f"braking distance from {speed * 3.6:.0f} km/h, m"
    c.text((width - traction.Canvas.text_width(title, 2)) // 2, 12, title, axis, 2)
    c.text((width - traction.Canvas.text_width("tyre peak mu")) // 2, height - 20, "tyre peak mu", axis)
    c.save_png(path)


# ---- the command ------------------------------------------------------------------


def main(argv: Optional[Sequence[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="python3 -m traction.sweep",
                                description="Plays replays as tasks on a Dask cluster; one JSON line per replay.")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running cluster's scheduler (tcp://host:8786)")
    where.add_argument("--local", metavar="N", type=int, default=None,
                       help="a LocalCluster of N worker processes on this machine (default: 2)")
    p.add_argument("--out", metavar="FILE.jsonl", help="write the lines here (default: standard output)")
    p.add_argument("replays", nargs="+", metavar="REPLAY.json")
    args = p.parse_args(argv)

    from dask.distributed import Client, LocalCluster  # only the command needs Dask

    if args.scheduler:
        with Client(args.scheduler) as client:
            rows = run(args.replays, client)
    else:
        n = args.local or 2
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                          host="127.0.0.1") as cluster, Client(cluster) as client:
            rows = run(args.replays, client)
    text = "".join(json.dumps(r, sort_keys=True) + "\n" for r in rows)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    if any("error" in r for r in rows):
        for r in rows:
            if "error" in r:
                print(f"traction.sweep: {r['error']}", file=sys.stderr)
        return 2
    return 0 if all(r["expect"] == "pass" for r in rows) else 1


if __name__ == "__main__":
    # The tasks must come from the importable module traction.sweep, not from
    # this __main__ copy of it, so that the workers can import them.
    from traction.sweep import main as _main

    sys.exit(_main())
