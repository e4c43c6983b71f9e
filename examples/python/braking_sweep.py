"""A parameter sweep on Dask, plotted without a notebook or matplotlib: the
buggy's braking distance from 100 km/h against its tyres' peak mu, each point
a task, drawn with traction's own renderer.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/braking_sweep.py [OUT.png] [--scheduler ADDR]
"""
import sys

import traction
import traction.sweep


def main() -> None:
    out = next((a for a in sys.argv[1:] if a.endswith(".png")), "braking_sweep.png")
    mus = [0.3 + 0.1 * k for k in range(13)]  # 0.3 .. 1.5
    from dask.distributed import Client, LocalCluster

    if "--scheduler" in sys.argv:
        client_cm = Client(sys.argv[sys.argv.index("--scheduler") + 1])
        cluster_cm = None
    else:
        cluster_cm = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None, host="127.0.0.1")
        client_cm = Client(cluster_cm)
    with client_cm as client:
        points = traction.sweep.braking_sweep(mus, client)
    if cluster_cm is not None:
        cluster_cm.close()
    for p in points:
        print(f"peak mu {p['peak_mu']:.1f}: {p['distance_m']:6.1f} m in {p['time_s']:.2f} s")
    traction.sweep.plot_braking(points, out)
    print(f"plot: {out}")


if __name__ == "__main__":  # the workers are processes that import this file
    main()
