"""A scenario suite's report: per category and overall, social layer on vs off (the ablation).

Every row gives N, the success rate with its 95 % Wilson interval, contacts and robot-caused
collisions, the medians of time to goal and path length (successes only) with their ratio to the
ablation's median, intrusion time, minimum distance, angular jerk, omega sign flips, freezing time and
the scan -> cmd_vel latency, and a check of the suite's acceptance targets (issue #9):

* success >= 95 % overall and >= 90 % in every category where the ablation succeeds at all;
* robot-caused collisions in <= 0.5 % of the episodes;
* mean intrusion time <= 1/3 of the ablation's;
* median time to goal <= 1.25x and median path length <= 1.3x the ablation's;
* median omega flips <= 2 per episode and median angular jerk <= 1.5x the ablation's.

ROS-free: works on :class:`~social_eval.core.metrics.EpisodeMetrics` and the traces' files.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from social_eval.core.metrics import OUTCOME_COLLISION, OUTCOME_SUCCESS, EpisodeMetrics
from social_eval.core.report import _json_safe
from social_eval.core.statistics import mean, median, ratio, wilson_interval

OVERALL = "overall"

#: How bad an outcome is, for picking the worst episodes to plot.
_OUTCOME_RANK = {"graph_down": 0, OUTCOME_COLLISION: 1, "timeout": 2, "aborted": 3, "goal_missed": 4, OUTCOME_SUCCESS: 5}


@dataclass(frozen=True)
class CategoryRow:
    """Aggregate of one category (or ``overall``) and one variant."""

    category: str
    social: bool
    episodes: int
    successes: int
    success_rate: float
    success_ci_low: float
    success_ci_high: float
    contact_episodes: int          # episodes with any contact
    robot_collision_episodes: int  # episodes with a contact the robot caused
    graph_down_episodes: int       # episodes whose graph shut down early (a node died)
    time_to_goal_median: float     # s, successes
    time_to_goal_ratio: float      # this median / the ablation's median (NaN for the ablation)
    path_length_median: float      # m, successes
    path_length_ratio: float
    intrusion_time_mean: float     # s
    intrusion_time_median: float   # s
    min_distance_median: float     # m, centre to centre
    angular_jerk_median: float     # rad/s^3
    angular_jerk_ratio: float
    omega_flips_median: float
    freezing_time_median: float    # s
    freezing_time_mean: float      # s
    latency_p50_ms: float          # median over episodes of each episode's p50
    latency_p99_ms: float          # median over episodes of each episode's p99
    loop_episodes: int = 0         # episodes with a full-speed loop (core/loops.py)


def _row(category: str, social: bool, ms: Sequence[EpisodeMetrics],
         reference: Optional["CategoryRow"]) -> CategoryRow:
    n = len(ms)
    successes = sum(m.outcome == OUTCOME_SUCCESS for m in ms)
    low, high = wilson_interval(successes, n)
    done = [m for m in ms if m.outcome == OUTCOME_SUCCESS]
    ttg = median(m.time_to_goal for m in done)
    path = median(m.path_length for m in done)
    jerk = median(m.angular_jerk_rms for m in ms)
    ref = reference
    return CategoryRow(
        category=category, social=social, episodes=n, successes=successes,
        success_rate=successes / n if n else float("nan"), success_ci_low=low, success_ci_high=high,
        contact_episodes=sum(m.collisions > 0 for m in ms),
        robot_collision_episodes=sum(m.robot_collisions > 0 for m in ms),
        graph_down_episodes=sum(m.outcome == "graph_down" for m in ms),
        time_to_goal_median=ttg, time_to_goal_ratio=ratio(ttg, ref.time_to_goal_median) if ref else float("nan"),
        path_length_median=path, path_length_ratio=ratio(path, ref.path_length_median) if ref else float("nan"),
        intrusion_time_mean=mean(m.intrusion_time for m in ms),
        intrusion_time_median=median(m.intrusion_time for m in ms),
        min_distance_median=median(m.min_person_distance for m in ms),
        angular_jerk_median=jerk, angular_jerk_ratio=ratio(jerk, ref.angular_jerk_median) if ref else float("nan"),
        omega_flips_median=median(float(m.omega_sign_flips) for m in ms),
        freezing_time_median=median(m.freezing_time for m in ms),
        freezing_time_mean=mean(m.freezing_time for m in ms),
        latency_p50_ms=median(m.latency_p50_ms for m in ms), latency_p99_ms=median(m.latency_p99_ms for m in ms),
        loop_episodes=sum(m.loops > 0 for m in ms))


def category_rows(metrics: Sequence[EpisodeMetrics], categories: Mapping[str, str]) -> List[CategoryRow]:
    """Rows per (category, variant) in first-seen category order, then ``overall``; the ablation row
    first within a category so that the social row's ratios refer to it.

    ``categories`` maps a scenario name to its category (unknown names: the scenario name itself).
    """
    by: Dict[Tuple[str, bool], List[EpisodeMetrics]] = {}
    order: List[str] = []
    for m in metrics:
        c = categories.get(m.scenario, m.scenario)
        if c not in order:
            order.append(c)
        by.setdefault((c, m.social), []).append(m)
        by.setdefault((OVERALL, m.social), []).append(m)
    rows: List[CategoryRow] = []
    for c in order + [OVERALL]:
        ablation = _row(c, False, by[(c, False)], None) if (c, False) in by else None
        if (c, True) in by:
            rows.append(_row(c, True, by[(c, True)], ablation))
        if ablation is not None:
            rows.append(ablation)
    return rows


def _f(value: float, digits: int = 2) -> str:
    return "—" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


def _ratio(value: float) -> str:
    return "" if not math.isfinite(value) else f" ({value:.2f}x)"


COLUMNS = (
    ("category", lambda r: r.category),
    ("social layer", lambda r: "on" if r.social else "off"),
    ("N", lambda r: str(r.episodes)),
    ("success (95 % CI)", lambda r: f"{r.successes}/{r.episodes} = {_f(100 * r.success_rate, 0)} % "
                                    f"[{_f(100 * r.success_ci_low, 0)}, {_f(100 * r.success_ci_high, 0)}]"),
    ("contact / robot's", lambda r: f"{r.contact_episodes} / {r.robot_collision_episodes}"),
    ("node died", lambda r: str(r.graph_down_episodes)),
    ("time to goal med (s)", lambda r: _f(r.time_to_goal_median, 1) + _ratio(r.time_to_goal_ratio)),
    ("path med (m)", lambda r: _f(r.path_length_median, 1) + _ratio(r.path_length_ratio)),
    ("intrusion mean / med (s)", lambda r: f"{_f(r.intrusion_time_mean, 1)} / {_f(r.intrusion_time_median, 1)}"),
    ("min dist med (m)", lambda r: _f(r.min_distance_median)),
    ("jerk ω med (rad/s³)", lambda r: _f(r.angular_jerk_median, 1) + _ratio(r.angular_jerk_ratio)),
    ("ω flips med", lambda r: _f(r.omega_flips_median, 1)),
    ("loops (episodes)", lambda r: str(r.loop_episodes)),
    ("freezing mean / med (s)", lambda r: f"{_f(r.freezing_time_mean, 1)} / {_f(r.freezing_time_median, 1)}"),
    ("latency p50 / p99 (ms)", lambda r: f"{_f(r.latency_p50_ms, 0)} / {_f(r.latency_p99_ms, 0)}"),
)


def markdown_rows(rows: Sequence[CategoryRow]) -> str:
    """The category table in markdown."""
    lines = ["| " + " | ".join(h for h, _ in COLUMNS) + " |", "|" + "|".join("---" for _ in COLUMNS) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(f(r) for _, f in COLUMNS) + " |")
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class TargetCheck:
    """One acceptance target: what, the measured value, the limit, and whether it holds."""

    target: str
    measured: str
    limit: str
    passed: Optional[bool]  # None: not applicable (e.g. no ablation episodes)


def check_targets(rows: Sequence[CategoryRow]) -> List[TargetCheck]:
    """The suite's acceptance targets (module docstring) against the rows."""
    get = {(r.category, r.social): r for r in rows}
    social, ablation = get.get((OVERALL, True)), get.get((OVERALL, False))
    out: List[TargetCheck] = []
    if social is None:
        return out

    def add(name: str, value: float, limit: float, fmt: str, upper: bool = True) -> None:
        ok = None if not math.isfinite(value) else (value <= limit if upper else value >= limit)
        out.append(TargetCheck(name, fmt.format(value) if math.isfinite(value) else "—",
                               ("<= " if upper else ">= ") + fmt.format(limit), ok))

    add("success overall", 100 * social.success_rate, 95.0, "{:.1f} %", upper=False)
    for r in rows:
        if r.social and r.category != OVERALL:
            ab = get.get((r.category, False))
            if ab is not None and ab.successes == 0:
                out.append(TargetCheck(f"success {r.category}", f"{100 * r.success_rate:.0f} %",
                                       ">= 90 % (ablation 0 %: not required)", None))
            else:
                add(f"success {r.category}", 100 * r.success_rate, 90.0, "{:.0f} %", upper=False)
    add("robot-caused collisions (% of episodes)",
        100 * social.robot_collision_episodes / social.episodes if social.episodes else float("nan"), 0.5, "{:.2f} %")
    if ablation is not None:
        add("intrusion time / ablation's (means)", ratio(social.intrusion_time_mean, ablation.intrusion_time_mean),
            1.0 / 3.0, "{:.2f}")
        add("time to goal / ablation's (medians)", social.time_to_goal_ratio, 1.25, "{:.2f}")
        add("path length / ablation's (medians)", social.path_length_ratio, 1.3, "{:.2f}")
        add("angular jerk / ablation's (medians)", social.angular_jerk_ratio, 1.5, "{:.2f}")
    add("ω flips per episode (median)", social.omega_flips_median, 2.0, "{:.1f}")
    return out


