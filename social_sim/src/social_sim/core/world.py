"""The static world: walls (segments), clutter (circles and boxes) and the YAML loader for them.

Geometry is kept in flat arrays because the ray caster, the social force and the collision checks all
work on "all segments" and "all circles" at once. Every obstacle has a height (m) so sensors at different
heights can decide what they see: the LiDAR plane (~0.2 m) hits chair legs, a camera looking at a torso
is not blocked by them.

YAML schema (mapping under ``world:`` in a scenario, or a file of its own)::

    name: corridor                   # optional
    walls:                           # list; each item has exactly one of these keys
      - segment: [[x0, y0], [x1, y1]]
      - polyline: [[x, y], ...]      # >= 2 points, open
      - polygon: [[x, y], ...]       # >= 3 points, closed outline
      - rectangle: {center: [x, y], size: [sx, sy], yaw: 0.0}   # closed outline (a room)
    occupancy_image:                 # optional, map_server convention
      file: map.png                  # relative to the YAML file
      resolution: 0.05               # m/pixel
      origin: [x, y]                 # world position of the lower-left pixel corner, m
      occupied_threshold: 0.65       # occupancy probability above which a pixel is a wall
      negate: false
    clutter:
      - circle: {center: [x, y], radius: r, height: 0.7}
      - bin:    {center: [x, y], radius: 0.18, height: 0.6}
      - chair:  {center: [x, y], yaw: 0, size: 0.45, leg_radius: 0.015, height: 0.9}
      - table:  {center: [x, y], yaw: 0, size: [1.2, 0.7], leg_radius: 0.03, height: 0.75}
      - box:    {center: [x, y], size: [sx, sy], yaw: 0, height: 0.5}
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, List, Mapping, Tuple

import numpy as np

from .geometry import rotation
from .yaml_fields import REQUIRED, Fields, WorldFileError, check_points, read_yaml_file

#: Height given to walls: they block every sensor.
WALL_HEIGHT = float("inf")


@dataclass
class World:
    """Static obstacles in the ``map`` frame.

    Attributes
    ----------
    seg_a, seg_b : np.ndarray, shape (M, 2)
        Segment end points, m.
    seg_height : np.ndarray, shape (M,)
        Obstacle height of each segment, m (``inf`` for walls).
    seg_is_wall : np.ndarray, shape (M,) bool
        True for walls, False for clutter box sides (the occupancy map rasterises walls only).
    circles : np.ndarray, shape (K, 3)
        Clutter circles (x, y, radius), m.
    circle_height : np.ndarray, shape (K,)
        Height of each circle, m.
    name : str
    """

    seg_a: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    seg_b: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    seg_height: np.ndarray = field(default_factory=lambda: np.zeros(0))
    seg_is_wall: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    circles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    circle_height: np.ndarray = field(default_factory=lambda: np.zeros(0))
    name: str = "world"

    def segments_taller_than(self, height: float) -> Tuple[np.ndarray, np.ndarray]:
        """Segments (a, b) whose obstacle is taller than ``height`` (m)."""
        keep = self.seg_height > height
        return self.seg_a[keep], self.seg_b[keep]

    def circles_taller_than(self, height: float) -> np.ndarray:
        """Circles (K, 3) whose obstacle is taller than ``height`` (m)."""
        return self.circles[self.circle_height > height]

    def bounds(self, margin: float = 0.0) -> Tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of all obstacles plus ``margin``, m."""
        pts = [self.seg_a, self.seg_b, self.circles[:, :2] - self.circles[:, 2:3],
               self.circles[:, :2] + self.circles[:, 2:3]]
        allp = np.concatenate([p for p in pts if len(p)] or [np.zeros((1, 2))])
        lo, hi = allp.min(axis=0) - margin, allp.max(axis=0) + margin
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    def merged(self, other: "World") -> "World":
        """A new world holding the obstacles of both."""
        return World(np.concatenate([self.seg_a, other.seg_a]), np.concatenate([self.seg_b, other.seg_b]),
                     np.concatenate([self.seg_height, other.seg_height]),
                     np.concatenate([self.seg_is_wall, other.seg_is_wall]),
                     np.concatenate([self.circles, other.circles]),
                     np.concatenate([self.circle_height, other.circle_height]), self.name)


