"""What the world looks like: ground albedo, shadows, fine texture, tall grass and the looks of
the obstacles, derived deterministically from a world and its layout seed.

The ground camera (sensors/camera.py) and the aerial survey (survey.py) both draw from one
Appearance, so what the vehicle sees and what the drone photographed agree.

Class appearance overlaps on purpose (SPEC: the world): every class is drawn over the same
slowly varying soil colours, every class carries some vegetation, and brightness varies with
moisture and shade, so the colour of a single pixel says little about the class. What differs is
texture: packed trails are fine-grained and even, medium ground is tufted, rough ground is
stones with dark gaps between them.

Rasters share the world's convention (row i: north = north_min + (i + 0.5) * res, column j:
east = east_min + (j + 0.5) * res) at `GROUND_RES_M`, finer than the world's class raster.
"""

from __future__ import annotations

import json
import math
import weakref
from dataclasses import dataclass

import cv2
import numpy as np

import firmware_sim.world
from firmware_sim import cache
from firmware_sim.world import ROUGH, SMOOTH, World

GROUND_RES_M = 0.05
MAX_GROUND_PX = 4096  # per side: a larger world gets coarser ground rasters (memory grows with the area)
DETAIL_RES_M = 0.01  # the tileable fine texture
DETAIL_TILE_PX = 512
MIP_LEVELS = 4  # ground rasters at 0.05, 0.1, 0.2, 0.4 m for distant pixels
GRASS_HEIGHT_SCALE_M = 1.5  # grass height raster: uint8 255 is this height
LANDMARK_PANEL_M = 0.6
LANDMARK_SQUARES = 4  # the panel is a LANDMARK_SQUARES x LANDMARK_SQUARES checkerboard


@dataclass(frozen=True)
class Sun:
    azimuth_deg: float = 140.0  # from north, clockwise
    elevation_deg: float = 68.0
    ambient: float = 0.40  # sky light, reaches shade too
    direct: float = 0.62  # sunlight on a surface facing the sun, where it is not shaded

    def direction_ned(self) -> np.ndarray:
        """Unit vector from a surface towards the sun (NED)."""
        az, el = math.radians(self.azimuth_deg), math.radians(self.elevation_deg)
        return np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), -math.sin(el)])

    def shadow_offset_m(self, height_m: float) -> tuple[float, float]:
        """Where the shadow of a point `height_m` above ground falls, relative to its foot."""
        az, el = math.radians(self.azimuth_deg), math.radians(self.elevation_deg)
        d = height_m / math.tan(el)
        return -d * math.cos(az), -d * math.sin(az)


@dataclass(frozen=True)
class Look:
    """How one obstacle looks: its base colour and texture phase."""

    rgb: tuple[float, float, float]
    crown_rgb: tuple[float, float, float]
    phase: float
    crown_base_m: float  # trees: height of the lowest leaves
    crown_centre_m: float
    crown_half_height_m: float


@dataclass
class Appearance:
    world: World
    res_m: float
    north_min_m: float
    east_min_m: float
    ground: list[np.ndarray]  # mip levels, HxWx4 uint8: albedo R, G, B and sun visibility
    detail_amp: np.ndarray  # HxW uint8 at level 0: how strongly the fine texture shows (class)
    detail: np.ndarray  # DETAIL_TILE_PX^2 float32, zero mean: fine texture, tiles the plane
    grass: np.ndarray  # world raster HxWx2 uint8: tall-grass density, height (GRASS_HEIGHT_SCALE_M)
    looks: list[Look]  # per world.obstacles entry
    sun: Sun
    leaf: np.ndarray  # 256x256 float32 in [0, 1]: leaf clumps (crowns, bushes), tiles
    bark: np.ndarray  # 64x256 float32 around x height: bark stripes
    stone: np.ndarray  # 128x128 float32 in [0, 1]: boulder texture

    @property
    def shape(self) -> tuple[int, int]:
        return self.ground[0].shape[:2]

    def albedo_rgb(self) -> np.ndarray:
        return self.ground[0][..., :3]

    def sun_visibility(self) -> np.ndarray:
        return self.ground[0][..., 3]


