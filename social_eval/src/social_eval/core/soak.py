"""Soak-run bookkeeping: resident memory of processes (from /proc, no psutil), per-node series,
growth after a warm-up, liveness, and controller deadline misses from command gaps."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Sequence

import numpy as np


def read_rss_kb(pid: int, proc: Path = Path("/proc")) -> Optional[int]:
    """VmRSS (kB) of a process from /proc/<pid>/status; None when it is gone or has no VmRSS."""
    try:
        text = (proc / str(pid) / "status").read_text()
    except OSError:
        return None
    for line in text.splitlines():
        if line.startswith("VmRSS:"):
            parts = line.split()
            return int(parts[1]) if len(parts) >= 2 and parts[1].isdigit() else None
    return None


@dataclass
class NodeSeries:
    """Samples of one node: wall time (s since the start), RSS (kB, None = not readable), alive."""

    name: str
    pids: List[int] = field(default_factory=list)
    t: List[float] = field(default_factory=list)
    rss_kb: List[Optional[int]] = field(default_factory=list)
    alive: List[bool] = field(default_factory=list)

    def add(self, t: float, pid: Optional[int], rss_kb: Optional[int], alive: bool) -> None:
        if pid is not None and (not self.pids or self.pids[-1] != pid):
            self.pids.append(pid)
        self.t.append(t)
        self.rss_kb.append(rss_kb)
        self.alive.append(alive)


@dataclass(frozen=True)
class NodeSummary:
    """Memory and liveness of one node over the run.

    ``growth_mb`` is the RSS at the end minus the RSS at the end of the warm-up; ``slope_mb_per_h``
    the least-squares slope after the warm-up; ``restarts`` how often the pid changed.
    """

    name: str
    samples: int
    alive_samples: int
    restarts: int
    rss_start_mb: float
    rss_end_mb: float
    rss_max_mb: float
    growth_mb: float
    slope_mb_per_h: float


def summarise_node(series: NodeSeries, warmup: float) -> NodeSummary:
    """Summary of a node's samples, ignoring the first ``warmup`` seconds for growth (not liveness)."""
    t = np.array(series.t, dtype=float)
    rss = np.array([np.nan if r is None else r / 1024.0 for r in series.rss_kb], dtype=float)
    late = (t >= warmup) & np.isfinite(rss)
    if late.sum() < 2:
        late = np.isfinite(rss)
    nan = float("nan")
    if late.sum() >= 2:
        tl, rl = t[late], rss[late]
        slope = float(np.polyfit(tl / 3600.0, rl, 1)[0]) if np.ptp(tl) > 0 else nan
        start, end, growth = float(rl[0]), float(rl[-1]), float(rl[-1] - rl[0])
    else:
        slope = growth = nan
        start = end = float(rss[late][0]) if late.any() else nan
    finite = rss[np.isfinite(rss)]
    return NodeSummary(series.name, len(t), int(np.sum(series.alive)), max(0, len(series.pids) - 1), start, end,
                       float(finite.max()) if len(finite) else nan, growth, slope)


def deadline_misses(stamps: Sequence[float], period: float, tolerance: float = 1.5) -> int:
    """Gaps between consecutive command stamps longer than ``tolerance`` x ``period`` (s)."""
    s = np.sort(np.asarray(stamps, dtype=float))
    if len(s) < 2 or not (period > 0.0):
        return 0
    return int(np.count_nonzero(np.diff(s) > tolerance * period))


def soak_table(summaries: Sequence[NodeSummary]) -> str:
    """Markdown table of the node summaries."""
    def f(x: float, d: int = 1) -> str:
        return "—" if not math.isfinite(x) else f"{x:.{d}f}"

    lines = ["| node | alive samples | restarts | RSS start (MB) | RSS end (MB) | RSS max (MB) | growth (MB) | slope (MB/h) |",
             "|---|---|---|---|---|---|---|---|"]
    for s in summaries:
        lines.append(f"| {s.name} | {s.alive_samples}/{s.samples} | {s.restarts} | {f(s.rss_start_mb)} | "
                     f"{f(s.rss_end_mb)} | {f(s.rss_max_mb)} | {f(s.growth_mb, 2)} | {f(s.slope_mb_per_h, 2)} |")
    return "\n".join(lines) + "\n"


def summarise_all(series: Dict[str, NodeSeries], warmup: float) -> List[NodeSummary]:
    """Summaries sorted by node name."""
    return [summarise_node(series[name], warmup) for name in sorted(series)]
