"""A picture of a sweep (matplotlib): each link a bar or plate of its own colour, fixed pivots marked,
sliders as blocks on their guides, the traced point on every pose coloured by the drive's value, and
a 3-D mechanism in three projections; over the first pose, the library's debug-draw data (joint
symbols by type, limits and their nearness, open joints), as every front end draws it."""
from dataclasses import dataclass
from typing import List, Tuple

import numpy

from .reports import (DRAW_GAP, DRAW_LIMIT, DRAW_TARGET, DRAW_TARGET_LINE, STYLE_NEAR_LIMIT, STYLE_OPEN, STYLE_UNREACHABLE,
                      DebugDraw)
from .sweep import Sweep, rotate, world_point

AXIS_NAMES = "xyz"
GHOST_POSES = 8  # poses drawn faintly behind the highlighted one


@dataclass
class PlotSummary:
    """What was drawn, for the caller and the tests."""

    solved: int
    skipped: int
    projections: List[Tuple[str, str]]
    links: int
    fixed_pivots: int
    sliders: int
    drawn_segments: int = 0  # of the library's debug-draw data, per projection
    open_joints: int = 0     # joints drawn open (a gap between their anchors)
    near_limit_joints: int = 0


def _projections(sweep: Sweep) -> List[Tuple[int, int]]:
    """Three projections when the mechanism spans all three axes, else its plane's two axes."""
    points = [p for p in sweep.traced] + list(sweep.fixed_pivots)
    for poses in sweep.poses[:: max(1, len(sweep.poses) // GHOST_POSES)]:
        for body, local in sweep.link_points.items():
            points.extend(world_point(poses, body, p) for p in local)
    extent = numpy.ptp(numpy.asarray(points), axis=0) if points else numpy.ones(3)
    if extent.min() > 0.05 * extent.max():
        return [(0, 1), (0, 2), (1, 2)]
    first, second = sorted(numpy.argsort(extent)[1:])
    return [(int(first), int(second))]


def _outline(points: numpy.ndarray, i: int, j: int) -> numpy.ndarray:
    """A link's joint points as a closed outline in the projection (a bar for two points)."""
    if len(points) <= 2:
        return points
    centre = points.mean(axis=0)
    order = numpy.argsort(numpy.arctan2(points[:, j] - centre[j], points[:, i] - centre[i]))
    ordered = points[order]
    return numpy.vstack([ordered, ordered[:1]])


def _link_world(sweep: Sweep, poses: numpy.ndarray, body: int) -> numpy.ndarray:
    return numpy.asarray([world_point(poses, body, p) for p in sweep.link_points[body]])


def _segment_look(kind: int, style: int):
    """Colour, line style and width of a debug-draw segment: the library's classes, as every front end
    shows them (docs/editor.md): open joints dashed yellow, limits orange (red near them), targets
    green (red when unreachable), axes and symbols thin black."""
    if kind == DRAW_GAP or style & STYLE_OPEN:
        return "#e6b800", "--", 1.6
    if kind in (DRAW_TARGET, DRAW_TARGET_LINE):
        return ("red" if style & STYLE_UNREACHABLE else "green"), ("-" if kind == DRAW_TARGET else ":"), 1.2
    if style & STYLE_NEAR_LIMIT:
        return "red", "-", 1.2
    if kind == DRAW_LIMIT:
        return "darkorange", "-", 1.0
    return "black", "-", 0.6


def _draw_debug(ax, drawing: DebugDraw, i: int, j: int):
    for ends, kind, style in zip(drawing.segments, drawing.segment_kind, drawing.segment_style):
        colour, line, width = _segment_look(int(kind), int(style))
        ax.plot(ends[:, i], ends[:, j], color=colour, linestyle=line, linewidth=width, zorder=9)


def _draw_projection(ax, sweep: Sweep, i: int, j: int, colours, drive_norm, drive_map, scale: float):
    step = max(1, len(sweep.poses) // GHOST_POSES)
    for poses in sweep.poses[::step]:
        for body in sweep.link_points:
            outline = _outline(_link_world(sweep, poses, body), i, j)
            ax.plot(outline[:, i], outline[:, j], color="0.75", linewidth=1.0, zorder=1)
    shown = sweep.poses[0]
    for k, body in enumerate(sorted(sweep.link_points)):
        world = _link_world(sweep, shown, body)
        outline = _outline(world, i, j)
        colour = colours(k % colours.N)
        if len(world) > 2:
            ax.fill(outline[:, i], outline[:, j], color=colour, alpha=0.35, zorder=2)
        ax.plot(outline[:, i], outline[:, j], color=colour, linewidth=4.0, solid_capstyle="round", zorder=3)
        ax.plot(world[:, i], world[:, j], "o", color="white", markeredgecolor="black", markersize=4, zorder=4)
        centre = world.mean(axis=0)
        ax.annotate(sweep.body_names[body], (centre[i], centre[j]), fontsize=7, color=colour, zorder=6,
                    xytext=(4, 4), textcoords="offset points", fontweight="bold")
    for slider in sweep.sliders:
        axis = rotate(shown[slider.body_a][3:], slider.axis_a) if slider.body_a >= 0 else numpy.asarray(slider.axis_a, float)
        axis = axis / numpy.linalg.norm(axis)
        along = [numpy.dot(world_point(p, slider.body_b, slider.anchor_b) - world_point(p, slider.body_a, slider.anchor_a), axis)
                 for p in sweep.poses]
        base = world_point(shown, slider.body_a, slider.anchor_a)
        ends = numpy.asarray([base + (min(along) - 0.1 * scale) * axis, base + (max(along) + 0.1 * scale) * axis])
        ax.plot(ends[:, i], ends[:, j], color="black", linestyle="--", linewidth=1.2, zorder=2)
        block = world_point(shown, slider.body_b, slider.anchor_b)
        u = numpy.array([axis[i], axis[j]])
        u = u / numpy.linalg.norm(u) if numpy.linalg.norm(u) > 1e-9 else numpy.array([1.0, 0.0])
        v = numpy.array([-u[1], u[0]])
        half_length, half_width = 0.05 * scale, 0.025 * scale
        centre = numpy.array([block[i], block[j]])
        corners = [centre + a * half_length * u + b * half_width * v for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1))]
        corners = numpy.asarray(corners)
        ax.fill(corners[:, 0], corners[:, 1], color="0.3", zorder=5)
    if sweep.fixed_pivots:
        pivots = numpy.asarray(sweep.fixed_pivots)
        ax.plot(pivots[:, i], pivots[:, j], "^", color="black", markersize=11, zorder=7, linestyle="none", label="fixed pivot")
    if sweep.drawing is not None:
        _draw_debug(ax, sweep.drawing, i, j)
    traced = numpy.asarray(sweep.traced)
    ax.plot(traced[:, i], traced[:, j], color="0.2", linewidth=1.0, zorder=4)
    ax.scatter(traced[:, i], traced[:, j], c=sweep.values, cmap=drive_map, norm=drive_norm, s=14, zorder=8,
               edgecolors="none", label=sweep.traced_label)
    ax.set_xlabel(f"{AXIS_NAMES[i]} (mm)")
    ax.set_ylabel(f"{AXIS_NAMES[j]} (mm)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)


def draw(sweep: Sweep, output: str, title: str) -> PlotSummary:
    """Writes the picture of `sweep` to `output` (PNG, SVG or PDF by its extension)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not sweep.poses:
        raise ValueError(f"no drive value of {sweep.drive_name} converged: nothing to draw")
    projections = _projections(sweep)
    fig, axes = plt.subplots(1, len(projections), figsize=(6.5 * len(projections) + 1.0, 6.0), squeeze=False)
    drive_map = plt.get_cmap("viridis")
    drive_norm = matplotlib.colors.Normalize(vmin=float(sweep.values.min()), vmax=float(sweep.values.max()) + 1e-12)
    traced = numpy.asarray(sweep.traced)
    scale = float(max(numpy.ptp(traced, axis=0).max(), 1.0))
    for ax, (i, j) in zip(axes[0], projections):
        links = plt.get_cmap("tab10" if len(sweep.link_points) <= 10 else "tab20")
        _draw_projection(ax, sweep, i, j, links, drive_norm, drive_map, scale)
    axes[0][0].legend(loc="upper left", fontsize=8, framealpha=0.8)
    colour_key = fig.colorbar(matplotlib.cm.ScalarMappable(norm=drive_norm, cmap=drive_map), ax=list(axes[0]), shrink=0.8)
    colour_key.set_label(f"{sweep.drive_name} ({sweep.drive_unit})")
    skipped = f", {sweep.skipped} not converged" if sweep.skipped else ""
    fig.suptitle(f"{title}: {sweep.drive_name} {sweep.values.min():g} to {sweep.values.max():g} {sweep.drive_unit}, "
                 f"{len(sweep.poses)} solved poses{skipped}")
    fig.savefig(output, dpi=110)
    plt.close(fig)
    drawing = sweep.drawing
    segments = len(drawing.segments) if drawing is not None else 0
    def joints_with(style):
        return len({int(joint) for joint, s in zip(drawing.segment_joint, drawing.segment_style) if s & style and joint >= 0}) if drawing else 0
    return PlotSummary(len(sweep.poses), sweep.skipped, [(AXIS_NAMES[i], AXIS_NAMES[j]) for i, j in projections],
                       len(sweep.link_points), len(sweep.fixed_pivots), len(sweep.sliders), segments, joints_with(STYLE_OPEN),
                       joints_with(STYLE_NEAR_LIMIT))