_CACHE: dict[int, tuple[weakref.ref, Appearance]] = {}


def appearance_for(world: World) -> Appearance:
    """The world's appearance, built once per world object (and read from the disk cache,
    firmware_sim/cache.py, where another process built it before)."""
    hit = _CACHE.get(id(world))
    if hit is not None and hit[0]() is world:
        return hit[1]
    app = cached_appearance(world)
    for k in [k for k, (ref, _) in _CACHE.items() if ref() is None]:
        del _CACHE[k]
    _CACHE[id(world)] = (weakref.ref(world), app)
    return app


def world_digest(world: World) -> str:
    """A key over everything of a world that its rasters are drawn from."""
    return cache.key(json.dumps(world.spec, sort_keys=True), world.terrain, world.grass, world.canopy,
                     repr((world.resolution_m, world.north_min_m, world.east_min_m, world.obstacles, world.landmarks)))


# What draws the appearance: this module and the world's (its class constants). A helper moved
# into another module must join this list, or its changes would not make new cache entries.
_CODE = cache.code_digest(__file__, firmware_sim.world.__file__)


def appearance_digest(world: World, res_m: float, sun: Sun) -> str | None:
    return None if _CODE is None else cache.key(_CODE, world_digest(world), repr((res_m, sun)))


_LOOK_FIELDS = 10  # rgb, crown_rgb, phase, crown_base_m, crown_centre_m, crown_half_height_m
_RASTERS = {"detail_amp": ("u1", (None, None)), "detail": ("f4", (None, None)), "grass": ("u1", (None, None, 2)),
            "leaf": ("f4", (None, None)), "bark": ("f4", (None, None)), "stone": ("f4", (None, None))}


def cached_appearance(world: World) -> Appearance:
    """build_appearance(world) with the defaults, through the disk cache."""
    res_m, sun = ground_resolution_m(world), Sun()
    layout = ({f"ground{i}": ("u1", (None, None, 4)) for i in range(MIP_LEVELS)} | _RASTERS
              | {"looks": ("f8", (len(world.obstacles), _LOOK_FIELDS))})

    def build() -> dict[str, np.ndarray]:
        app = build_appearance(world, res_m, sun)
        arrays = {f"ground{i}": g for i, g in enumerate(app.ground)} | {n: getattr(app, n) for n in _RASTERS}
        arrays["looks"] = np.array([[*lk.rgb, *lk.crown_rgb, lk.phase, lk.crown_base_m, lk.crown_centre_m, lk.crown_half_height_m]
                                    for lk in app.looks], dtype=np.float64).reshape(-1, _LOOK_FIELDS)
        return arrays

    a = cache.cached_arrays("appearance", lambda: appearance_digest(world, res_m, sun), layout, build)
    looks = [Look((float(r[0]), float(r[1]), float(r[2])), (float(r[3]), float(r[4]), float(r[5])), *(float(v) for v in r[6:]))
             for r in a["looks"]]
    return Appearance(world=world, res_m=res_m, north_min_m=world.north_min_m, east_min_m=world.east_min_m,
                      ground=[a[f"ground{i}"] for i in range(MIP_LEVELS)], looks=looks, sun=sun, **{n: a[n] for n in _RASTERS})


# ------------------------------------------------------------------------------------------
# Noise
# ------------------------------------------------------------------------------------------
def _field(rng: np.random.Generator, shape: tuple[int, int], res_m: float, scale_m: float) -> np.ndarray:
    """Zero-mean, about unit-variance smooth noise with features about `scale_m` across (not
    tiled): drawn on a coarse grid, normalised there, and scaled up."""
    step = max(scale_m / 3.0, res_m)
    k = step / res_m
    ch = int(math.ceil(shape[0] / k)) + 6
    cw = int(math.ceil(shape[1] / k)) + 6
    coarse = cv2.GaussianBlur(rng.standard_normal((ch, cw)).astype(np.float32), (0, 0), 1.0, borderType=cv2.BORDER_REFLECT)
    inner = coarse[3:-3, 3:-3]
    coarse = (coarse - inner.mean()) / (inner.std() + 1e-9)
    m = np.array([[1.0 / k, 0, 3.0 + 0.5 / k - 0.5], [0, 1.0 / k, 3.0 + 0.5 / k - 0.5]], dtype=np.float64)
    return cv2.warpAffine(coarse, m, (shape[1], shape[0]), flags=cv2.INTER_CUBIC | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_REFLECT)


