#!/usr/bin/env python3
"""The clearance of the PA-10 against a standing operator over a grid of two of its joints
(the others held at the scene's start pose), plotted with matplotlib to a PNG.

    PYTHONPATH=build/lib/python python3 tools/examples/clearance_map.py --out clearance.png

The operator stands 0.85 m in front of the arm (pa10_human_scene.py). One batch query gives
the clearance of all grid configurations; the contour marks the planner's 0.15 m margin, the
dashed line the straight start -> goal motion of the planning example."""

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import hriprox  # noqa: E402
from pa10_human_scene import MARGIN, make_scene, start_and_goal  # noqa: E402


def clearance_grid(service, robot, arm, joints, n, pose):
    """Grid of n x n configurations over the limits of the two joints; returns the two axes
    (rad) and the clearance (m) with shape (n, n), rows along the second joint."""
    i, j = (arm.coordinate_names.index(name) for name in joints)
    xs = np.linspace(arm.lower[i], arm.upper[i], n)
    ys = np.linspace(arm.lower[j], arm.upper[j], n)
    q = np.tile(pose, (n * n, 1))
    q[:, i] = np.tile(xs, n)
    q[:, j] = np.repeat(ys, n)
    return xs, ys, service.clearance(robot, q, details=False)["distance"].reshape(n, n)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default="clearance_map.png", help="PNG file to write")
    p.add_argument("--joints", nargs=2, default=["S1", "S2"], help="the two joints of the grid")
    p.add_argument("--grid", type=int, default=121, help="samples per joint")
    p.add_argument("--backend", default="analytic", help="one of hriprox.backend_names()")
    p.add_argument("--data", help="also save the axes and the clearance to this .npz file")
    args = p.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt

    service, robot, arm, _ = make_scene(args.backend)
    start, goal = start_and_goal()
    for name in args.joints:
        if name not in arm.coordinate_names:
            p.error(f"--joints: {name} is not a PA-10 joint ({', '.join(arm.coordinate_names)})")
    xs, ys, d = clearance_grid(service, robot, arm, args.joints, args.grid, start)
    if args.data:
        np.savez(args.data, x=xs, y=ys, clearance=d, joints=np.array(args.joints), pose=start)

    fig, ax = plt.subplots(figsize=(7, 5.5), dpi=120)
    extent = np.rad2deg([xs[0], xs[-1], ys[0], ys[-1]])
    image = ax.imshow(d, origin="lower", extent=extent, aspect="auto", cmap="viridis", vmin=min(0.0, d.min()))
    fig.colorbar(image, ax=ax, label="clearance to the operator (m)")
    ax.contour(np.rad2deg(xs), np.rad2deg(ys), d, levels=[MARGIN], colors="red", linewidths=1.5)
    ax.contour(np.rad2deg(xs), np.rad2deg(ys), d, levels=[0.0], colors="white", linewidths=1.0)
    i, j = (arm.coordinate_names.index(name) for name in args.joints)
    ax.plot(np.rad2deg([start[i], goal[i]]), np.rad2deg([start[j], goal[j]]), "w--", linewidth=1)
    ax.set_xlabel(f"{args.joints[0]} (deg)")
    ax.set_ylabel(f"{args.joints[1]} (deg)")
    ax.set_title(f"PA-10 clearance to a standing operator ({args.backend}; red: {MARGIN} m, white: contact)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"{args.out}: {args.grid} x {args.grid} configurations, clearance {d.min():.3f} .. {d.max():.3f} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