def markdown_targets(checks: Sequence[TargetCheck]) -> str:
    """The target checks as a markdown table."""
    mark = {True: "pass", False: "**FAIL**", None: "n/a"}
    lines = ["| target | measured | limit | |", "|---|---|---|---|"]
    lines += [f"| {c.target} | {c.measured} | {c.limit} | {mark[c.passed]} |" for c in checks]
    return "\n".join(lines) + "\n"


def markdown_contacts(metrics: Sequence[EpisodeMetrics], categories: Mapping[str, str]) -> str:
    """The social-layer episodes with a contact: whose it was and how long the tracker had reported the
    touched person (under ~1 s the navigator could hardly react: perception; longer: the planner)."""
    hit = [m for m in metrics if m.social and m.collisions > 0]
    if not hit:
        return ""
    lines = ["| episode | category | contacts / robot's | touched person tracked for (s) |", "|---|---|---|---|"]
    for m in sorted(hit, key=lambda m: m.scenario):
        seen = "n/a" if not math.isfinite(m.contact_tracked_for) else f"{m.contact_tracked_for:.1f}"
        lines.append(f"| {m.scenario} | {categories.get(m.scenario, m.scenario)} | {m.collisions} / "
                     f"{m.robot_collisions} | {seen} |")
    return "\nContacts (social layer on):\n\n" + "\n".join(lines) + "\n"