def _tile(rng: np.random.Generator, size: int, sigma_px: float) -> np.ndarray:
    """A square noise tile that wraps seamlessly; zero mean, unit variance."""
    pad = int(4 * sigma_px) + 2
    base = rng.standard_normal((size, size)).astype(np.float32)
    big = np.pad(base, pad, mode="wrap")
    t = cv2.GaussianBlur(big, (0, 0), sigma_px)[pad : pad + size, pad : pad + size]
    t -= t.mean()
    t /= t.std() + 1e-9
    return t


def _tiled(tile: np.ndarray, shape: tuple[int, int], rng: np.random.Generator) -> np.ndarray:
    """`tile` repeated over `shape` from a random offset."""
    n = tile.shape[0]
    oy, ox = (int(v) for v in rng.integers(0, n, size=2))
    big = cv2.copyMakeBorder(tile, 0, shape[0] + oy - n + 1, 0, shape[1] + ox - n + 1, cv2.BORDER_WRAP)
    return big[oy : oy + shape[0], ox : ox + shape[1]]


def _fine(rng: np.random.Generator, shape: tuple[int, int], sigma_px: float) -> np.ndarray:
    """Fine noise for a large raster: two tiles of incommensurate periods, so it never repeats
    visibly; much cheaper than drawing a full-size field."""
    a = _tiled(_tile(rng, 509, sigma_px), shape, rng)
    b = _tiled(_tile(rng, 383, sigma_px), shape, rng)
    return (a + b) * np.float32(1 / math.sqrt(2))


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-x))


# ------------------------------------------------------------------------------------------
# Building
# ------------------------------------------------------------------------------------------
def _rgb(*v: float) -> np.ndarray:
    return np.array(v, dtype=np.float32)


SOILS = (_rgb(0.62, 0.53, 0.40), _rgb(0.46, 0.37, 0.28), _rgb(0.55, 0.51, 0.45), _rgb(0.58, 0.44, 0.33))
VEG_GREEN = _rgb(0.34, 0.41, 0.21)
VEG_DRY = _rgb(0.58, 0.54, 0.36)
STONE = _rgb(0.58, 0.56, 0.52)
LITTER = _rgb(0.36, 0.28, 0.19)
DETAIL_BY_CLASS = (0.07, 0.16, 0.30, 0.30)  # fine-texture contrast: smooth, medium, rough, obstacle
DETAIL_AMP_SCALE = 0.5  # detail_amp uint8 255 is this contrast


def ground_resolution_m(world: World) -> float:
    """GROUND_RES_M, or coarser for worlds wider than MAX_GROUND_PX * GROUND_RES_M (205 m)."""
    side = max(world.north_max_m - world.north_min_m, world.east_max_m - world.east_min_m)
    return max(GROUND_RES_M, side / MAX_GROUND_PX)


