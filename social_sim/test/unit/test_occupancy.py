"""The /map raster: walls become occupied cells at the right place, clutter only on request."""
import numpy as np
import pytest

from social_sim.core.occupancy import OCCUPIED, rasterise
from social_sim.core.world import world_from_mapping

WORLD = world_from_mapping({"walls": [{"rectangle": {"center": [0, 0], "size": [4, 2]}}],
                            "clutter": [{"circle": {"center": [0.5, 0.2], "radius": 0.015}}]})


def cell(grid, x, y):
    i = int((y - grid.origin[1]) // grid.resolution)
    j = int((x - grid.origin[0]) // grid.resolution)
    return grid.data[i, j]


def test_walls_are_occupied_and_the_inside_free():
    grid = rasterise(WORLD, 0.05, margin=1.0)
    assert grid.origin == pytest.approx((-3.0, -2.0))
    assert grid.data.shape == (80, 120)
    # A wall on a cell boundary occupies one of the two cells it touches.
    assert OCCUPIED in (cell(grid, 1.99, 0.3), cell(grid, 2.01, 0.3))
    assert OCCUPIED in (cell(grid, -1.2, -0.99), cell(grid, -1.2, -1.01))
    assert cell(grid, 0.0, 0.0) == 0 and cell(grid, 0.5, 0.2) == 0
    # A closed outline: every row between the long walls has the two short walls occupied.
    rows = grid.data[21:59]                      # y = -0.95 .. 0.95
    assert np.all((rows == OCCUPIED).sum(axis=1) == 2)


def test_clutter_is_rasterised_only_when_asked():
    grid = rasterise(WORLD, 0.05, include_clutter=True)
    assert cell(grid, 0.5, 0.2) == OCCUPIED