class _Builder:
    """Accumulates obstacles while a YAML world is parsed."""

    def __init__(self) -> None:
        self.segs: List[Tuple[np.ndarray, np.ndarray, float, bool]] = []
        self.circles: List[Tuple[float, float, float, float]] = []

    def chain(self, pts: np.ndarray, closed: bool, height: float, is_wall: bool) -> None:
        ends = np.roll(pts, -1, axis=0) if closed else pts[1:]
        starts = pts if closed else pts[:-1]
        for a, b in zip(starts, ends):
            self.segs.append((a, b, height, is_wall))

    def build(self, name: str) -> World:
        if self.segs:
            a = np.array([s[0] for s in self.segs], dtype=float)
            b = np.array([s[1] for s in self.segs], dtype=float)
            h = np.array([s[2] for s in self.segs], dtype=float)
            wall = np.array([s[3] for s in self.segs], dtype=bool)
        else:
            a, b, h, wall = np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0), np.zeros(0, dtype=bool)
        c = np.array([x[:3] for x in self.circles], dtype=float).reshape(-1, 3)
        ch = np.array([x[3] for x in self.circles], dtype=float)
        return World(a, b, h, wall, c, ch, name)


def _rectangle(f: Fields) -> np.ndarray:
    center, size = f.point("center"), f.point("size")
    if np.any(size <= 0):
        raise f.error("size", f"both sides must be > 0, got {size.tolist()}")
    yaw = f.number("yaw", 0.0)
    half = size / 2.0
    corners = np.array([[-half[0], -half[1]], [half[0], -half[1]], [half[0], half[1]], [-half[0], half[1]]])
    return corners @ rotation(yaw).T + center


def _single_key_item(item: Any, fields: Fields, list_name: str, index: int, kinds: Tuple[str, ...]):
    key = f"{fields.path(list_name)}[{index}]"
    if not isinstance(item, Mapping) or len(item) != 1:
        raise WorldFileError(fields.file, key, f"must be a mapping with exactly one of {', '.join(kinds)}, "
                                               f"got {item!r}")
    kind, value = next(iter(item.items()))
    if kind not in kinds:
        raise WorldFileError(fields.file, key, f"unknown type {kind!r}; expected one of {', '.join(kinds)}")
    return kind, value, f"{key}.{kind}"


def _parse_walls(f: Fields, builder: _Builder) -> None:
    kinds = ("segment", "polyline", "polygon", "rectangle")
    for i, item in enumerate(f.items("walls")):
        kind, value, key = _single_key_item(item, f, "walls", i, kinds)
        if kind == "rectangle":
            sub = Fields(value, f.file, key)
            builder.chain(_rectangle(sub), True, WALL_HEIGHT, True)
            sub.refuse_unknown()
            continue
        if kind == "segment":
            pts = check_points(value, 2, f.file, key)
            if len(pts) != 2:
                raise WorldFileError(f.file, key, f"a segment has exactly 2 points, got {len(pts)}")
        else:
            pts = check_points(value, 3 if kind == "polygon" else 2, f.file, key)
        if np.any(np.all(np.diff(pts, axis=0) == 0.0, axis=1)):
            raise WorldFileError(f.file, key, "two consecutive points are identical (zero-length wall)")
        builder.chain(pts, kind == "polygon", WALL_HEIGHT, True)