def worst_episodes(metrics: Sequence[EpisodeMetrics], count: int) -> List[EpisodeMetrics]:
    """The ``count`` worst social-layer episodes: failures first (collision, timeout, ...), then the
    longest intrusion, then the longest freezing."""
    social = [m for m in metrics if m.social]

    def key(m: EpisodeMetrics) -> Tuple[int, float, float]:
        intrusion = m.intrusion_time if math.isfinite(m.intrusion_time) else 0.0
        freeze = m.freezing_time if math.isfinite(m.freezing_time) else 0.0
        return _OUTCOME_RANK.get(m.outcome, 3), -intrusion, -freeze

    return sorted(social, key=key)[:max(0, count)]


def plot_category_bars(path: Path, rows: Sequence[CategoryRow]) -> Path:
    """Per-category bars, social vs ablation: success rate (95 % CI whiskers), mean intrusion time,
    median time to goal and mean freezing time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    categories = list(dict.fromkeys(r.category for r in rows))
    get = {(r.category, r.social): r for r in rows}
    panels = (("success rate (%)", lambda r: 100 * r.success_rate,
               lambda r: (100 * (r.success_rate - r.success_ci_low), 100 * (r.success_ci_high - r.success_rate))),
              ("intrusion time, mean (s)", lambda r: r.intrusion_time_mean, None),
              ("time to goal, median (s)", lambda r: r.time_to_goal_median, None),
              ("freezing time, mean (s)", lambda r: r.freezing_time_mean, None))
    fig, axes = plt.subplots(len(panels), 1, figsize=(max(8.0, 1.1 * len(categories) + 2), 11), sharex=True)
    x = np.arange(len(categories))
    width = 0.38
    for ax, (label, value, err) in zip(axes, panels):
        for offset, social, colour in ((-width / 2, True, "tab:blue"), (width / 2, False, "tab:red")):
            vals, lo, hi = [], [], []
            for c in categories:
                r = get.get((c, social))
                v = value(r) if r else float("nan")
                vals.append(v if math.isfinite(v) else 0.0)
                e = err(r) if (r and err) else (0.0, 0.0)
                lo.append(max(0.0, e[0]) if math.isfinite(e[0]) else 0.0)
                hi.append(max(0.0, e[1]) if math.isfinite(e[1]) else 0.0)
            ax.bar(x + offset, vals, width, color=colour, label=f"social layer {'on' if social else 'off'}",
                   yerr=np.array([lo, hi]) if err else None, capsize=3)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylim(0, 105)
    axes[0].legend(fontsize=8, loc="lower left")
    n = {c: get[(c, True)].episodes if (c, True) in get else 0 for c in categories}
    axes[-1].set_xticks(x)
    axes[-1].set_xticklabels([f"{c}\n(N={n[c]})" for c in categories], rotation=30, ha="right", fontsize=8)
    fig.suptitle("scenario suite: social layer on vs off (ablation); whiskers = 95 % Wilson interval")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def write_suite_report(directory: Path, metrics: Sequence[EpisodeMetrics], categories: Mapping[str, str],
                       meta: Dict[str, Any], plots: bool = True) -> Tuple[str, List[TargetCheck]]:
    """``suite.md`` (category table + targets), ``suite.json`` (rows, targets, every episode with its
    category) and ``suite_categories.png`` in ``directory``; returns (markdown, target checks)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    rows = category_rows(metrics, categories)
    checks = check_targets(rows)
    text = markdown_rows(rows) + "\n" + markdown_targets(checks) + markdown_contacts(metrics, categories)
    (directory / "suite.md").write_text(text, encoding="utf-8")
    episodes = [{**m.to_dict(), "category": categories.get(m.scenario, m.scenario)} for m in metrics]
    document = {"meta": meta, "rows": [asdict(r) for r in rows], "targets": [asdict(c) for c in checks],
                "episodes": episodes}
    (directory / "suite.json").write_text(json.dumps(_json_safe(document), indent=2) + "\n", encoding="utf-8")
    if plots and rows:
        plot_category_bars(directory / "suite_categories.png", rows)
    return text, checks