def build_appearance(world: World, res_m: float | None = None, sun: Sun | None = None) -> Appearance:
    res_m = res_m or ground_resolution_m(world)
    sun = sun or Sun()
    seed = int(world.spec.get("layout_seed", 0))
    rng = np.random.default_rng([seed, 0xA1BED0])
    k = world.resolution_m / res_m
    rows, cols = int(round(world.shape[0] * k)), int(round(world.shape[1] * k))
    shape = (rows, cols)
    f32 = np.float32

    # Soft class weights on the fine grid, boundaries wavy by a few cm so they are not blocky.
    jj = np.arange(cols, dtype=f32)[None, :]
    ii = np.arange(rows, dtype=f32)[:, None]
    wobble = f32(0.06 / world.resolution_m)
    map_x = (jj + 0.5) / f32(k) - 0.5 + _field(rng, shape, res_m, 0.8) * wobble
    map_y = (ii + 0.5) / f32(k) - 0.5 + _field(rng, shape, res_m, 0.8) * wobble
    cls = cv2.remap(world.terrain, map_x, map_y, cv2.INTER_NEAREST, borderMode=cv2.BORDER_REPLICATE)
    del map_x, map_y
    blur = 0.06 / res_m
    w_s = cv2.GaussianBlur((cls == SMOOTH).astype(f32), (0, 0), blur)
    w_r = cv2.GaussianBlur((cls >= ROUGH).astype(f32), (0, 0), blur)
    w_m = np.clip(1.0 - w_s - w_r, 0.0, 1.0)

    # Slowly varying colour fields, computed coarse: the soil (four soils blended, whatever the
    # class) and the vegetation (green to dry).
    cres = 4 * res_m
    cshape = (int(math.ceil(rows / 4)), int(math.ceil(cols / 4)))

    def up(a: np.ndarray) -> np.ndarray:
        return cv2.pyrUp(cv2.pyrUp(a.astype(f32)))[:rows, :cols]

    logits = np.stack([_field(rng, cshape, cres, 16.0) for _ in SOILS], axis=-1) * 2.2
    logits -= logits.max(axis=-1, keepdims=True)
    wsoil = np.exp(logits)
    wsoil /= wsoil.sum(axis=-1, keepdims=True)
    soil_c = (wsoil @ np.stack(SOILS)) * (1.0 + 0.11 * _field(rng, cshape, cres, 7.0))[..., None]
    tint = _sigmoid(1.6 * _field(rng, cshape, cres, 5.0))[..., None]
    veg_c = VEG_GREEN * (1 - tint) + VEG_DRY * tint
    soil, veg, patchy = up(soil_c), up(veg_c), up(_field(rng, cshape, cres, 2.5))
    canopy = cv2.GaussianBlur(world.canopy.astype(f32), (0, 0), 0.4 / world.resolution_m)
    canopy = cv2.resize(canopy, (cols, rows), interpolation=cv2.INTER_LINEAR)

    # Per pixel, the albedo is soil * a_soil + vegetation * a_veg + stone * a_stone +
    # litter * a_litter; the weights carry all the class logic, so the heavy work is on
    # single-channel rasters.
    grain = _fine(rng, shape, 0.05 / res_m)
    tufts = _fine(rng, shape, 0.12 / res_m)
    moist = 1.0 + 0.05 * _fine(rng, shape, 0.5 / res_m)
    clumps = _fine(rng, shape, 0.25 / res_m)
    cover_s = 0.30 * _sigmoid(2.0 * (patchy - 0.8) + 0.4 * tufts)
    cover_m = 0.85 * _sigmoid(0.9 * patchy + 1.3 * tufts + 1.3 * clumps)
    cover_r = 0.35 * _sigmoid(1.5 * (patchy - 0.2) + 1.0 * tufts)
    del clumps
    st = _fine(rng, shape, 0.07 / res_m) + 0.4 * _fine(rng, shape, 0.03 / res_m)
    sm = _sigmoid(6.0 * (st - 0.1))  # stones, with dark gaps between them
    tone = 0.85 + 0.18 * _fine(rng, shape, 0.25 / res_m)
    del st
    wr_open = w_r * (1 - cover_r)
    a_soil = w_s * (1.04 + 0.025 * grain) * (1 - cover_s) + w_m * (0.98 + 0.07 * grain) * (1 - cover_m)
    a_soil += wr_open * (0.66 * (1 - sm) + 0.45 * tone * sm)
    a_veg = w_s * cover_s + w_m * (0.92 + 0.1 * tufts) * cover_m + w_r * cover_r
    a_stone = wr_open * 0.55 * tone * sm
    del grain, tufts, cover_s, cover_m, cover_r, sm, tone, wr_open, patchy
    # Woodland floor: leaf litter under the crowns.
    lw = 0.55 * canopy
    a_litter = lw * (1.0 + 0.18 * _fine(rng, shape, 0.1 / res_m))
    keep = (1 - lw) * moist
    a_soil *= keep
    a_veg *= keep
    a_stone *= keep
    del lw, keep, moist
    albedo = soil * a_soil[..., None]
    albedo += veg * a_veg[..., None]
    albedo += STONE * a_stone[..., None]
    albedo += LITTER * a_litter[..., None]
    del soil, veg, a_soil, a_veg, a_stone, a_litter, w_s, w_m, w_r

    # Sunlight: deep, dappled shade under the crowns, shadows of bushes and boulders.
    dn, de = sun.shadow_offset_m(6.0)  # a typical crown's height
    shift = np.array([[1, 0, de / res_m], [0, 1, dn / res_m]], dtype=np.float32)
    crown_shadow = cv2.warpAffine(canopy, shift, (cols, rows), borderMode=cv2.BORDER_CONSTANT)
    dapple = _sigmoid(3.0 * _fine(rng, shape, 0.35 / res_m))
    sunlit = 1.0 - crown_shadow * (0.92 - 0.55 * dapple)
    del crown_shadow, dapple
    cast = np.zeros(shape, dtype=np.float32)
    for o in world.obstacles:
        if o.kind == "tree":
            continue
        sn, se = sun.shadow_offset_m(0.5 * o.height_m)
        c = (int(round((o.east_m + se - world.east_min_m) / res_m)), int(round((o.north_m + sn - world.north_min_m) / res_m)))
        cv2.circle(cast, c, int(round(o.radius_m * 1.05 / res_m)), 1.0, thickness=-1)
    cast = cv2.GaussianBlur(cast, (0, 0), 0.08 / res_m)
    sunlit *= 1.0 - 0.6 * cast
    del cast

    detail_amp = np.array(DETAIL_BY_CLASS, dtype=np.float32)[cls] * (1.0 - 0.5 * canopy)
    del canopy, cls

    _draw_landmark_panels(world, albedo, sunlit, detail_amp, res_m)

    ground0 = np.empty((rows, cols, 4), dtype=np.uint8)
    ground0[..., :3] = np.clip(albedo * 255.0, 0, 255)
    ground0[..., 3] = np.clip(sunlit * 255.0, 0, 255)
    del albedo, sunlit
    levels = [ground0]
    for _ in range(MIP_LEVELS - 1):
        levels.append(cv2.pyrDown(levels[-1]))

    detail = _tile(rng, DETAIL_TILE_PX, 1.2) * 0.7 + _tile(rng, DETAIL_TILE_PX, 3.0) * 0.5

    # Tall grass: density with a soft edge, height varying between stands.
    g = cv2.GaussianBlur(world.grass.astype(np.float32), (0, 0), max(0.5, 0.15 / world.resolution_m))
    hgt = 0.85 + 0.15 * _field(rng, world.shape, world.resolution_m, 4.0) + 0.06 * _field(rng, world.shape, world.resolution_m, 0.4)
    grass = np.empty(world.shape + (2,), dtype=np.uint8)
    grass[..., 0] = np.clip(g * 255.0, 0, 255)
    grass[..., 1] = np.clip(np.clip(hgt, 0.55, 1.3) * (g > 0.02) / GRASS_HEIGHT_SCALE_M * 255.0, 0, 255)

    looks = _looks(world, np.random.default_rng([seed, 0x100C5]))  # own stream: textures do not depend on the obstacle count
    leaf = _sigmoid(2.2 * (_tile(rng, 256, 2.0) + 0.6 * _tile(rng, 256, 6.0)))
    bark = np.clip(0.5 + 0.25 * cv2.resize(_tile(rng, 64, 1.0), (256, 64)) + 0.1 * _tile(rng, 256, 2.0)[:64], 0, 1)
    stone = np.clip(0.5 + 0.22 * _tile(rng, 128, 1.5) + 0.15 * _tile(rng, 128, 5.0), 0, 1)
    return Appearance(
        world=world, res_m=res_m, north_min_m=world.north_min_m, east_min_m=world.east_min_m,
        ground=levels, detail_amp=np.clip(detail_amp * (255.0 / DETAIL_AMP_SCALE), 0, 255).astype(np.uint8), detail=detail.astype(np.float32),
        grass=grass, looks=looks, sun=sun, leaf=leaf.astype(np.float32), bark=bark.astype(np.float32), stone=stone.astype(np.float32),
    )


