"""The aerial survey: the orthomosaic a drone flying over the world would deliver, and the
landmark table measured on the ground with the vehicle's RTK GPS.

The mosaic shows the world from above at <= 0.05 m/px (coarser in proportion for worlds wider
than 205 m, see appearance.MAX_GROUND_PX): the ground (same appearance as the
ground camera sees), tall grass tops, boulders, bushes, and tree crowns covering whatever is
under them, with the landmark panels (checkerboards) visible in the open. Like a real mosaic it
is not aligned with the local frame: it is rotated, scaled and shifted by a similarity drawn
from the world's layout seed, and only the landmarks tie it to the ground (`offroad align`).

Outputs of `write_survey(world, DIR)`:
- SURVEY.png: the mosaic (RGB).
- LANDMARKS.csv: name,pixel_x,pixel_y,lat_deg,lon_deg: pixel_x/pixel_y are where the panel's
  centre is in SURVEY.png (x right, y down, pixel centres at integers, OpenCV's convention);
  lat/lon are the RTK GPS measurement of the panel (a few cm of noise).

`truth_patch` gives the aerial patch at a pose straight from the world geometry, for checking
the on-board patch cut from the aligned mosaic.
"""

from __future__ import annotations

import csv
import math
import weakref
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from firmware_sim import cache
from firmware_sim.appearance import (
    GRASS_HEIGHT_SCALE_M,
    GROUND_RES_M,
    Appearance,
    appearance_digest,
    appearance_for,
    ground_resolution_m,
)
from firmware_sim.world import World

SURVEY_IMAGE = "SURVEY.png"
LANDMARKS_CSV = "LANDMARKS.csv"
MARGIN_M = 18.0  # the mosaic reaches this far beyond the world's boundary: past the farthest corner of any
# aerial patch (onboard.aerial.PATCHES; the `sim` one reaches 17.2 m) cut anywhere in the world
PATCH_SHAPE = (72, 128)  # rows (along the heading), columns (across)
PATCH_LENGTH_M = 9.0
PATCH_WIDTH_M = 12.0
PATCH_AHEAD_M = 1.5


@dataclass(frozen=True)
class SurveyGeometry:
    """The true similarity between mosaic pixels (x right, y down) and local NED metres:
        north = n0 + s * (-sin(r) * x - cos(r) * y)
        east  = e0 + s * ( cos(r) * x - sin(r) * y)
    (r = 0: north up, east right)."""

    resolution_m: float
    rotation_rad: float
    n0_m: float
    e0_m: float
    width_px: int
    height_px: int

    def matrix(self) -> np.ndarray:
        """2x3: [north, east] = M @ [x, y, 1]."""
        s, r = self.resolution_m, self.rotation_rad
        return np.array([[-s * math.sin(r), -s * math.cos(r), self.n0_m], [s * math.cos(r), -s * math.sin(r), self.e0_m]])

    def inverse(self) -> np.ndarray:
        """2x3: [x, y] = M^-1 @ [north, east, 1]."""
        m = self.matrix()
        a = np.linalg.inv(m[:, :2])
        return np.hstack([a, -(a @ m[:, 2:])])

    def pixel_to_ned(self, x, y):
        m = self.matrix()
        return m[0, 0] * x + m[0, 1] * y + m[0, 2], m[1, 0] * x + m[1, 1] * y + m[1, 2]

    def ned_to_pixel(self, north, east):
        m = self.inverse()
        return m[0, 0] * north + m[0, 1] * east + m[0, 2], m[1, 0] * north + m[1, 1] * east + m[1, 2]


def survey_geometry(world: World) -> SurveyGeometry:
    """The mosaic's pose against the world: a random similarity from the layout seed."""
    rng = np.random.default_rng([int(world.spec.get("layout_seed", 0)), 0x5A7E1])
    # 0.040..0.050 m/px; coarser in proportion for worlds whose ground rasters are coarser.
    s = float(rng.uniform(0.040, 0.050)) * ground_resolution_m(world) / GROUND_RES_M
    r = float(rng.choice([-1, 1]) * rng.uniform(1.5, 6.0) * math.pi / 180)
    shift = rng.uniform(0.5, 3.0, size=2)  # extra metres beyond the margin, top left
    probe = SurveyGeometry(s, r, 0.0, 0.0, 1, 1)
    cn = [world.north_min_m - MARGIN_M, world.north_max_m + MARGIN_M]
    ce = [world.east_min_m - MARGIN_M, world.east_max_m + MARGIN_M]
    xs, ys = zip(*(probe.ned_to_pixel(n, e) for n in cn for e in ce))
    x0, y0 = min(xs) - shift[0] / s, min(ys) - shift[1] / s
    n0, e0 = probe.pixel_to_ned(x0, y0)
    w = int(math.ceil(max(xs) - x0 + shift[0] / s)) + 1
    h = int(math.ceil(max(ys) - y0 + shift[1] / s)) + 1
    return SurveyGeometry(s, r, float(n0), float(e0), w, h)


