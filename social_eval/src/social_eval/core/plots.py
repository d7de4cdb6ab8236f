"""PNG plots of episodes (matplotlib, Agg backend: no display needed).

* :func:`plot_paths`: top-down view of the walls, the people's tracks and the robot paths of several
  variants (e.g. with and without the social layer), with each variant's closest approach marked and
  the personal-space contours (the intrusion threshold and the layer's cutoff) of the nearest person
  at that moment.
* :func:`plot_distances`: distance from the robot centre to the nearest person over time, with the
  body-contact distance and the intrusion distance of a standing person.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Optional, Sequence, Tuple, Union

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from social_eval.core.episode import EpisodeTrace  # noqa: E402
from social_eval.core.metrics import closest_approach, episode_window, person_distances  # noqa: E402
from social_eval.core.personal_space import PersonalSpaceParams, personal_space_cost  # noqa: E402

#: Line colour per variant label ("social on" / "social off"), anything else cycles.
VARIANT_COLOURS = {True: "tab:blue", False: "tab:red"}


def _label(trace: EpisodeTrace) -> str:
    return f"social layer {'on' if trace.info.social else 'off'} (seed {trace.info.seed})"


def _bounds(traces: Sequence[EpisodeTrace], walls: Optional[np.ndarray]) -> Tuple[float, float, float, float]:
    points = [t.robot_pose[:, :2] for t in traces] + [t.people_xy.reshape(-1, 2) for t in traces]
    if walls is not None and len(walls):
        points.append(np.asarray(walls, dtype=float).reshape(-1, 2))
    xy = np.concatenate([p for p in points if len(p)]) if points else np.zeros((1, 2))
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if len(xy) == 0:
        return -1.0, 1.0, -1.0, 1.0
    lo, hi = xy.min(axis=0) - 0.5, xy.max(axis=0) + 0.5
    return float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])


def plot_paths(path: Union[str, Path], traces: Sequence[EpisodeTrace], space: PersonalSpaceParams,
               intrusion_threshold: float, walls: Optional[np.ndarray] = None, title: str = "",
               resolution: float = 0.05) -> Path:
    """Top-down paths with personal-space contours at each variant's closest approach.

    Parameters
    ----------
    path : str or Path
        PNG to write (parent directories are created).
    traces : sequence of EpisodeTrace
        Episodes of the same scenario (typically one with and one without the social layer).
    space : PersonalSpaceParams
        Personal-space model for the contours.
    intrusion_threshold : float
        Cost level drawn solid; the model's cutoff is drawn dashed.
    walls : np.ndarray, shape (M, 2, 2), optional
        Wall segments in map, m.
    resolution : float
        m, grid step of the contour evaluation.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    x0, x1, y0, y1 = _bounds(traces, walls)
    fig, ax = plt.subplots(figsize=(max(6.0, min(14.0, (x1 - x0) * 0.7)), max(3.5, min(9.0, (y1 - y0) * 0.7 + 1.5))))
    if walls is not None:
        for (a, b) in np.asarray(walls, dtype=float).reshape(-1, 2, 2):
            ax.plot([a[0], b[0]], [a[1], b[1]], color="black", linewidth=2)
    gx, gy = np.meshgrid(np.arange(x0, x1, resolution), np.arange(y0, y1, resolution))
    grid = np.stack([gx, gy], axis=-1)
    drawn_people = False
    for k, trace in enumerate(traces):
        colour = VARIANT_COLOURS.get(trace.info.social, f"C{k}")
        mask = episode_window(trace)
        if not drawn_people:
            for p in range(trace.people_xy.shape[1]):
                xy = trace.people_xy[mask, p]
                ax.plot(xy[:, 0], xy[:, 1], color="grey", linewidth=1, alpha=0.7,
                        label="people" if p == 0 else None)
            drawn_people = True
        xy = trace.robot_pose[mask, :2]
        ax.plot(xy[:, 0], xy[:, 1], color=colour, linewidth=2, label=_label(trace))
        closest = closest_approach(trace, mask)
        if closest.index < 0:
            continue
        robot = trace.robot_pose[closest.index, :2]
        person = trace.people_xy[closest.index, closest.person]
        velocity = trace.people_v[closest.index, closest.person]
        cost = personal_space_cost(space, person, velocity, grid)
        ax.contour(gx, gy, cost, levels=[intrusion_threshold], colors=[colour], linewidths=1.2)
        ax.contour(gx, gy, cost, levels=[space.cutoff], colors=[colour], linewidths=0.8, linestyles="dashed")
        ax.add_patch(plt.Circle(tuple(person), trace.info.person_radius, color=colour, alpha=0.3))
        ax.add_patch(plt.Circle(tuple(robot), trace.info.robot_radius, fill=False, color=colour))
        ax.plot([robot[0], person[0]], [robot[1], person[1]], color=colour, linestyle=":", linewidth=1)
        ax.annotate(f"{closest.distance:.2f} m @ {trace.t[closest.index]:.1f} s", xy=tuple(robot),
                    xytext=(5, -12 if trace.info.social else 8), textcoords="offset points", color=colour,
                    fontsize=8)
    if traces:
        goal = traces[0].info.goal
        ax.plot(goal[0], goal[1], marker="*", color="green", markersize=12, linestyle="none", label="goal")
    ax.set_aspect("equal")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel("x (m, map)")
    ax.set_ylabel("y (m, map)")
    ax.set_title(title or (traces[0].info.scenario if traces else ""))
    ax.legend(loc="upper right", fontsize=7)
    ax.text(0.01, 0.01, f"contours at the closest approach: cost {intrusion_threshold:g} (solid), "
                        f"cutoff {space.cutoff:g} (dashed)", transform=ax.transAxes, fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def standing_intrusion_distance(space: PersonalSpaceParams, threshold: float) -> float:
    """Distance (m) from a standing person at which the rounded cost falls below ``threshold``."""
    level = (threshold - 0.5) / space.amplitude
    if level >= 1.0:
        return space.body_radius
    return max(space.body_radius, space.sigma_static * math.sqrt(2.0 * math.log(1.0 / level)))


def plot_distances(path: Union[str, Path], traces: Sequence[EpisodeTrace], space: PersonalSpaceParams,
                   intrusion_threshold: float, title: str = "") -> Path:
    """Robot-to-nearest-person distance (m) over simulated time for each trace."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for k, trace in enumerate(traces):
        mask = episode_window(trace)
        d = person_distances(trace.robot_pose[mask, :2], trace.people_xy[mask])
        if d.size == 0:
            continue
        nearest = np.where(np.isfinite(d).any(axis=1), np.nanmin(np.where(np.isfinite(d), d, np.inf), axis=1),
                           np.nan)
        ax.plot(trace.t[mask] - trace.info.goal_sent_time, nearest,
                color=VARIANT_COLOURS.get(trace.info.social, f"C{k}"), label=_label(trace))
    if traces:
        contact = traces[0].info.robot_radius + traces[0].info.person_radius
        ax.axhline(contact, color="black", linestyle="--", linewidth=1, label=f"contact {contact:.2f} m")
        ax.axhline(standing_intrusion_distance(space, intrusion_threshold), color="orange", linestyle=":",
                   linewidth=1, label=f"cost {intrusion_threshold:g} (standing person)")
    ax.set_xlabel("time since the goal (s, simulated)")
    ax.set_ylabel("distance to nearest person (m)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(title or (traces[0].info.scenario if traces else ""))
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