def _looks(world: World, rng: np.random.Generator) -> list[Look]:
    out = []
    for o in world.obstacles:
        t = rng.uniform(-1, 1, size=3).astype(np.float32)
        if o.kind == "tree":
            rgb = (0.34 + 0.06 * t[0], 0.29 + 0.05 * t[0], 0.24 + 0.04 * t[1])
            crown = (0.22 + 0.05 * t[1], 0.33 + 0.06 * t[2], 0.14 + 0.04 * t[0])
            base = o.height_m * rng.uniform(0.28, 0.42)
            top = o.height_m
            centre, half = 0.5 * (base + top), 0.5 * (top - base)
        elif o.kind == "bush":
            rgb = (0.25 + 0.05 * t[0], 0.35 + 0.06 * t[1], 0.17 + 0.04 * t[2])
            crown, centre, half, base = rgb, 0.0, 0.0, 0.0
        else:
            g = 0.50 + 0.08 * t[0]
            rgb = (g + 0.03 * t[1], g, g - 0.03 + 0.03 * t[2])
            crown, centre, half, base = rgb, 0.0, 0.0, 0.0
        out.append(Look(tuple(float(v) for v in rgb), tuple(float(v) for v in crown), float(rng.uniform(0, 1)), float(base), float(centre), float(half)))
    return out