def _parse_clutter(f: Fields, builder: _Builder) -> None:
    kinds = ("circle", "bin", "chair", "table", "box")
    for i, item in enumerate(f.items("clutter")):
        kind, value, key = _single_key_item(item, f, "clutter", i, kinds)
        c = Fields(value, f.file, key)
        center = c.point("center")
        if kind in ("circle", "bin"):
            radius = c.number("radius", 0.18 if kind == "bin" else REQUIRED, positive=True)
            builder.circles.append((center[0], center[1], radius, c.number("height", 0.6, positive=True)))
        elif kind in ("chair", "table"):
            default_size = [0.45, 0.45] if kind == "chair" else [1.2, 0.7]
            raw_size = c.raw("size", default_size)
            if isinstance(raw_size, (int, float)) and not isinstance(raw_size, bool):
                size = np.full(2, c.number("size", positive=True))        # square seat / top
            else:
                size = c.point("size", default_size)
            leg_r = c.number("leg_radius", 0.015 if kind == "chair" else 0.03, positive=True)
            height = c.number("height", 0.9 if kind == "chair" else 0.75, positive=True)
            half = size / 2.0 - leg_r
            if np.any(half <= 0):
                raise c.error("size", f"must exceed twice leg_radius ({2 * leg_r}) on both sides, got {size.tolist()}")
            legs = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * half
            legs = legs @ rotation(c.number("yaw", 0.0)).T + center
            for leg in legs:
                builder.circles.append((leg[0], leg[1], leg_r, height))
        else:  # box
            builder.chain(_rectangle(c), True, c.number("height", 0.5, positive=True), False)
        c.refuse_unknown()


def _occupancy_segments(f: Fields, base_dir: Path, builder: _Builder) -> None:
    """Outline of the occupied pixels of an image as merged axis-aligned wall segments."""
    import cv2  # only needed for image worlds

    file_name = f.string("file")
    path = (base_dir / file_name).resolve()
    resolution = f.number("resolution", positive=True)
    origin = f.point("origin", [0.0, 0.0])
    threshold = f.number("occupied_threshold", 0.65, minimum=0.0, maximum=1.0)
    negate = f.boolean("negate", False)
    image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise f.error("file", f"cannot read image {path}")
    occupancy = image.astype(float) / 255.0 if negate else (255.0 - image.astype(float)) / 255.0
    occ = np.flipud(occupancy > threshold)                    # row 0 = lowest y
    padded = np.pad(occ, 1, constant_values=False)
    # Horizontal edges lie between rows r-1 and r of the padded mask (y = (r - 1) * res).
    h_edges = padded[1:, 1:-1] != padded[:-1, 1:-1]          # (H+1, W)
    v_edges = (padded[1:-1, 1:] != padded[1:-1, :-1]).T      # (W+1, H)
    for edges, horizontal in ((h_edges, True), (v_edges, False)):
        for line, row in enumerate(edges):
            if not row.any():
                continue
            d = np.diff(np.concatenate([[0], row.astype(np.int8), [0]]))
            starts, stops = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
            for s, e in zip(starts, stops):
                if horizontal:
                    a, b = (s, line), (e, line)
                else:
                    a, b = (line, s), (line, e)
                builder.segs.append((origin + np.array(a, float) * resolution,
                                     origin + np.array(b, float) * resolution, WALL_HEIGHT, True))
    f.refuse_unknown()


def world_from_mapping(data: Mapping[str, Any], file: str = "<memory>", key: str = "",
                       base_dir: Path | None = None) -> World:
    """Build a :class:`World` from a parsed YAML mapping (schema in the module docstring).

    Raises
    ------
    WorldFileError
        Naming ``file``, the dotted key and the reason.
    """
    f = Fields(data, file, key)
    builder = _Builder()
    name = f.string("name", "world")
    _parse_walls(f, builder)
    if f.has("occupancy_image"):
        _occupancy_segments(f.sub("occupancy_image"), base_dir or Path(file).parent, builder)
    _parse_clutter(f, builder)
    f.refuse_unknown()
    world = builder.build(name)
    if len(world.seg_a) == 0 and len(world.circles) == 0:
        raise WorldFileError(file, key, "the world has no walls, image or clutter")
    return world


def clutter_from_items(items: List[Any], file: str, parent_key: str = "") -> World:
    """Clutter-only world from the list ``<parent_key>.clutter`` (a scenario's extra clutter)."""
    builder = _Builder()
    _parse_clutter(Fields({"clutter": items}, file, parent_key), builder)
    return builder.build("clutter")


def load_world(path: str | Path) -> World:
    """Load a world YAML file (the world mapping at the top level or under ``world:``)."""
    path = Path(path)
    data = read_yaml_file(path)
    if "world" in data and len(data) == 1:
        return world_from_mapping(data["world"], str(path), "world", path.parent)
    return world_from_mapping(data, str(path), "", path.parent)