# ------------------------------------------------------------------------------------------
# The orthophoto in the world's own frame
# ------------------------------------------------------------------------------------------
@dataclass
class Ortho:
    """Top view RGB (uint8) aligned with the world: row i is north = north_min + (i + 0.5) * res,
    column j is east = east_min + (j + 0.5) * res, over the world plus MARGIN_M."""

    rgb: np.ndarray
    half: np.ndarray  # cv2.pyrDown of rgb (2 * res), what patches are cut from
    res_m: float
    north_min_m: float
    east_min_m: float


_ORTHO: dict[int, tuple[weakref.ref, Ortho]] = {}


def ortho_for(world: World) -> Ortho:
    hit = _ORTHO.get(id(world))
    if hit is not None and hit[0]() is world:
        return hit[1]
    o = cached_ortho(world)
    for k in [k for k, (ref, _) in _ORTHO.items() if ref() is None]:
        del _ORTHO[k]
    _ORTHO[id(world)] = (weakref.ref(world), o)
    return o


_CODE = cache.code_digest(__file__)  # what draws the orthophoto from the appearance


def cached_ortho(world: World) -> Ortho:
    """build_ortho of the world's appearance, through the disk cache (firmware_sim/cache.py)."""
    app = appearance_for(world)

    def digest() -> str | None:
        of_app = appearance_digest(world, app.res_m, app.sun)
        return None if _CODE is None or of_app is None else cache.key(_CODE, of_app)

    def build() -> dict[str, np.ndarray]:
        o = build_ortho(world, app)
        return {"rgb": o.rgb, "half": o.half, "origin_m": np.array([o.res_m, o.north_min_m, o.east_min_m])}

    a = cache.cached_arrays("ortho", digest, {"rgb": ("u1", (None, None, 3)), "half": ("u1", (None, None, 3)), "origin_m": ("f8", (3,))}, build)
    res_m, north_min_m, east_min_m = (float(v) for v in a["origin_m"])
    return Ortho(a["rgb"], a["half"], res_m, north_min_m, east_min_m)