def _draw_landmark_panels(world: World, albedo: np.ndarray, sunlit: np.ndarray, detail_amp: np.ndarray, res_m: float) -> None:
    """Checkerboard panels laid flat on the ground, aligned with north and east, centred on the
    landmark to well under a raster cell (each cell's coverage is supersampled)."""
    half = LANDMARK_PANEL_M / 2
    sq = LANDMARK_PANEL_M / LANDMARK_SQUARES
    ss = 6
    off = (np.arange(ss, dtype=np.float64) + 0.5) / ss - 0.5
    for lm in world.landmarks:
        i0 = int(math.floor((lm.north_m - half - world.north_min_m) / res_m)) - 1
        j0 = int(math.floor((lm.east_m - half - world.east_min_m) / res_m)) - 1
        n_px = int(math.ceil(LANDMARK_PANEL_M / res_m)) + 3
        i0, j0 = max(i0, 0), max(j0, 0)
        i1, j1 = min(i0 + n_px, albedo.shape[0]), min(j0 + n_px, albedo.shape[1])
        if i0 >= i1 or j0 >= j1:
            continue
        # Sub-sample positions relative to the panel's corner, in metres.
        ni = world.north_min_m + (np.arange(i0, i1)[:, None] + 0.5 + off[None, :]) * res_m - (lm.north_m - half)
        ej = world.east_min_m + (np.arange(j0, j1)[:, None] + 0.5 + off[None, :]) * res_m - (lm.east_m - half)
        inside_n = (ni >= 0) & (ni < LANDMARK_PANEL_M)
        inside_e = (ej >= 0) & (ej < LANDMARK_PANEL_M)
        qn = np.floor(ni / sq).astype(int)
        qe = np.floor(ej / sq).astype(int)
        # (rows, ss, cols, ss): inside and white, per sub-sample.
        inside = inside_n[:, :, None, None] & inside_e[None, None, :, :]
        white = ((qn[:, :, None, None] + qe[None, None, :, :]) % 2 == 0) & inside
        cover = inside.mean(axis=(1, 3)).astype(np.float32)
        value = (0.06 + 0.86 * white.sum(axis=(1, 3)) / np.maximum(inside.sum(axis=(1, 3)), 1)).astype(np.float32)
        a = albedo[i0:i1, j0:j1]
        a[...] = a * (1 - cover[..., None]) + value[..., None] * cover[..., None]
        sunlit[i0:i1, j0:j1] = sunlit[i0:i1, j0:j1] * (1 - cover) + cover
        detail_amp[i0:i1, j0:j1] *= 1 - cover
