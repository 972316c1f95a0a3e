"""Pictures of runs, headless (matplotlib's Agg): the cloud at chosen times
(bin/sphCloudSnapshots) and the free surfaces of several cases side by side
(bin/sphFreeSurfaces)."""

import os
import sys

from . import foamcase


def pyplot():
    """matplotlib's pyplot on the headless Agg back end"""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    return plt


def cloud_snapshots(case, cloud, times, output, vectors=False, vmax=None, dpi=110,
                    ymax=None, size=None):
    """One panel per time (the written time nearest to each asked for):
    fluid particles coloured by |U|, wall particles grey, from the .vtp
    series VTK/<cloud>.pvd; exits naming the .pvd when there is none.
    ymax: top of the frame (default a little above the highest fluid
    particle); size: marker area in points^2 (default from the count)"""
    import numpy as np
    plt = pyplot()
    pvd = os.path.join(case, "VTK", cloud + ".pvd")
    if not os.path.isfile(pvd):
        sys.exit(f"sphCloudSnapshots: no {pvd}")
    series = foamcase.read_pvd(pvd)
    if not series:
        sys.exit(f"sphCloudSnapshots: {pvd} lists no data sets")

    frames = []
    for t in times:
        tw, f = min(series, key=lambda s: abs(s[0] - t))
        x, a = foamcase.read_vtp(f)
        frames.append((tw, x, a))
    allx = np.vstack([f[1] for f in frames])
    # Frame: the whole cloud across, up to a little above the highest fluid
    # (a tall tank would otherwise leave most of each panel empty)
    fluidx = np.vstack([f[1][f[2]["kind"] == 0] for f in frames])
    lo = allx[:, :2].min(axis=0)
    hi = allx[:, :2].max(axis=0)
    hi[1] = min(hi[1], fluidx[:, 1].max() + 0.15*(hi[0] - lo[0]))
    if ymax is not None:
        hi[1] = ymax
    vmax = vmax or max(np.linalg.norm(f[2]["U"][f[2]["kind"] == 0], axis=1).max()
                       for f in frames)

    n = len(frames)
    cols = min(n, 2)
    rows = (n + cols - 1)//cols
    span = hi - lo
    w = 6.0
    hgt = w*span[1]/max(span[0], 1e-30)
    fig, axes = plt.subplots(rows, cols, figsize=(w*cols + 1.5, hgt*rows + 0.8),
                             squeeze=False, constrained_layout=True)
    for ax in axes.flat[n:]:
        ax.axis("off")
    for ax, (tw, x, a) in zip(axes.flat, frames):
        fluid = a["kind"] == 0
        speed = np.linalg.norm(a["U"], axis=1)
        s = size or min(8.0, max(0.5, 20000.0/max(len(x), 1)))
        ax.scatter(x[~fluid, 0], x[~fluid, 1], s=s, c="0.6", linewidths=0)
        sc = ax.scatter(x[fluid, 0], x[fluid, 1], s=s, c=speed[fluid], cmap="jet",
                        vmin=0, vmax=vmax, linewidths=0)
        if vectors:
            step = max(1, fluid.sum()//1500)
            xf, uf = x[fluid][::step], a["U"][fluid][::step]
            ax.quiver(xf[:, 0], xf[:, 1], uf[:, 0], uf[:, 1], color="k",
                      scale=vmax*25, width=0.0015)
        ax.set_title(f"t = {tw:g} s")
        ax.set_aspect("equal")
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
    fig.colorbar(sc, ax=axes.ravel().tolist(), label="|U| (m/s)", shrink=0.8)
    fig.savefig(output, dpi=dpi)
    print(f"snapshots written to {output}: " +
          ", ".join(f"{f[0]:g}" for f in frames) + " s")


def free_surfaces(specs, times, output):
    """Cases CASE:FIELD on one mesh, one row each, one column per time:
    where the field exceeds 0.5 shaded, its 0.5 contour in the case's
    colour, the other cases' 0.5 contours dashed"""
    plt = pyplot()
    import matplotlib.tri as mtri

    colours = ['tab:blue', 'tab:red', 'tab:green', 'tab:orange']
    data = []
    for spec in specs:
        case, field = spec.rsplit(':', 1)
        x, y = foamcase.cell_centres(case)
        tri = mtri.Triangulation(x, y)
        fields = {}
        for t in times:
            d = foamcase.time_dir_at(case, t)
            p = os.path.join(case, d, field) if d else None
            if p and os.path.exists(p):
                v = foamcase.read_internal(p)
                fields[t] = v if isinstance(v, list) else [v]*len(x)
            else:
                print('no %s at t = %g in %s' % (field, t, case))
        data.append((os.path.basename(os.path.normpath(case)), field, tri, fields))

    nr, nc = len(data), len(times)
    fig, axes = plt.subplots(nr, nc, figsize=(3.6*nc, 3.2*nr), squeeze=False)
    for r, (label, field, tri, fields) in enumerate(data):
        for c, t in enumerate(times):
            ax = axes[r][c]
            if t in fields:
                ax.tricontourf(tri, fields[t], levels=[0.5, 2], colors=['#d6e6f5'])
            for k, (l2, f2, tri2, fields2) in enumerate(data):
                if t in fields2:
                    ax.tricontour(tri2, fields2[t], levels=[0.5],
                                  colors=colours[k % len(colours)],
                                  linewidths=1.6 if k == r else 0.8,
                                  linestyles='-' if k == r else '--')
            ax.set_aspect('equal')
            # Centres are half a cell inside the tank
            ax.set_xlim(0, max(tri.x) + min(tri.x))
            ax.set_ylim(0, max(tri.y) + min(tri.y))
            ax.set_title('%s %s, t = %g s' % (label, field, t), fontsize=9)
            ax.tick_params(labelsize=7)
    handles = [plt.Line2D([], [], color=colours[k % len(colours)],
                          label='%s %s = 0.5' % (l, f))
               for k, (l, f, _, _) in enumerate(data)]
    fig.legend(handles=handles, loc='lower center', ncol=len(data), fontsize=9)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(output, dpi=110)
    print('plot written to', output)