def build_ortho(world: World, app: Appearance) -> Ortho:
    res = app.res_m
    pad = int(round(MARGIN_M / res))
    sun = app.sun
    g = app.ground[0]
    light = sun.ambient + sun.direct * (g[..., 3].astype(np.float32) / 255.0)
    rgb = g[..., :3].astype(np.float32) * (light / 255.0)[..., None]
    rows, cols = rgb.shape[:2]
    rng = np.random.default_rng([int(world.spec.get("layout_seed", 0)), 0x0A7E0])

    # Tall grass seen from above: the tops, with the ground showing through between them.
    dens = cv2.resize(app.grass[..., 0], (cols, rows), interpolation=cv2.INTER_LINEAR).astype(np.float32) / 255.0
    if dens.max() > 0:
        tops = 0.45 + 0.5 * np.clip(0.5 + 0.35 * _noise(rng, (rows, cols), 1.2), 0, 1)
        hgt = cv2.resize(app.grass[..., 1], (cols, rows), interpolation=cv2.INTER_LINEAR).astype(np.float32) * (GRASS_HEIGHT_SCALE_M / 255.0)
        grass_rgb = np.array([0.46, 0.50, 0.26], dtype=np.float32) * (0.8 + 0.25 * (hgt - 0.85))[..., None]
        a = (0.5 * dens)[..., None]
        rgb = rgb * (1 - a) + grass_rgb * tops[..., None] * (sun.ambient + sun.direct) * a

    # Outside the world: the fields beyond, and the boundary hedge.
    rgb = cv2.copyMakeBorder(rgb, pad, pad, pad, pad, cv2.BORDER_REFLECT) * np.float32(0.92)
    hedge = np.zeros(rgb.shape[:2], dtype=np.float32)
    w_px = int(round(0.8 / res))
    hedge[pad - w_px : pad, pad - w_px : -pad + w_px] = 1
    hedge[-pad : -pad + w_px, pad - w_px : -pad + w_px] = 1
    hedge[pad - w_px : -pad + w_px, pad - w_px : pad] = 1
    hedge[pad - w_px : -pad + w_px, -pad : -pad + w_px] = 1
    leafy = 0.6 + 0.5 * _noise(rng, rgb.shape[:2], 2.0).clip(-1, 1) * 0.5
    hm = hedge[..., None]
    rgb = rgb * (1 - hm) + np.array([0.20, 0.30, 0.13], dtype=np.float32) * leafy[..., None] * hm

    # Obstacles from above, lowest first so crowns cover what is under them.
    nmin, emin = world.north_min_m - pad * res, world.east_min_m - pad * res
    order = sorted(range(len(world.obstacles)), key=lambda i: world.obstacles[i].height_m)
    sd = sun.direction_ned()
    leaf = app.leaf
    for i in order:
        o, look = world.obstacles[i], app.looks[i]
        if o.kind == "tree":
            radius, base, tex, edge = o.crown_radius_m, look.crown_rgb, leaf, 0.22
        elif o.kind == "bush":
            radius, base, tex, edge = o.radius_m * 1.05, look.rgb, leaf, 0.15
        else:
            radius, base, tex, edge = o.radius_m, look.rgb, app.stone, 0.06
        ci, cj = (o.north_m - nmin) / res - 0.5, (o.east_m - emin) / res - 0.5
        rp = radius * (1 + edge) / res + 2
        i0, i1 = max(int(ci - rp), 0), min(int(ci + rp) + 2, rgb.shape[0])
        j0, j1 = max(int(cj - rp), 0), min(int(cj + rp) + 2, rgb.shape[1])
        if i0 >= i1 or j0 >= j1:
            continue
        ii, jj = np.mgrid[i0:i1, j0:j1].astype(np.float32)
        dn, de = (ii - ci) * res / radius, (jj - cj) * res / radius  # unit disc coordinates
        tv = tex[(ii * (tex.shape[0] / 96.0)).astype(np.int64) % tex.shape[0], (jj * (tex.shape[1] / 96.0)).astype(np.int64) % tex.shape[1]]
        ang = np.arctan2(dn, de)
        wob = 1.0 + edge * (0.6 * np.sin(5 * ang + 6.3 * look.phase) + 0.4 * np.sin(9 * ang + 2.1 * look.phase) - 0.3 + 0.6 * (tv - 0.5))
        rr2 = dn * dn + de * de
        inside = rr2 < wob * wob
        if not inside.any():
            continue
        up = np.sqrt(np.clip(1.0 - rr2 / np.maximum(wob * wob, 1e-6), 0.0, 1.0))
        lam = np.clip(dn * sd[0] + de * sd[1] - up * sd[2], 0.0, None) / np.sqrt(dn * dn + de * de + up * up + 1e-9)
        shade = sun.ambient * (0.7 + 0.3 * up) + sun.direct * lam
        texf = 0.55 + 0.7 * tv if tex is leaf else 0.75 + 0.5 * tv
        col = np.array(base, dtype=np.float32) * (shade * texf)[..., None]
        # Antialiased rim.
        a = np.clip((wob - np.sqrt(rr2)) * radius / res, 0.0, 1.0)[..., None]
        sub = rgb[i0:i1, j0:j1]
        sub[...] = sub * (1 - a) + col * a

    out = np.clip(rgb * 255.0 + 0.5, 0, 255).astype(np.uint8)
    return Ortho(out, cv2.pyrDown(out), res, nmin, emin)


def _noise(rng: np.random.Generator, shape: tuple[int, int], sigma_px: float) -> np.ndarray:
    n = cv2.GaussianBlur(rng.standard_normal(shape).astype(np.float32), (0, 0), sigma_px)
    return n / (n.std() + 1e-9)


# ------------------------------------------------------------------------------------------
# The mosaic and the landmark table
# ------------------------------------------------------------------------------------------
def render_survey(world: World) -> tuple[np.ndarray, SurveyGeometry]:
    """The mosaic (HxWx3 RGB uint8) and its true geometry."""
    geo = survey_geometry(world)
    o = ortho_for(world)
    m = geo.matrix()
    # survey pixel -> NED -> ortho pixel (column from east, row from north)
    k = 1.0 / o.res_m
    to_ortho = np.array([[0.0, k, -o.east_min_m * k - 0.5], [k, 0.0, -o.north_min_m * k - 0.5]]) @ np.vstack([m, [0, 0, 1]])
    img = cv2.warpAffine(o.rgb, to_ortho, (geo.width_px, geo.height_px), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                         borderMode=cv2.BORDER_CONSTANT, borderValue=(0, 0, 0))
    return img, geo


