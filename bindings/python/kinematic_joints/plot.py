"""Plot a mechanism swept through its drive range: link outlines and the path of a point."""
import math

from .reference import MECHANISMS


def _world(mechanism, body, local):
    pose = mechanism.body_pose(body)
    x, y, z, w = pose.rotation
    # Rotate `local` by the unit quaternion (x, y, z, w): v + 2 w (q x v) + 2 q x (q x v).
    qv = (x, y, z)
    c1 = (qv[1] * local[2] - qv[2] * local[1], qv[2] * local[0] - qv[0] * local[2], qv[0] * local[1] - qv[1] * local[0])
    c2 = (qv[1] * c1[2] - qv[2] * c1[1], qv[2] * c1[0] - qv[0] * c1[2], qv[0] * c1[1] - qv[1] * c1[0])
    return tuple(pose.position[i] + local[i] + 2 * w * c1[i] + 2 * c2[i] for i in range(3))


def sweep(name: str, steps: int = 180):
    """Solves the mechanism at `steps` drive values; returns (traced path, outlines at a few poses, plane axes)."""
    built = MECHANISMS[name]()
    m, drive = built.mechanism, built.joints[built.drive]
    lower, upper = built.drive_range
    plane = (0, 2) if name in ("gripper",) else ((0, 2) if name == "delta19" else (0, 1))
    path, frames = [], []
    for k in range(steps + 1):
        m.set_drive(drive, lower + (upper - lower) * k / steps)
        report = m.solve()
        if not report.converged:
            continue
        body, local = built.traced
        path.append(_world(m, built.bodies[body], local))
        if k % max(1, steps // 6) == 0:
            frames.append([[_world(m, built.bodies[b], p) for b, p in outline] for outline in built.outlines])
    m.close()
    return path, frames, plane


def plot(name: str, output: str, steps: int = 180):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path, frames, (i, j) = sweep(name, steps)
    fig, ax = plt.subplots(figsize=(7, 6))
    for n, frame in enumerate(frames):
        for outline in frame:
            ax.plot([p[i] for p in outline], [p[j] for p in outline], "-o", color=plt.cm.viridis(n / max(1, len(frames) - 1)),
                    alpha=0.6, markersize=3, linewidth=1.5)
    ax.plot([p[i] for p in path], [p[j] for p in path], color="crimson", linewidth=2, label="traced point")
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[i] + " (mm)")
    ax.set_ylabel("xyz"[j] + " (mm)")
    ax.set_title(f"{name}: swept through its drive range ({len(path)} solved poses)")
    ax.legend(loc="best")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    plt.close(fig)
    return len(path)
