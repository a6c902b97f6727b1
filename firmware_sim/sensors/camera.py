"""The first-person ground camera: a 90-degree pinhole camera at the front of the buggy, 0.4 m
above the ground and pitched down, rendering the world in perspective.

What it draws: the textured ground (firmware_sim/appearance.py), tree trunks, crowns, bushes
and boulders with occlusion, the world's boundary hedge, tall grass (taller than the camera,
so a stand hides the ground behind it and blinds the camera inside it), the sky, distance
haze, and the camera's own imperfections: auto-exposure that lags, drifting white balance,
passing clouds that change the sunlight, vignetting and sensor noise.

How it stays fast (a frame at 72x128 well under 2 ms on one core): the camera rays are fixed
in the body frame; per frame they are rotated once by the pose, the ground is one
`cv2.remap` per band of rows from a mip level of the albedo matched to the rows' footprint,
obstacles are intersected only inside the screen boxes of the nearby ones (all of them in one
vectorised batch), and the grass is marched per column at a few sample distances.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from firmware_sim.appearance import (
    DETAIL_AMP_SCALE,
    DETAIL_RES_M,
    DETAIL_TILE_PX,
    GRASS_HEIGHT_SCALE_M,
    MIP_LEVELS,
    Appearance,
    appearance_for,
    ground_resolution_m,
)
from firmware_sim.world import OBSTACLE, World
from protocol.peripheral import FLAG_SYNTHETIC, CameraFrame

NOT_GROUND = 255  # class map value of pixels that do not show the ground
_HAZE = np.array([0.74, 0.78, 0.82], dtype=np.float32)
_SKY_HORIZON = np.array([0.78, 0.83, 0.88], dtype=np.float32)
_SKY_ZENITH = np.array([0.42, 0.58, 0.84], dtype=np.float32)
_HEDGE = np.array([0.20, 0.30, 0.13], dtype=np.float32)
_GRASS_GREEN = np.array([0.30, 0.40, 0.16], dtype=np.float32)
_GRASS_STRAW = np.array([0.62, 0.58, 0.34], dtype=np.float32)


@dataclass(frozen=True)
class CameraParams:
    hfov_deg: float = 90.0
    height_m: float = 0.40  # above the ground
    pitch_down_deg: float = 15.0
    forward_m: float = 0.70  # ahead of the vehicle's reference point (VehicleParams.lidar_forward_m)
    max_range_m: float = 60.0  # ground beyond this is drawn at this distance (it is within a pixel of the horizon)
    obstacle_range_m: float = 30.0
    crown_range_m: float = 40.0
    grass_samples: int = 20
    grass_range_m: float = 25.0
    grass_extinction_per_m: float = 6.0  # 0.5 m of dense tall grass lets through 5%
    hedge_height_m: float = 2.5  # the world's boundary
    haze_m: float = 110.0
    noise_std: float = 0.010  # sensor noise at black, fraction of full scale
    noise_shot: float = 0.018  # extra noise at full scale
    exposure_drift: float = 0.06  # log-exposure random walk per frame, before auto-exposure
    auto_exposure_target: float = 0.42
    auto_exposure_rate: float = 0.35  # how much of the error one frame corrects
    white_balance_drift: float = 0.01
    cloud_rate: float = 0.05  # how fast passing clouds change the sunlight
    vignette: float = 0.28


class GroundCamera:
    def __init__(self, world: World, rng: np.random.Generator, height: int = 72, width: int = 128, params: CameraParams | None = None):
        if height < 8 or width < 8:
            raise ValueError("the camera image must be at least 8x8 pixels")
        self.world = world
        self.rng = rng
        self.p = p = params or CameraParams()
        self.height, self.width = height, width
        self._app: Appearance | None = None
        self.sensor_id = 0
        n = height * width
        self.focal_px = (width / 2.0) / math.tan(math.radians(p.hfov_deg) / 2.0)
        cx, cy = (width - 1) / 2.0, (height - 1) / 2.0
        self.cx, self.cy = cx, cy
        # Camera axes in the body frame (FRD): optical axis pitched down, image x right, y down.
        pc = math.radians(p.pitch_down_deg)
        # columns: image-right, image-down, optical axis; rows: body x (fwd), y (right), z (down)
        self._axes_body = np.array(
            [[0.0, -math.sin(pc), math.cos(pc)], [1.0, 0.0, 0.0], [0.0, math.cos(pc), math.sin(pc)]], dtype=np.float64
        )
        uu, vv = np.meshgrid((np.arange(width) - cx) / self.focal_px, (np.arange(height) - cy) / self.focal_px)
        cam = np.stack([uu.ravel(), vv.ravel(), np.ones(n)])  # camera frame (right, down, optical)
        rays = self._axes_body @ cam
        rays /= np.linalg.norm(rays, axis=0, keepdims=True)
        self._rays_body = rays.astype(np.float32)
        self._mount_body = np.array([p.forward_m, 0.0, -p.height_m])

        # Rows drawn from one mip level of the ground, chosen from the nominal footprint of a
        # pixel on the ground (level pose), and the rows close enough for the fine texture.
        dd = rays[2].reshape(height, width)
        dh = np.hypot(rays[0], rays[1]).reshape(height, width)
        with np.errstate(divide="ignore"):
            dist = np.where(dd > 1e-6, p.height_m / np.maximum(dd, 1e-6) * dh, np.inf)
        centre = dist[:, width // 2]
        foot = np.full(height, np.inf)
        with np.errstate(invalid="ignore"):
            foot[:-1] = np.abs(np.diff(centre))
        foot[~np.isfinite(foot)] = np.inf
        foot[-1] = foot[-2] if height > 1 else np.inf
        foot = np.maximum(foot, centre / self.focal_px)
        level = np.clip(np.floor(np.log2(np.maximum(foot / ground_resolution_m(world), 1e-9)) + 0.3), 0, MIP_LEVELS - 1)
        level[~np.isfinite(foot)] = MIP_LEVELS - 1
        self._bands: list[tuple[int, int, int]] = []
        r0 = 0
        for r in range(1, height + 1):
            if r == height or level[r] != level[r0]:
                self._bands.append((r0, r, int(level[r0])))
                r0 = r
        # Haze is drawn down to the first row nearer than 4 m (a few rows lower, for tilt).
        near = np.flatnonzero(centre < 4.0)
        self._haze_rows = min(height, int(near[0]) + 4) if near.size else height
        fine = np.clip((0.03 - foot) / 0.02, 0.0, 1.0)
        self._detail_rows = int(np.argmax(fine > 0)) if (fine > 0).any() else height
        self._detail_fade = (np.repeat(fine[self._detail_rows :, None], width, axis=1) * (DETAIL_AMP_SCALE / 255.0)).astype(np.float32)

        r2 = ((np.arange(width) - cx) / (width / 2)) ** 2 + (((np.arange(height) - cy) / (width / 2)) ** 2)[:, None]
        self._vignette3 = (1.0 - p.vignette * np.clip(r2 / 2.0, 0, 1) ** 1.2).astype(np.float32)[..., None]
        # Sensor noise: one bank drawn now; each frame takes a random window of it.
        self._noise_bank = rng.standard_normal(4 * n * 3 + 17).astype(np.float32)

        gs = p.grass_samples
        edges = np.geomspace(0.05, p.grass_range_m, gs + 1)
        self._grass_edges = edges.astype(np.float32)
        self._grass_mid = np.sqrt(edges[:-1] * edges[1:]).astype(np.float32)
        self._grass_len = np.diff(edges).astype(np.float32)
        self._tan_half = math.tan(math.radians(p.hfov_deg) / 2 + 0.1)
        self._centre = np.array([cx, cy])
        self._size_wh = np.array([width, height], dtype=np.float64)
        # Each column's horizontal direction (body frame, level camera) for the grass march.
        self._col_az = np.arctan2(np.arange(width) - cx, self.focal_px * math.cos(pc)).astype(np.float32)
        self._col_fwd = np.cos(self._col_az)
        self._col_lat = np.sin(self._col_az)
        # Lighting and exposure state, advanced per frame.
        self._ev = 0.0
        self._ae_gain = 1.0
        self._cloud = 0.0
        self._wb = np.ones(3, dtype=np.float32)
        self.frames = 0
        # The appearance takes a second or two to build: now, rather than as a stall in the
        # middle of a run when the first frame is due.
        _ = self.app

    @property
    def app(self) -> Appearance:
        """The world's appearance (shared with the aerial survey)."""
        if self._app is None:
            self._app = appearance_for(self.world)
            self._sun_dir = self._app.sun.direction_ned().astype(np.float32)
            self._build_primitives()
        return self._app

    # --- obstacles as primitives ----------------------------------------------------------
    def _build_primitives(self) -> None:
        """Trunks are vertical cylinders; crowns, bushes and boulders are ellipsoids."""
        app, w = self._app, self.world
        rows = []
        vis = app.sun_visibility()
        for o, look in zip(w.obstacles, app.looks):
            i, j = int((o.north_m - app.north_min_m) / app.res_m), int((o.east_m - app.east_min_m) / app.res_m)
            i, j = min(max(i, 0), vis.shape[0] - 1), min(max(j, 0), vis.shape[1] - 1)
            shade = float(vis[i, j]) / 255.0
            if o.kind == "tree":
                # kind, n, e, z centre, radius, vertical half-axis or height, r, g, b, texture, hole, phase, shade
                rows.append((0, o.north_m, o.east_m, 0.0, o.radius_m, look.crown_centre_m, *look.rgb, 0, -1.0, look.phase, shade))
                rows.append((1, o.north_m, o.east_m, look.crown_centre_m, o.crown_radius_m, look.crown_half_height_m,
                             *look.crown_rgb, 1, 0.33, look.phase, 1.0))
            elif o.kind == "bush":
                rows.append((1, o.north_m, o.east_m, 0.45 * o.height_m, o.radius_m, 0.55 * o.height_m, *look.rgb, 1, 0.1, look.phase, shade))
            else:
                rows.append((1, o.north_m, o.east_m, 0.2 * o.height_m, o.radius_m, 0.8 * o.height_m, *look.rgb, 2, -1.0, look.phase, shade))
        a = np.array(rows, dtype=np.float64).reshape(-1, 13)
        self._pk = a[:, 0].astype(np.int8)
        self._pn, self._pe, self._pz = a[:, 1], a[:, 2], a[:, 3]
        self._pr, self._ph = a[:, 4], a[:, 5]
        self._prgb = a[:, 6:9].astype(np.float32)
        self._ptex = a[:, 9].astype(np.int8)
        self._phole = a[:, 10].astype(np.float32)
        self._pphase = a[:, 11].astype(np.float32)
        self._pshade = a[:, 12].astype(np.float32)
        crown = (self._pk == 1) & (self._ptex == 1) & (self._phole > 0.3)
        self._prange = np.where(crown, self.p.crown_range_m, self.p.obstacle_range_m)
        # Vertical extent, and the corners of the bounding box (north, east, NED down from the
        # ground; the camera's position and height are added per frame).
        zlo = np.where(self._pk == 0, 0.0, np.maximum(self._pz - self._ph, 0.0))
        zhi = np.where(self._pk == 0, self._ph, self._pz + self._ph)
        bits = np.array([[(c >> 2) & 1, (c >> 1) & 1, c & 1] for c in range(8)], dtype=np.float64)
        r = self._pr[:, None]
        self._corner_off = np.stack(
            [(2 * bits[None, :, 0] - 1) * r, (2 * bits[None, :, 1] - 1) * r,
             -(zlo[:, None] + bits[None, :, 2] * (zhi - zlo)[:, None])], axis=-1)
        f32 = np.float32
        self._f_n, self._f_e, self._f_z = self._pn.astype(f32), self._pe.astype(f32), self._pz.astype(f32)
        self._f_r, self._f_zhi = self._pr.astype(f32), zhi.astype(f32)
        self._sz = np.where(self._pk == 1, self._pr / np.maximum(self._ph, 1e-6), 0.0).astype(f32)
        # Texture atlas: 0 bark, 1 leaves, 2 far leaves (blurred: far crowns must not sparkle), 3 stone.
        lf = cv2.GaussianBlur(np.tile(app.leaf, (3, 3)), (0, 0), 1.6)[256:512, 256:512]
        atlas = np.zeros((4, 256, 256), dtype=f32)
        atlas[0] = np.tile(app.bark, (4, 1))
        atlas[1] = app.leaf
        atlas[2] = np.clip(0.5 + 1.3 * (lf - lf.mean()), 0, 1)
        atlas[3] = np.tile(app.stone, (2, 2))
        self._atlas = atlas
        self._ptex = np.where(self._ptex == 2, 3, self._ptex).astype(np.int64)
        # Around-the-surface texture scale per primitive, up-the-surface scale and contrast per texture.
        circ = np.where(self._ptex == 0, 256 * np.maximum(self._pr / 0.2, 1.0), np.where(self._ptex == 1, self._pr * 48, self._pr * 90))
        self._tex_u = circ.astype(f32)
        self._tex_v = np.array([14.0, 22.0, 22.0, 70.0], dtype=f32)
        self._tex_a = np.array([0.5, 0.55, 0.55, 0.7], dtype=f32)
        self._tex_b = np.array([0.8, 0.7, 0.7, 0.6], dtype=f32)
        # Grass blades: thin vertical streaks (noise blurred far more along than across).
        rng_b = np.random.default_rng([int(w.spec.get("layout_seed", 0)), 0xB1ADE])
        big = np.pad(rng_b.standard_normal((256, 256)).astype(f32), 32, mode="wrap")
        blades = cv2.GaussianBlur(big, (0, 0), sigmaX=0.8, sigmaY=10.0)[32:-32, 32:-32]
        self._blades = np.clip(0.5 + 0.5 * blades / (blades.std() + 1e-9) * 0.5, 0, 1).astype(f32)

    # --- the frame ----------------------------------------------------------------------
    def capture(self, seq: int, time_us: int, north_m: float, east_m: float, yaw_rad: float, roll_rad: float = 0.0, pitch_rad: float = 0.0) -> CameraFrame:
        img = self.render(north_m, east_m, yaw_rad, roll_rad, pitch_rad)
        return CameraFrame(self.sensor_id, seq, time_us, img, FLAG_SYNTHETIC)

    def render(self, north_m: float, east_m: float, yaw_rad: float, roll_rad: float = 0.0, pitch_rad: float = 0.0,
               classes: bool = False, vary: bool = True):
        """The RGB image (HxWx3 uint8) seen from a vehicle pose (reference point, yaw, body roll
        and pitch). With `classes`, also the true terrain class of every pixel that shows the
        ground (NOT_GROUND elsewhere). `vary` advances the exposure and lighting processes;
        without it the frame is the noiseless nominal view."""
        p, app = self.p, self.app
        H, W = self.height, self.width
        N = H * W
        if vary:
            self._advance_lighting()
        cloud = float(np.clip(0.8 + self._cloud, 0.25, 1.12)) if vary else 0.8
        sun_k = app.sun.direct * cloud
        ambient = app.sun.ambient

        R = _rotation(roll_rad, pitch_rad, yaw_rad)
        d = R.astype(np.float32) @ self._rays_body
        dn, de, dd = d[0], d[1], d[2]
        cam = np.array([north_m, east_m, 0.0]) + R @ self._mount_body
        pn, pe, hc = float(cam[0]), float(cam[1]), max(float(-cam[2]), 0.05)

        # Ground: where each ray meets it (rays above the horizon: far away, drawn over later).
        down = dd > 1e-4
        t = hc / np.maximum(dd, 1e-4)
        dh = np.sqrt(np.maximum(1.0 - dd * dd, 1e-6))
        tmax = p.max_range_m / dh
        far = t >= tmax
        np.minimum(t, tmax, out=t)
        gn = t * dn
        gn += pn
        ge = t * de
        ge += pe
        inv = 1.0 / app.res_m
        mx = (ge * inv).reshape(H, W)
        mx += -app.east_min_m * inv - 0.5
        my = (gn * inv).reshape(H, W)
        my += -app.north_min_m * inv - 0.5
        ground = np.empty((H, W, 4), dtype=np.uint8)
        for r0, r1, lev in self._bands:
            s = 1.0 / (1 << lev)  # cv2.pyrDown: level pixel k is centred on level-0 pixel 2k
            ground[r0:r1] = cv2.remap(app.ground[lev], mx[r0:r1] * s, my[r0:r1] * s, cv2.INTER_LINEAR,
                                      borderMode=cv2.BORDER_REPLICATE)
        g = ground.reshape(N, 4)
        light = g[:, 3] * np.float32(sun_k / 255.0 / 255.0)
        light += np.float32(ambient / 255.0)
        col = np.empty((N, 3), dtype=np.float32)
        np.multiply(g[:, :3], light[:, None], out=col)
        r0 = self._detail_rows
        if r0 < H:
            # Fine texture near the camera, its contrast set by the class (trail, tufts, stones).
            amp = cv2.remap(app.detail_amp, mx[r0:], my[r0:], cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
            k = 1.0 / DETAIL_RES_M
            m = DETAIL_TILE_PX - 1  # the tile's side is a power of two: wrap with a mask
            tex = app.detail[(gn[r0 * W :] * k).astype(np.int64) & m, (ge[r0 * W :] * k).astype(np.int64) & m].reshape(H - r0, W)
            f = tex * amp * self._detail_fade
            f += 1.0
            col[r0 * W :] *= np.maximum(f, 0.2).reshape(-1, 1)
        zbuf = np.where(down, t, np.float32(np.inf))

        # Obstacles, the boundary hedge, haze, the sky.
        hit_obst = self._draw_obstacles(col, zbuf, dn, de, dd, pn, pe, hc, yaw_rad, R, ambient, sun_k)
        self._draw_hedge(col, zbuf, dn, de, dd, pn, pe, hc, ambient, sun_k)
        rh = self._haze_rows * W  # below these rows the ground is too near for haze to show
        fog = np.exp(zbuf[:rh] * np.float32(-1.0 / p.haze_m))
        hz = col[:rh]
        hz -= _HAZE
        hz *= fog[:, None]
        hz += _HAZE
        up_rows = (~down).reshape(H, W).any(axis=1)
        if up_rows.any():
            r1 = (H - int(np.argmax(up_rows[::-1]))) * W
            sky = ~np.isfinite(zbuf[:r1])
            a = np.clip(dd[:r1] * -2.2, 0.0, 1.0)[:, None]
            sky_rgb = _SKY_HORIZON + (_SKY_ZENITH - _SKY_HORIZON) * a
            sky_rgb *= 0.9 + 0.2 * cloud
            np.copyto(col[:r1], sky_rgb, where=sky[:, None])

        # Tall grass in front of whatever each pixel shows.
        alpha = self._draw_grass(col, zbuf, dd, dh, pn, pe, hc, yaw_rad, ambient, sun_k)

        # The camera: exposure, white balance, vignetting, noise.
        img = col.reshape(H, W, 3)
        if vary:
            gain = self._ae_gain * math.exp(self._ev)
            img *= self._vignette3
            img *= self._wb * np.float32(gain * 255.0)
            lum = sum(cv2.mean(img)[:3]) / (3 * 255.0)
            err = p.auto_exposure_target / max(lum, 1e-3)
            self._ae_gain = float(np.clip(self._ae_gain * err ** p.auto_exposure_rate, 0.4, 3.0))
            o = int(self.rng.integers(0, self._noise_bank.size - N * 3))
            noise = self._noise_bank[o : o + N * 3].reshape(H, W, 3)
            sig = np.clip(img, 0.0, 255.0) * np.float32(p.noise_shot)
            sig += np.float32(p.noise_std * 255.0)
            sig *= noise
            img += sig
        else:
            img *= self._vignette3
            img *= np.float32(255.0)
        np.maximum(img, 0.0, out=img)
        out = cv2.convertScaleAbs(img)  # rounds and saturates at 255
        self.frames += 1
        if not classes:
            return out
        cls = self._classes(gn, ge, down & ~far & ~hit_obst & (zbuf == t) & (alpha < 0.5))
        return out, cls

    def _classes(self, gn: np.ndarray, ge: np.ndarray, visible: np.ndarray) -> np.ndarray:
        w = self.world
        cx = ((ge - w.east_min_m) / w.resolution_m - 0.5).reshape(self.height, self.width)
        cy = ((gn - w.north_min_m) / w.resolution_m - 0.5).reshape(self.height, self.width)
        cls = cv2.remap(w.terrain, cx, cy, cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT, borderValue=OBSTACLE)
        cls = cls.ravel().copy()
        cls[~visible] = NOT_GROUND
        return cls.reshape(self.height, self.width)

    def _advance_lighting(self) -> None:
        p, rng = self.p, self.rng
        z = rng.standard_normal(5)
        self._ev = 0.93 * self._ev + p.exposure_drift * float(z[0])
        self._cloud = (1 - p.cloud_rate) * self._cloud + 0.35 * math.sqrt(p.cloud_rate) * float(z[1])
        self._wb = np.clip(0.96 * self._wb + 0.04 + p.white_balance_drift * z[2:5], 0.9, 1.1).astype(np.float32)

    # --- obstacles ----------------------------------------------------------------------
    def _draw_obstacles(self, col, zbuf, dn, de, dd, pn, pe, hc, yaw, R, ambient, sun_k) -> np.ndarray:
        """Intersect the rays inside the screen boxes of the nearby primitives (one batch for
        all of them) and keep the nearest hit per pixel. Returns the mask of obstacle pixels."""
        H, W = self.height, self.width
        hit_any = np.zeros(H * W, dtype=bool)
        if self._pn.size == 0:
            return hit_any
        rn, re = self._pn - pn, self._pe - pe
        cy, sy = math.cos(yaw), math.sin(yaw)
        fwd = rn * cy + re * sy
        lat = re * cy - rn * sy
        dist = np.hypot(rn, re)
        # In range, and not wholly behind the camera or outside the field of view.
        sel = np.flatnonzero((dist < self._prange) & (fwd + self._pr > 0.0) & (np.abs(lat) - self._pr < (fwd + self._pr) * self._tan_half))
        if sel.size == 0:
            return hit_any
        # Screen boxes from the 8 corners of each primitive's bounding box, clipped to the part
        # in front of the camera (a crown overhead covers the top rows, not the whole image).
        corners = self._corner_off[sel]
        corners[..., 0] += rn[sel, None]
        corners[..., 1] += re[sel, None]
        corners[..., 2] += hc
        cam = corners @ (R @ self._axes_body)  # (P, 8, 3): right, down, optical
        near = 0.05
        za, zb = cam[:, _EDGES[:, 0], 2], cam[:, _EDGES[:, 1], 2]
        cross = (za - near) * (zb - near) < 0
        if cross.any():
            f = np.where(cross, (near - za) / np.where(cross, zb - za, 1.0), 0.0)
            pts = cam[:, _EDGES[:, 0]] + f[..., None] * (cam[:, _EDGES[:, 1]] - cam[:, _EDGES[:, 0]])
            pts[..., 2] = np.where(cross, near, -1.0)
            cam = np.concatenate([cam, pts], axis=1)
        z = cam[..., 2]
        front = z >= near - 1e-9
        zs = self.focal_px / np.maximum(z, near)
        uv = cam[..., :2] * zs[..., None]
        uv += self._centre
        lo = np.floor(np.min(uv, axis=1, initial=1e9, where=front[..., None]))
        hi = np.ceil(np.max(uv, axis=1, initial=-1e9, where=front[..., None])) + 1
        np.clip(lo, 0, self._size_wh, out=lo)
        np.clip(hi, 0, self._size_wh, out=hi)
        u0, v0 = lo[:, 0].astype(np.int64), lo[:, 1].astype(np.int64)
        u1, v1 = hi[:, 0].astype(np.int64), hi[:, 1].astype(np.int64)
        bw = u1 - u0
        sizes = np.maximum(bw, 0) * np.maximum(v1 - v0, 0)
        total = int(sizes.sum())
        if total == 0:
            return hit_any
        pid = np.repeat(np.arange(sel.size), sizes)
        local = np.arange(total) - np.repeat(np.cumsum(sizes) - sizes, sizes)
        bwp = bw[pid]
        lv = local // bwp
        pix = (v0[pid] + lv) * W + u0[pid] + (local - lv * bwp)
        gi = sel[pid]
        Dn, De, Dd = dn[pix], de[pix], dd[pix]
        # Ray against a vertical cylinder (sz = 0) or an ellipsoid (sz: horizontal / vertical axis).
        ox, oy = np.float32(pn) - self._f_n[gi], np.float32(pe) - self._f_e[gi]
        sz = self._sz[gi]
        oz = (np.float32(hc) - self._f_z[gi]) * sz
        dz = Dd * -sz
        rr = self._f_r[gi]
        a = Dn * Dn + De * De + dz * dz
        b = ox * Dn + oy * De + oz * dz
        c = ox * ox + oy * oy + oz * oz - rr * rr
        disc = b * b - a * c
        tt = (-b - np.sqrt(np.maximum(disc, 0.0))) / a
        zh = np.float32(hc) - tt * Dd
        ok = (disc > 0) & (tt > 0.02) & (zh >= 0.0) & (zh <= self._f_zhi[gi]) & (tt < zbuf[pix])
        idx = np.flatnonzero(ok)
        if idx.size == 0:
            return hit_any
        pix, gi, tt, zh, sz = pix[idx], gi[idx], tt[idx], zh[idx], sz[idx]
        hx, hy = ox[idx] + tt * Dn[idx], oy[idx] + tt * De[idx]
        hu = (zh - self._f_z[gi]) * (sz * sz)  # ellipsoid gradient, vertical (0 on cylinders)
        inv = 1.0 / np.sqrt(hx * hx + hy * hy + hu * hu + 1e-12)
        nx, ny, nu = hx * inv, hy * inv, hu * inv
        # Texture from an atlas (bark, leaves, far leaves, stone): u around, v up the surface.
        tex = self._ptex[gi]
        tex = np.where((tex == 1) & (tt > 7.0), 2, tex)
        around = np.arctan2(ny, nx) * np.float32(1 / (2 * math.pi)) + self._pphase[gi]
        ui = (around * self._tex_u[gi]).astype(np.int64) & 255
        vi = ((zh + self._pphase[gi] * 7.0) * self._tex_v[tex]).astype(np.int64) & 255
        tv = self._atlas[tex, vi, ui]
        keep = tv >= self._phole[gi] * np.clip(1.8 - tt * np.float32(1.0 / 20.0), 0.0, 1.0)  # gaps close with distance
        if not keep.all():
            k = np.flatnonzero(keep)
            pix, gi, tt, nx, ny, nu, tv, tex = pix[k], gi[k], tt[k], nx[k], ny[k], nu[k], tv[k], tex[k]
        sd = self._sun_dir
        lam = np.maximum(nx * sd[0] + ny * sd[1] - nu * sd[2], 0.0)
        light = (0.8 * ambient + 0.2 * ambient * nu + sun_k * lam * self._pshade[gi]) * (self._tex_a[tex] + self._tex_b[tex] * tv)
        rgb = self._prgb[gi] * light[:, None]
        order = np.argsort(-tt)  # nearest written last
        pix = pix[order]
        zbuf[pix] = tt[order]
        col[pix] = rgb[order]
        hit_any[pix] = True
        return hit_any

    def _draw_hedge(self, col, zbuf, dn, de, dd, pn, pe, hc, ambient, sun_k) -> None:
        w, p = self.world, self.p
        near_edge = min(pn - w.north_min_m, w.north_max_m - pn, pe - w.east_min_m, w.east_max_m - pe)
        if near_edge > p.max_range_m:
            return
        # Only rays within the hedge's elevation band can meet it.
        bound = max(hc, p.hedge_height_m - hc) / max(near_edge, 0.1)
        idx = np.flatnonzero(np.abs(dd) < bound) if bound < 1.0 else np.arange(dd.size)
        if idx.size == 0:
            return
        rn_, re_, rd_ = dn[idx], de[idx], dd[idx]
        # Distance along each ray to the north/south and to the east/west boundary it heads for.
        tn = np.divide(np.where(rn_ > 0, np.float32(w.north_max_m - pn), np.float32(w.north_min_m - pn)), rn_,
                       out=np.full(rn_.shape, np.inf, dtype=np.float32), where=np.abs(rn_) > 1e-6)
        te = np.divide(np.where(re_ > 0, np.float32(w.east_max_m - pe), np.float32(w.east_min_m - pe)), re_,
                       out=np.full(re_.shape, np.inf, dtype=np.float32), where=np.abs(re_) > 1e-6)
        tw = np.minimum(tn, te)
        zw = hc - tw * rd_
        m = (zw >= 0) & (zw <= p.hedge_height_m) & (tw < zbuf[idx])
        if not m.any():
            return
        sel = idx[m]
        t = tw[m]
        along = np.where(tn[m] < te[m], pe + t * re_[m], pn + t * rn_[m])
        ui = (along * 9.0).astype(np.int64) % 256
        vi = (zw[m] * 9.0).astype(np.int64) % 256
        tv = self.app.leaf[vi, ui]
        col[sel] = _HEDGE * ((ambient + 0.5 * sun_k) * (0.55 + 0.7 * tv))[:, None]
        zbuf[sel] = t

    # --- tall grass -----------------------------------------------------------------------
    def _draw_grass(self, col, zbuf, dd, dh, pn, pe, hc, yaw, ambient, sun_k) -> np.ndarray:
        """Blend tall grass over the image; returns its opacity per pixel. Each column is marched
        once along its horizontal direction; a pixel's opacity is the grass met along the part
        of that march its ray spends below the grass top, up to what the pixel shows."""
        p, app, w = self.p, self.app, self.world
        H, W = self.height, self.width
        alpha = np.zeros(H * W, dtype=np.float32)
        cy, sy = math.cos(yaw), math.sin(yaw)
        cn = self._col_fwd * cy - self._col_lat * sy
        ce = self._col_fwd * sy + self._col_lat * cy
        s = self._grass_mid
        inv = 1.0 / w.resolution_m
        gx = (pe - w.east_min_m) * inv - 0.5 + (s[:, None] * inv) * ce[None, :]
        gy = (pn - w.north_min_m) * inv - 0.5 + (s[:, None] * inv) * cn[None, :]
        samp = cv2.remap(app.grass, gx.astype(np.float32), gy.astype(np.float32), cv2.INTER_NEAREST,
                         borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        dens_all = samp[..., 0]
        colmax = dens_all.max(axis=0)
        cols = np.flatnonzero(colmax > 5)
        if cols.size == 0:
            return alpha
        dens = dens_all[:, cols].astype(np.float32) * np.float32(1.0 / 255.0)  # (K, C)
        hgt = samp[:, cols, 1].astype(np.float32) * np.float32(GRASS_HEIGHT_SCALE_M / 255.0)
        K, C = dens.shape
        present = dens > 0.3
        kfirst = np.where(present.any(axis=0), np.argmax(present, axis=0), K - 1)
        ar = np.arange(C)
        h_first = np.maximum(hgt[kfirst, ar], 0.5)
        s_first = s[kfirst]
        some = dens > 0.01
        s_any = np.where(some.any(axis=0), self._grass_edges[np.argmax(some, axis=0)], np.inf)
        cum = np.zeros((K + 1, C), dtype=np.float32)
        np.cumsum(dens * self._grass_len[:, None], axis=0, out=cum[1:])
        pix = (np.arange(H)[:, None] * W + cols[None, :]).ravel()
        ci = np.tile(ar, H)
        zb, ddp, dhp = zbuf[pix], dd[pix], dh[pix]
        # Horizontal length of each pixel's path below the grass top.
        L = np.minimum(zb * dhp, p.grass_range_m * 0.999)
        tan_up = -ddp / dhp
        hf = h_first[ci]
        upward = tan_up > 1e-6
        L = np.where(upward, np.minimum(L, np.maximum(hf - hc, 0.0) / np.where(upward, tan_up, 1.0)), L)
        # Only paths that reach some grass need the rest.
        reach = np.flatnonzero(L > s_any[ci])
        if reach.size == 0:
            return alpha
        pix, ci, L, tan_up = pix[reach], ci[reach], L[reach], tan_up[reach]
        edges = self._grass_edges
        k = np.clip(np.searchsorted(edges, L, side="right") - 1, 0, K - 1)
        opt = cum[k, ci] + dens[k, ci] * np.maximum(L - edges[k], 0.0)
        a = 1.0 - np.exp(-p.grass_extinction_per_m * opt)
        m = a > 0.01
        if not m.any():
            return alpha
        pm, cm, am = pix[m], ci[m], a[m]
        alpha[pm] = am
        # Blades: vertical streaks fixed to the world, lighter at the tips, darker below.
        sf = np.maximum(s_first[cm], 0.25)
        az = yaw + self._col_az[cols[cm]]
        zf = hc + s_first[cm] * tan_up[m]
        ui = (az * sf * 400.0 + 4096.0).astype(np.int64) & 255
        vi = (np.clip(zf, 0, 2) * 60.0).astype(np.int64) & 255
        blade = self._blades[vi, ui]
        tint = app.leaf[(ui // 9 + 100) & 255, (vi // 7 + 31) & 255]
        base = _GRASS_GREEN + (_GRASS_STRAW - _GRASS_GREEN) * tint[:, None]
        hgt_frac = np.clip(zf / h_first[cm], 0.0, 1.0)
        lit = (ambient + 0.8 * sun_k) * (0.35 + 0.75 * blade) * (0.45 + 0.6 * hgt_frac)
        am = am[:, None]
        col[pm] = col[pm] * (1 - am) + base * (lit[:, None] * am)
        return alpha


# The 12 edges of a box whose 8 corners are numbered by bits (north, east, height).
_EDGES = np.array([(a, a | b) for a in range(8) for b in (1, 2, 4) if not a & b], dtype=np.int64)


def _rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Body (FRD) to NED, ZYX Euler angles."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )
