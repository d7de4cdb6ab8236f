"""Rasterising the world's walls (and optionally clutter) into an occupancy grid for /map."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .world import World

#: Occupancy values of nav_msgs/OccupancyGrid.
FREE, OCCUPIED = 0, 100


@dataclass(frozen=True)
class OccupancyGrid:
    """Row-major grid (row 0 at ``origin`` y), values FREE / OCCUPIED.

    Attributes
    ----------
    data : np.ndarray, shape (height, width), int8
    resolution : float
        m per cell.
    origin : tuple of float
        (x, y) of the lower-left corner of cell (0, 0) in ``map``, m.
    """

    data: np.ndarray
    resolution: float
    origin: tuple


def rasterise(world: World, resolution: float, include_clutter: bool = False, margin: float = 1.0) -> OccupancyGrid:
    """Mark every cell a wall segment (or clutter, if asked) passes through as OCCUPIED.

    Segments are sampled at a quarter cell so no crossed cell is skipped; circles mark the cells within
    their radius plus the cell containing their centre (a 1.5 cm chair leg still occupies one cell).
    """
    x0, y0, x1, y1 = world.bounds(margin)
    width = int(math.ceil((x1 - x0) / resolution))
    height = int(math.ceil((y1 - y0) / resolution))
    grid = np.full((height, width), FREE, dtype=np.int8)

    def mark(points: np.ndarray) -> None:
        ij = np.floor((points - [x0, y0]) / resolution).astype(int)
        ok = (ij[:, 0] >= 0) & (ij[:, 0] < width) & (ij[:, 1] >= 0) & (ij[:, 1] < height)
        grid[ij[ok, 1], ij[ok, 0]] = OCCUPIED

    keep = np.ones(len(world.seg_a), dtype=bool) if include_clutter else world.seg_is_wall
    for a, b in zip(world.seg_a[keep], world.seg_b[keep]):
        n = max(2, int(math.ceil(np.hypot(*(b - a)) / (resolution / 4.0))) + 1)
        mark(a + np.linspace(0.0, 1.0, n)[:, None] * (b - a))
    if include_clutter:
        for cx, cy, r in world.circles:
            steps = np.arange(-r, r + resolution / 4.0, resolution / 4.0)
            gx, gy = np.meshgrid(steps, steps)
            inside = gx ** 2 + gy ** 2 <= r ** 2
            mark(np.vstack([np.column_stack([gx[inside] + cx, gy[inside] + cy]), [[cx, cy]]]))
    return OccupancyGrid(grid, resolution, (x0, y0))