@dataclass(frozen=True)
class LandmarkRow:
    name: str
    pixel_x: float
    pixel_y: float
    lat_deg: float
    lon_deg: float


def landmark_rows(world: World, geo: SurveyGeometry, gps_sigma_m: float = 0.02) -> list[LandmarkRow]:
    """Where each panel is in the mosaic, and where the RTK GPS measured it."""
    rng = np.random.default_rng([int(world.spec.get("layout_seed", 0)), 0x6B5])
    out = []
    for lm in world.landmarks:
        x, y = geo.ned_to_pixel(lm.north_m, lm.east_m)
        dn, de = rng.normal(0.0, gps_sigma_m, size=2)
        lat, lon, _ = world.home.ned_to_lla(lm.north_m + dn, lm.east_m + de)
        out.append(LandmarkRow(lm.name, float(x), float(y), lat, lon))
    return out


def write_landmarks_csv(path: str | Path, rows: list[LandmarkRow]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["name", "pixel_x", "pixel_y", "lat_deg", "lon_deg"])
        for r in rows:
            w.writerow([r.name, f"{r.pixel_x:.3f}", f"{r.pixel_y:.3f}", f"{r.lat_deg:.9f}", f"{r.lon_deg:.9f}"])


def write_survey(world: World, out_dir: str | Path) -> dict[str, str]:
    """Write SURVEY.png and LANDMARKS.csv for a world into out_dir; returns their paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    img, geo = render_survey(world)
    png = out / SURVEY_IMAGE
    # zlib level 1: a third less time than level 3 (0.9 s against 1.4 s a world) for a file of the same size
    if not cv2.imwrite(str(png), cv2.cvtColor(img, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 1]):
        raise OSError(f"cannot write {png}")
    table = out / LANDMARKS_CSV
    write_landmarks_csv(table, landmark_rows(world, geo))
    return {"image": str(png), "landmarks": str(table)}


# ------------------------------------------------------------------------------------------
# The truth patch
# ------------------------------------------------------------------------------------------
def patch_matrix(north_m: float, east_m: float, yaw_rad: float, shape=PATCH_SHAPE, length_m: float = PATCH_LENGTH_M,
                 width_m: float = PATCH_WIDTH_M, ahead_m: float = PATCH_AHEAD_M) -> np.ndarray:
    """2x3: [north, east] = M @ [column, row, 1] for a patch at a pose. Columns run left to right
    across the vehicle, rows from the front (top) to the back (bottom)."""
    rows, cols = shape
    sx, sy = width_m / cols, length_m / rows
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    # right = (col + 0.5) * sx - width/2, fwd = ahead + length/2 - (row + 0.5) * sy
    r0 = 0.5 * sx - width_m / 2
    f0 = ahead_m + length_m / 2 - 0.5 * sy
    # north = n + fwd * c - right * s, east = e + fwd * s + right * c
    return np.array(
        [[-sx * s, -sy * c, north_m + f0 * c - r0 * s], [sx * c, -sy * s, east_m + f0 * s + r0 * c]]
    )


def truth_patch(world: World, north_m: float, east_m: float, yaw_rad: float, shape=PATCH_SHAPE, **kw) -> np.ndarray:
    """The aerial patch (rows x cols x 3 RGB uint8) at a pose, from the world itself."""
    o = ortho_for(world)
    k = 1.0 / o.res_m
    # ortho pixel (column from east, row from north), then the half level: cv2.pyrDown centres
    # its pixel i on the full level's pixel 2i.
    to_half = 0.5 * np.array([[0.0, k, -o.east_min_m * k - 0.5], [k, 0.0, -o.north_min_m * k - 0.5]])
    m = to_half @ np.vstack([patch_matrix(north_m, east_m, yaw_rad, shape, **kw), [0, 0, 1]])
    return cv2.warpAffine(o.half, m, (shape[1], shape[0]), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                          borderMode=cv2.BORDER_CONSTANT, borderValue=(128, 128, 128))
