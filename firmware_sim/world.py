"""The world the emulated vehicle drives in: terrain classes, road roughness, solid obstacles,
tall grass, tree canopy, magnetic anomalies and surveyed landmarks.

A world is described by a small JSON file (docs/worlds.md); the rasters are generated from it
deterministically, so the named worlds `train` and `test` are the same on every machine. The
local frame is NED metres from the world's home point, which is the centre of the world.

Raster convention: row i covers north = north_min_m + (i + 0.5) * resolution_m, column j covers
east = east_min_m + (j + 0.5) * resolution_m.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from protocol.geo import Home

SMOOTH, MEDIUM, ROUGH, OBSTACLE = 0, 1, 2, 3
CLASS_NAMES = ("smooth", "medium", "rough", "obstacle")
WORLDS_DIR = Path(__file__).resolve().parent / "worlds"
NAMED_WORLDS = ("train", "test")
_BUCKET_M = 4.0


class WorldError(ValueError):
    pass


@dataclass(frozen=True)
class Obstacle:
    kind: str  # tree, bush, boulder
    north_m: float
    east_m: float
    radius_m: float  # solid footprint (trunk, bush, rock)
    height_m: float
    crown_radius_m: float = 0.0  # canopy (trees only)


@dataclass(frozen=True)
class MagAnomaly:
    north_m: float
    east_m: float
    radius_m: float
    field_gauss: tuple[float, float, float]  # NED disturbance at the centre


@dataclass(frozen=True)
class Landmark:
    name: str
    north_m: float
    east_m: float


@dataclass
class World:
    name: str
    spec: dict
    home: Home
    resolution_m: float
    north_min_m: float
    east_min_m: float
    terrain: np.ndarray  # uint8 class per cell
    roughness: np.ndarray  # float32 road roughness per cell, in units of SuspensionParams.roughness_unit_m3 (4e-6 m^3)
    grass: np.ndarray  # bool: tall grass
    canopy: np.ndarray  # bool: tree crowns overhead
    obstacles: list[Obstacle]
    mag_anomalies: list[MagAnomaly]
    landmarks: list[Landmark]
    mag_declination_deg: float
    mag_inclination_deg: float
    mag_strength_gauss: float
    obs_n: np.ndarray = field(init=False)
    obs_e: np.ndarray = field(init=False)
    obs_r: np.ndarray = field(init=False)
    _buckets: dict = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.obs_n = np.array([o.north_m for o in self.obstacles], dtype=np.float64)
        self.obs_e = np.array([o.east_m for o in self.obstacles], dtype=np.float64)
        self.obs_r = np.array([o.radius_m for o in self.obstacles], dtype=np.float64)
        self._buckets = {}
        reach = 2.0  # covers a vehicle footprint's reach from its reference point
        for idx, o in enumerate(self.obstacles):
            r = o.radius_m + reach
            for bi in range(int(math.floor((o.north_m - r) / _BUCKET_M)), int(math.floor((o.north_m + r) / _BUCKET_M)) + 1):
                for bj in range(int(math.floor((o.east_m - r) / _BUCKET_M)), int(math.floor((o.east_m + r) / _BUCKET_M)) + 1):
                    self._buckets.setdefault((bi, bj), []).append(idx)
        # Buckets hold (index, north, east, radius) as plain floats: the collision check runs
        # every tick and numpy scalar access would dominate it.
        self._buckets = {
            k: tuple((i, self.obstacles[i].north_m, self.obstacles[i].east_m, self.obstacles[i].radius_m) for i in v)
            for k, v in self._buckets.items()
        }

    # --- extent -------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, int]:
        return self.terrain.shape

    @property
    def north_max_m(self) -> float:
        return self.north_min_m + self.terrain.shape[0] * self.resolution_m

    @property
    def east_max_m(self) -> float:
        return self.east_min_m + self.terrain.shape[1] * self.resolution_m

    def contains(self, north_m: float, east_m: float, margin_m: float = 0.0) -> bool:
        return (
            self.north_min_m + margin_m <= north_m < self.north_max_m - margin_m
            and self.east_min_m + margin_m <= east_m < self.east_max_m - margin_m
        )

    def cell(self, north_m: float, east_m: float) -> tuple[int, int]:
        i = int((north_m - self.north_min_m) / self.resolution_m)
        j = int((east_m - self.east_min_m) / self.resolution_m)
        rows, cols = self.terrain.shape
        return min(max(i, 0), rows - 1), min(max(j, 0), cols - 1)

    # --- point queries (hot path: plain Python on scalars) ------------------------------
    def terrain_at(self, north_m: float, east_m: float) -> int:
        if not self.contains(north_m, east_m):
            return OBSTACLE
        i, j = self.cell(north_m, east_m)
        return int(self.terrain[i, j])

    def roughness_at(self, north_m: float, east_m: float) -> float:
        i, j = self.cell(north_m, east_m)
        return float(self.roughness[i, j])

    def in_grass(self, north_m: float, east_m: float) -> bool:
        i, j = self.cell(north_m, east_m)
        return bool(self.grass[i, j])

    def under_canopy(self, north_m: float, east_m: float) -> bool:
        i, j = self.cell(north_m, east_m)
        return bool(self.canopy[i, j])

    def place(self, north_m: float, east_m: float) -> str:
        """Which view is blind here: "canopy" (under a crown, hidden from the aerial image; it wins
        where a crown overhangs grass), "grass" (in tall grass, hidden from the ground camera), or "open"."""
        i, j = self.cell(north_m, east_m)
        return "canopy" if self.canopy[i, j] else "grass" if self.grass[i, j] else "open"

    def obstacles_near(self, north_m: float, east_m: float) -> tuple[tuple[int, float, float, float], ...]:
        """(index, north, east, radius) of obstacles that may touch a vehicle whose reference point is here."""
        return self._buckets.get((int(math.floor(north_m / _BUCKET_M)), int(math.floor(east_m / _BUCKET_M))), ())

    def mag_disturbance(self, north_m: float, east_m: float) -> tuple[float, float, float]:
        dn = de = dd = 0.0
        for a in self.mag_anomalies:
            q = ((north_m - a.north_m) ** 2 + (east_m - a.east_m) ** 2) / (a.radius_m * a.radius_m)
            if q < 9.0:
                w = math.exp(-q)
                dn += a.field_gauss[0] * w
                de += a.field_gauss[1] * w
                dd += a.field_gauss[2] * w
        return dn, de, dd

    def earth_field_ned(self) -> tuple[float, float, float]:
        inc = math.radians(self.mag_inclination_deg)
        dec = math.radians(self.mag_declination_deg)
        h = self.mag_strength_gauss * math.cos(inc)
        return h * math.cos(dec), h * math.sin(dec), self.mag_strength_gauss * math.sin(inc)

    # --- poses --------------------------------------------------------------------------
    def clearance_m(self, north_m: float, east_m: float) -> float:
        """Distance from a point to the nearest obstacle surface or world edge."""
        edge = min(
            north_m - self.north_min_m, self.north_max_m - north_m, east_m - self.east_min_m, self.east_max_m - east_m
        )
        if len(self.obstacles) == 0:
            return edge
        d = np.hypot(self.obs_n - north_m, self.obs_e - east_m) - self.obs_r
        return float(min(edge, d.min()))

    def sample_free_pose(self, rng: np.random.Generator, clearance_m: float = 2.0, edge_margin_m: float = 5.0) -> tuple[float, float, float]:
        """A random (north, east, yaw) with room around it, not on an obstacle cell."""
        for _ in range(10000):
            n = rng.uniform(self.north_min_m + edge_margin_m, self.north_max_m - edge_margin_m)
            e = rng.uniform(self.east_min_m + edge_margin_m, self.east_max_m - edge_margin_m)
            if self.terrain_at(n, e) == OBSTACLE or self.clearance_m(n, e) < clearance_m:
                continue
            yaw = rng.uniform(-math.pi, math.pi)
            # Room straight ahead too, so an episode does not start facing a trunk.
            ahead = [(n + s * math.cos(yaw), e + s * math.sin(yaw)) for s in (1.0, 2.0, 3.0)]
            if all(self.contains(a, b, 1.0) and self.clearance_m(a, b) >= 1.0 for a, b in ahead):
                return n, e, yaw
        raise WorldError(f"world {self.name!r} has no free pose with {clearance_m} m clearance")

    def class_fractions(self) -> dict[str, float]:
        counts = np.bincount(self.terrain.ravel(), minlength=4) / self.terrain.size
        return {CLASS_NAMES[c]: round(float(counts[c]), 4) for c in range(4)}


# ------------------------------------------------------------------------------------------
# Loading
# ------------------------------------------------------------------------------------------
def load_world(name_or_path: str) -> World:
    """A named world (`train`, `test`) or a world file (.json)."""
    if name_or_path in NAMED_WORLDS:
        path = WORLDS_DIR / f"{name_or_path}.json"
    else:
        path = Path(name_or_path)
        if path.suffix != ".json" or not path.is_file():
            raise WorldError(
                f"unknown world {name_or_path!r}: use one of {', '.join(NAMED_WORLDS)} or the path of a world file (.json)"
            )
    try:
        spec = json.loads(path.read_text())
    except (OSError, ValueError, UnicodeDecodeError) as e:
        raise WorldError(f"cannot read world file {path}: {e}") from e
    try:
        return world_from_spec(spec)
    except WorldError as e:
        raise WorldError(f"world file {path}: {e}") from None


def world_from_spec(spec: dict) -> World:
    if not isinstance(spec, dict):
        raise WorldError(f"a world is a JSON object, not a {type(spec).__name__}")
    try:
        return _generate_cached(json.dumps(spec, sort_keys=True))
    except WorldError:
        raise
    except (TypeError, ValueError, AttributeError, KeyError) as e:  # a field of the wrong kind somewhere
        raise WorldError(f"malformed world: {type(e).__name__}: {e}") from e


@functools.lru_cache(maxsize=4)
def _generate_cached(spec_json: str) -> World:
    return generate_world(json.loads(spec_json))


def _req(spec: dict, key: str, kind=float):
    if key not in spec:
        raise WorldError(f"world file lacks {key!r}")
    try:
        return kind(spec[key])
    except (TypeError, ValueError) as e:
        raise WorldError(f"world file field {key!r} is not a {kind.__name__}") from e


# ------------------------------------------------------------------------------------------
# Generation
# ------------------------------------------------------------------------------------------
def _noise_field(rng: np.random.Generator, shape: tuple[int, int], res_m: float, scale_m: float) -> np.ndarray:
    """Smooth zero-mean unit-variance noise with features about `scale_m` across."""
    coarse_res = max(scale_m / 4.0, res_m)
    ch = max(4, int(math.ceil(shape[0] * res_m / coarse_res)) + 4)
    cw = max(4, int(math.ceil(shape[1] * res_m / coarse_res)) + 4)
    coarse = rng.standard_normal((ch, cw)).astype(np.float32)
    coarse = cv2.GaussianBlur(coarse, (0, 0), sigmaX=1.5, borderType=cv2.BORDER_REFLECT)
    f = cv2.resize(coarse, (shape[1], shape[0]), interpolation=cv2.INTER_CUBIC)
    f -= f.mean()
    f /= f.std() + 1e-9
    return f


def _blob(rng, shape, res_m, n0, e0, north_min, east_min, radius_m, wobble=0.35):
    """Mask of an irregular blob: a slightly elongated disc whose edge is moved in and out by
    smooth 2D noise at two scales, so it has bays and lobes rather than a regular star."""
    rows, cols = shape
    r_cells = radius_m / res_m
    ci = (n0 - north_min) / res_m
    cj = (e0 - east_min) / res_m
    pad = int(r_cells * (1 + 1.6 * wobble) + 3)
    i0, i1 = max(0, int(ci) - pad), min(rows, int(ci) + pad)
    j0, j1 = max(0, int(cj) - pad), min(cols, int(cj) + pad)
    mask = np.zeros(shape, dtype=bool)
    # The layout stream draws the same numbers as before whatever the blob's shape, so the
    # rest of the world (obstacles, landmarks) does not move when the shape model changes.
    k = rng.integers(3, 6)
    phase = rng.uniform(0, 2 * np.pi, size=3)
    amp = rng.uniform(0.3, 1.0, size=3)
    if i0 >= i1 or j0 >= j1:
        return mask
    local = np.random.default_rng([int(k), *(int(p * 1e6) for p in phase)])
    h, w = i1 - i0, j1 - j0
    coarse = _noise_field(local, (h, w), res_m, radius_m * 1.2)
    fine = _noise_field(local, (h, w), res_m, radius_m * 0.35)
    ii, jj = np.mgrid[i0:i1, j0:j1].astype(np.float32)
    # Elongation along a random axis (amp[0] sets the aspect, phase[0] the axis).
    ca, sa = math.cos(phase[0]), math.sin(phase[0])
    u = ((ii - ci) * ca + (jj - cj) * sa) / (1.0 + 0.25 * amp[0])
    v = (-(ii - ci) * sa + (jj - cj) * ca) * (1.0 + 0.25 * amp[0])
    d = np.hypot(u, v) / r_cells
    edge = 1.0 + wobble * (0.8 * amp[1] * coarse + 0.35 * amp[2] * fine)
    mask[i0:i1, j0:j1] = d < edge
    return mask


# Sizes of single obstacles by kind: radius, height, crown radius (m). The woods' trees have
# their own sizes and draw order (in generate_world): changing either moves every world.
_SINGLE = {"tree": ((0.15, 0.3), (5, 10), (2.0, 3.5)), "bush": ((0.4, 0.9), (0.8, 1.6), None),
           "boulder": ((0.3, 0.7), (0.3, 0.9), None)}
_MAX_PER_PATCH = 1000  # obstacles one stand or wood may ask for
_EDGE_CLEAR_M = 1.0  # obstacle centres at least this far inside the world's edge


def _single(rng, kind: str, north_m: float, east_m: float) -> Obstacle:
    rad, hgt, crown = _SINGLE[kind]
    c = rng.uniform(*crown) if crown else 0.0  # drawn first: the order the layout stream has always had
    return Obstacle(kind, north_m, east_m, rng.uniform(*rad), rng.uniform(*hgt), c)


def _count_range(part: dict, part_name: str, key: str) -> tuple[int, int] | None:
    """An optional inclusive [min, max] count of the world file, checked before any is drawn."""
    if key not in part:
        return None
    v = part[key]
    if not (isinstance(v, list) and len(v) == 2 and all(isinstance(x, int) and not isinstance(x, bool) for x in v)
            and 0 <= v[0] <= v[1] <= _MAX_PER_PATCH):
        raise WorldError(f"{part_name}.{key} must be [min, max], whole numbers with 0 <= min <= max <= {_MAX_PER_PATCH}; got {v!r}")
    return v[0], v[1]


def _draw_count(rng, lo_hi: tuple[int, int]) -> int:
    return int(rng.integers(lo_hi[0], lo_hi[1] + 1))


def _spread(rng, kind: str, count: int, n0: float, e0: float, radius_m: float) -> list[Obstacle]:
    """`count` single obstacles spread uniformly over a disc."""
    out = []
    for _ in range(count):
        a, d = rng.uniform(0, 2 * np.pi), radius_m * math.sqrt(rng.uniform(0, 1))
        out.append(_single(rng, kind, n0 + d * math.cos(a), e0 + d * math.sin(a)))
    return out


def _cell_clamped(north_m, east_m, north_min, east_min, res, shape) -> tuple[int, int]:
    i = min(max(int((north_m - north_min) / res), 0), shape[0] - 1)
    j = min(max(int((east_m - east_min) / res), 0), shape[1] - 1)
    return i, j


def _trail_points(rng, north_min, north_max, east_min, east_max, step_m=1.0):
    """A winding trail that enters at one edge and wanders across the world."""
    side = rng.integers(4)
    if side == 0:
        n, e, yaw = north_min + 1, rng.uniform(east_min, east_max), 0.0
    elif side == 1:
        n, e, yaw = north_max - 1, rng.uniform(east_min, east_max), math.pi
    elif side == 2:
        n, e, yaw = rng.uniform(north_min, north_max), east_min + 1, math.pi / 2
    else:
        n, e, yaw = rng.uniform(north_min, north_max), east_max - 1, -math.pi / 2
    yaw += rng.uniform(-0.5, 0.5)
    pts = [(n, e)]
    turn = 0.0
    length = (north_max - north_min) * rng.uniform(1.0, 1.8)
    for _ in range(int(length / step_m)):
        turn = 0.9 * turn + rng.normal(0, 0.05)
        yaw += turn
        n += step_m * math.cos(yaw)
        e += step_m * math.sin(yaw)
        if not (north_min <= n <= north_max and east_min <= e <= east_max):
            break
        pts.append((n, e))
    return pts


def generate_world(spec: dict) -> World:
    name = str(spec.get("name", "custom"))
    size_n = _req(spec, "size_north_m")
    size_e = _req(spec, "size_east_m")
    res = float(spec.get("resolution_m", 0.1))
    if not (20 <= size_n <= 1000 and 20 <= size_e <= 1000):
        raise WorldError("world sides must be between 20 m and 1000 m")
    if not (0.02 <= res <= 0.5):
        raise WorldError("resolution_m must be between 0.02 and 0.5")
    h = spec.get("home", {})
    home = Home(float(h.get("lat_deg", 45.5048)), float(h.get("lon_deg", -73.5772)), float(h.get("alt_m", 40.0)))
    rng = np.random.default_rng(int(spec.get("layout_seed", 0)))
    rows, cols = int(round(size_n / res)), int(round(size_e / res))
    shape = (rows, cols)
    north_min, east_min = -size_n / 2, -size_e / 2
    north_max, east_max = north_min + size_n, east_min + size_e

    t = spec.get("terrain", {})
    # Base terrain from two smooth noise fields: medium by default, rough and smooth patches.
    f_rough = _noise_field(rng, shape, res, float(t.get("patch_scale_m", 10.0)))
    f_smooth = _noise_field(rng, shape, res, float(t.get("patch_scale_m", 10.0)) * 1.5)
    terrain = np.full(shape, MEDIUM, dtype=np.uint8)
    terrain[f_smooth > np.quantile(f_smooth, 1 - float(t.get("smooth_fraction", 0.3)))] = SMOOTH
    terrain[f_rough > np.quantile(f_rough, 1 - float(t.get("rough_fraction", 0.2)))] = ROUGH

    for _ in range(int(spec.get("clearings", {}).get("count", 0))):
        r = rng.uniform(*spec["clearings"].get("radius_m", [5, 10]))
        n0 = rng.uniform(north_min + r, north_max - r)
        e0 = rng.uniform(east_min + r, east_max - r)
        terrain[_blob(rng, shape, res, n0, e0, north_min, east_min, r)] = SMOOTH
    for _ in range(int(spec.get("rock_fields", {}).get("count", 0))):
        r = rng.uniform(*spec["rock_fields"].get("radius_m", [3, 6]))
        n0 = rng.uniform(north_min + r, north_max - r)
        e0 = rng.uniform(east_min + r, east_max - r)
        terrain[_blob(rng, shape, res, n0, e0, north_min, east_min, r)] = ROUGH
    trail_cfg = spec.get("trails", {})
    trail = np.zeros(shape, dtype=np.uint8)
    for _ in range(int(trail_cfg.get("count", 0))):
        pts = _trail_points(rng, north_min, north_max, east_min, east_max)
        width = rng.uniform(*trail_cfg.get("width_m", [2.5, 4.0]))
        poly = np.array([[(e - east_min) / res, (n - north_min) / res] for n, e in pts], dtype=np.int32)
        cv2.polylines(trail, [poly], False, 1, thickness=max(1, int(width / res)), lineType=cv2.LINE_8)
    trail = trail.astype(bool)
    terrain[trail] = SMOOTH

    # Roughness coefficient per cell: a class base times a smooth log-normal field, so the
    # vibration of neighbouring classes overlaps (SPEC: class appearance and feel overlap).
    r = spec.get("roughness", {})
    base = np.array([r.get("smooth", 1.0), r.get("medium", 12.0), r.get("rough", 100.0), r.get("rough", 100.0)], dtype=np.float32)
    sigma_log = float(r.get("patch_sigma_log", 0.25))
    f_var = _noise_field(rng, shape, res, float(t.get("patch_scale_m", 10.0)) * 0.5)

    # Vegetation.
    grass = np.zeros(shape, dtype=bool)
    obstacles: list[Obstacle] = []
    g = spec.get("grass", {})
    stand_rocks = _count_range(g, "grass", "boulders")
    for _ in range(int(g.get("count", 0))):
        rr = rng.uniform(*g.get("radius_m", [5, 10]))
        n0 = rng.uniform(north_min + rr, north_max - rr)
        e0 = rng.uniform(east_min + rr, east_max - rr)
        grass |= _blob(rng, shape, res, n0, e0, north_min, east_min, rr)
        # Rocks in the stand: the grass hides them from the ground camera, not from above.
        if stand_rocks:
            obstacles += _spread(rng, "boulder", _draw_count(rng, stand_rocks), n0, e0, 0.8 * rr)

    fo = spec.get("forests", {})
    floor = fo.get("floor", "medium")
    if floor not in ("medium", "open"):
        raise WorldError(f"forests.floor must be \"medium\" or \"open\", not {floor!r}")
    undergrowth = _count_range(fo, "forests", "undergrowth")
    for _ in range(int(fo.get("count", 0))):
        rr = rng.uniform(*fo.get("radius_m", [8, 14]))
        n0 = rng.uniform(north_min + rr, north_max - rr)
        e0 = rng.uniform(east_min + rr, east_max - rr)
        for _ in range(int(rng.integers(*fo.get("trees", [8, 16])))):  # [min, max): numpy's, as it always was
            a = rng.uniform(0, 2 * np.pi)
            d = rr * math.sqrt(rng.uniform(0, 1))
            tree = Obstacle("tree", n0 + d * math.cos(a), e0 + d * math.sin(a), rng.uniform(0.15, 0.35), rng.uniform(6, 12), rng.uniform(2.5, 4.5))
            # A trail through a wood is cut clear of trunks; the crowns still close over it.
            if not trail[_cell_clamped(tree.north_m, tree.east_m, north_min, east_min, res, shape)]:
                obstacles.append(tree)
        # Undergrowth: bushes and rocks under the crowns (on the trails too), which the aerial
        # image cannot show.
        if undergrowth:
            obstacles += _spread(rng, "bush", _draw_count(rng, undergrowth), n0, e0, rr)
            obstacles += _spread(rng, "boulder", _draw_count(rng, undergrowth), n0, e0, rr)
    sc = spec.get("scatter", {})
    for kind, key in (("tree", "trees"), ("bush", "bushes"), ("boulder", "boulders")):
        for _ in range(int(sc.get(key, 0))):
            n0 = rng.uniform(north_min + 2, north_max - 2)
            e0 = rng.uniform(east_min + 2, east_max - 2)
            obstacles.append(_single(rng, kind, n0, e0))
    # Nothing spread from a stand or wood near the edge may stand in the fence.
    m = _EDGE_CLEAR_M
    obstacles = [o for o in obstacles if north_min + m < o.north_m < north_max - m and east_min + m < o.east_m < east_max - m]
    # Keep obstacles apart so there is always a way between them.
    kept: list[Obstacle] = []
    for o in obstacles:
        if all(math.hypot(o.north_m - k.north_m, o.east_m - k.east_m) > o.radius_m + k.radius_m + 1.2 for k in kept):
            kept.append(o)
    obstacles = kept

    canopy = np.zeros(shape, dtype=np.uint8)
    for o in obstacles:
        cj, ci = (o.east_m - east_min) / res, (o.north_m - north_min) / res
        if o.crown_radius_m > 0:
            cv2.circle(canopy, (int(cj), int(ci)), int(o.crown_radius_m / res), 1, thickness=-1)
        # Ground under trunks, bushes and rocks is the obstacle class.
        cv2.circle(terrain, (int(cj), int(ci)), max(1, int(o.radius_m / res)), OBSTACLE, thickness=-1)
    # Woodland floor is not a groomed trail: under canopy, smooth becomes medium (trails stay);
    # a world whose woods' floor is "open" keeps its classes under the crowns (the paper's woods,
    # where the aerial image's blindness under the crowns is met on ground as good as any).
    under = canopy.astype(bool)
    if floor == "medium":
        terrain[under & ~trail & (terrain == SMOOTH) & (f_var > -0.5)] = MEDIUM
    roughness = base[terrain] * np.exp(sigma_log * f_var)

    mags = []
    m = spec.get("mag_anomalies", {})
    for _ in range(int(m.get("count", 0))):
        s = float(m.get("strength_gauss", 0.05))
        a = rng.uniform(0, 2 * np.pi)
        mags.append(
            MagAnomaly(
                rng.uniform(north_min, north_max), rng.uniform(east_min, east_max), rng.uniform(2.0, 5.0),
                (s * math.cos(a), s * math.sin(a), rng.uniform(-s, s) / 2),
            )
        )

    landmarks = _place_landmarks(rng, int(spec.get("landmarks", 6)), terrain, canopy.astype(bool), grass, res, north_min, east_min, obstacles)

    mg = spec.get("magnetic_field", {})
    return World(
        name=name,
        spec=spec,
        home=home,
        resolution_m=res,
        north_min_m=north_min,
        east_min_m=east_min,
        terrain=terrain,
        roughness=roughness.astype(np.float32),
        grass=grass,
        canopy=canopy.astype(bool),
        obstacles=obstacles,
        mag_anomalies=mags,
        landmarks=landmarks,
        mag_declination_deg=float(mg.get("declination_deg", -14.0)),
        mag_inclination_deg=float(mg.get("inclination_deg", 70.0)),
        mag_strength_gauss=float(mg.get("strength_gauss", 0.53)),
    )


def _place_landmarks(rng, count, terrain, canopy, grass, res, north_min, east_min, obstacles) -> list[Landmark]:
    """Marker panels in the open, one per sector around the centre, so the survey can be aligned."""
    rows, cols = terrain.shape
    size_n, size_e = rows * res, cols * res
    out: list[Landmark] = []
    for k in range(count):
        for _ in range(2000):
            a = 2 * np.pi * (k + rng.uniform(0.2, 0.8)) / max(count, 1)
            d = rng.uniform(0.25, 0.42) * min(size_n, size_e)
            n, e = d * math.cos(a), d * math.sin(a)
            i, j = int((n - north_min) / res), int((e - east_min) / res)
            w = int(1.0 / res)
            if not (w <= i < rows - w and w <= j < cols - w):
                continue
            if canopy[i - w : i + w, j - w : j + w].any() or grass[i - w : i + w, j - w : j + w].any():
                continue
            if any(math.hypot(n - o.north_m, e - o.east_m) < o.radius_m + 1.5 for o in obstacles):
                continue
            out.append(Landmark(f"L{k + 1}", n, e))
            break
    return out
