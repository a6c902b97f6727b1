"""`offroad align`: georeference an aerial mosaic from landmarks surveyed with RTK GPS.

    offroad align --image SURVEY.png --landmarks LANDMARKS.csv --out MAP_DIR [--home LAT,LON]

Fits a similarity (shift, rotation, one scale) from image pixels to local NED metres around a
home point by least squares over 4 or more landmarks, checks every residual, and writes the
aerial map that `onboard` reads (docs/aerial-map.md): the image, georef.json and a world
file. With 5 or more landmarks one bad landmark (a panel moved, a typo) is found by leaving
each out in turn, flagged and left out of the fit. The fit is refused, with the reason, when
there are fewer than 4 landmarks, when they are (nearly) collinear, or when the residuals stay
above --max-residual.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import shutil
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from protocol.argtypes import non_negative_float, non_negative_int
from protocol.geo import Home

MAP_IMAGE = "aerial.png"
GEOREF_JSON = "georef.json"
WORLD_FILE = "aerial.pgw"
PRJ_FILE = "aerial.prj"
FORMAT = "offroad.aerial-map"
VERSION = 1
MIN_LANDMARKS = 4


class AlignError(ValueError):
    """Input that cannot give a trustworthy georeference; the message says why."""


@dataclass(frozen=True)
class LandmarkObs:
    name: str
    pixel_x: float
    pixel_y: float
    lat_deg: float
    lon_deg: float


@dataclass
class Fit:
    matrix: np.ndarray  # 2x3 pixel -> NED
    residual_m: np.ndarray  # per landmark (all of them, used or not)
    used: np.ndarray  # bool per landmark
    rejected: list[str] = field(default_factory=list)

    @property
    def rms_m(self) -> float:
        r = self.residual_m[self.used]
        return float(math.sqrt(np.mean(r * r)))

    @property
    def max_residual_m(self) -> float:
        return float(self.residual_m[self.used].max())


# ------------------------------------------------------------------------------------------
# Reading
# ------------------------------------------------------------------------------------------
def read_landmarks(path: str | Path) -> list[LandmarkObs]:
    p = Path(path)
    if not p.is_file():
        raise AlignError(f"landmark table {p} does not exist")
    try:
        text = p.read_text()
    except (OSError, UnicodeDecodeError) as e:
        raise AlignError(f"cannot read landmark table {p}: {e}") from e
    rows = list(csv.reader(text.splitlines()))
    rows = [r for r in rows if r and any(c.strip() for c in r)]
    if not rows:
        raise AlignError(f"landmark table {p} is empty: it needs a header name,pixel_x,pixel_y,lat_deg,lon_deg and {MIN_LANDMARKS} or more rows")
    header = [c.strip().lower() for c in rows[0]]
    need = ["name", "pixel_x", "pixel_y", "lat_deg", "lon_deg"]
    missing = [c for c in need if c not in header]
    if missing:
        raise AlignError(f"landmark table {p} lacks column(s) {', '.join(missing)} (header: {','.join(rows[0])})")
    idx = [header.index(c) for c in need]
    out: list[LandmarkObs] = []
    for line, r in enumerate(rows[1:], start=2):
        try:
            name = r[idx[0]].strip()
            x, y, lat, lon = (float(r[i]) for i in idx[1:])
        except (IndexError, ValueError) as e:
            raise AlignError(f"{p}:{line}: cannot read a landmark from {','.join(r)!r}") from e
        if not all(math.isfinite(v) for v in (x, y, lat, lon)):
            raise AlignError(f"{p}:{line}: landmark {name!r} has a non-finite value")
        if not (-90 <= lat <= 90 and -180 <= lon <= 180):
            raise AlignError(f"{p}:{line}: landmark {name!r} has latitude/longitude out of range ({lat}, {lon})")
        if not name:
            raise AlignError(f"{p}:{line}: landmark without a name")
        out.append(LandmarkObs(name, x, y, lat, lon))
    names = [o.name for o in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise AlignError(f"landmark table {p} names {', '.join(dup)} more than once")
    return out


def parse_home(text: str) -> Home:
    try:
        lat, lon = (float(v) for v in text.split(","))
    except ValueError as e:
        raise AlignError(f"--home wants LAT,LON in degrees, got {text!r}") from e
    if not (-90 <= lat <= 90 and -180 <= lon <= 180):
        raise AlignError(f"--home {text!r} is out of range")
    return Home(lat, lon)


# ------------------------------------------------------------------------------------------
# Fitting
# ------------------------------------------------------------------------------------------
def fit_similarity(px: np.ndarray, ned: np.ndarray) -> np.ndarray:
    """Least-squares similarity [north, east] = [[a, -b, tn], [b, a, te]] @ [x, y, 1]."""
    x, y = px[:, 0], px[:, 1]
    mx, my = x.mean(), y.mean()  # centred for conditioning
    xc, yc = x - mx, y - my
    n = len(px)
    A = np.zeros((2 * n, 4))
    A[0::2] = np.stack([xc, -yc, np.ones(n), np.zeros(n)], axis=1)
    A[1::2] = np.stack([yc, xc, np.zeros(n), np.ones(n)], axis=1)
    rhs = np.empty(2 * n)
    rhs[0::2], rhs[1::2] = ned[:, 0], ned[:, 1]
    (a, b, tn, te), *_ = np.linalg.lstsq(A, rhs, rcond=None)
    return np.array([[a, -b, tn - a * mx + b * my], [b, a, te - b * mx - a * my]])


def apply(m: np.ndarray, px: np.ndarray) -> np.ndarray:
    return px @ m[:, :2].T + m[:, 2]


def invert(m: np.ndarray) -> np.ndarray:
    a = np.linalg.inv(m[:, :2])
    return np.hstack([a, -(a @ m[:, 2:])])


def check_spread(px: np.ndarray, names: list[str], min_ratio: float) -> None:
    """Refuse landmarks on (nearly) one line: the fit could not be checked across it."""
    c = px - px.mean(axis=0)
    sv = np.linalg.svd(c, compute_uv=False)
    if sv[0] <= 1e-9:
        raise AlignError(f"landmarks {', '.join(names)} are all at one pixel")
    if sv[1] / sv[0] < min_ratio:
        raise AlignError(
            f"landmarks {', '.join(names)} are (nearly) collinear: their spread across the line is "
            f"{sv[1] / sv[0]:.3f} of their spread along it (needs {min_ratio}); survey landmarks around the area"
        )


def robust_fit(px: np.ndarray, ned: np.ndarray, names: list[str], max_residual_m: float, max_reject: int = 1,
               min_spread: float = 0.1) -> Fit:
    n = len(px)
    if n < MIN_LANDMARKS:
        raise AlignError(f"{n} landmark(s) given; the alignment needs {MIN_LANDMARKS} or more (it fits 4 parameters and checks them)")
    check_spread(px, names, min_spread)
    used = np.ones(n, dtype=bool)
    rejected: list[str] = []
    while True:
        m = fit_similarity(px[used], ned[used])
        res = np.linalg.norm(apply(m, px) - ned, axis=1)
        if res[used].max() <= max_residual_m:
            return Fit(m, res, used.copy(), rejected)
        # One landmark may be bad: leave each out in turn; the one whose removal leaves the
        # others consistent, and that the others' fit does not explain, is rejected.
        if len(rejected) >= max_reject or used.sum() - 1 < MIN_LANDMARKS:
            break
        best = None
        for i in np.flatnonzero(used):
            keep = used.copy()
            keep[i] = False
            try:
                check_spread(px[keep], [names[k] for k in np.flatnonzero(keep)], min_spread)
            except AlignError:
                continue
            mi = fit_similarity(px[keep], ned[keep])
            ri = np.linalg.norm(apply(mi, px) - ned, axis=1)
            score = ri[keep].max()
            if best is None or score < best[0]:
                best = (score, i, ri[i])
        if best is None or best[0] > max_residual_m or best[2] <= max_residual_m:
            break
        used[best[1]] = False
        rejected.append(names[best[1]])
    m = fit_similarity(px[used], ned[used])
    res = np.linalg.norm(apply(m, px) - ned, axis=1)
    table = ", ".join(f"{nm} {r:.3f} m" for nm, r in zip(names, res))
    hint = "" if n >= MIN_LANDMARKS + 1 else f" (with {MIN_LANDMARKS + 1} or more landmarks one bad landmark can be found and left out)"
    raise AlignError(f"residuals exceed {max_residual_m} m: {table}{hint}")


def align(obs: list[LandmarkObs], home: Home, max_residual_m: float = 0.1, max_reject: int = 1, min_spread: float = 0.1) -> tuple[Fit, np.ndarray]:
    """The fit, and the landmarks' NED positions around `home`."""
    if not obs:
        raise AlignError(f"no landmarks given; the alignment needs {MIN_LANDMARKS} or more")
    px = np.array([[o.pixel_x, o.pixel_y] for o in obs], dtype=np.float64)
    ned = np.array([home.lla_to_ned(o.lat_deg, o.lon_deg)[:2] for o in obs], dtype=np.float64)
    fit = robust_fit(px, ned, [o.name for o in obs], max_residual_m, max_reject, min_spread)
    return fit, ned


# ------------------------------------------------------------------------------------------
# Writing the map
# ------------------------------------------------------------------------------------------
def proj4(home: Home) -> str:
    return f"+proj=aeqd +lat_0={home.lat_deg:.9f} +lon_0={home.lon_deg:.9f} +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs"


def wkt(home: Home) -> str:
    return (
        'PROJCS["offroad local tangent plane",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],'
        'PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],PROJECTION["Azimuthal_Equidistant"],'
        f'PARAMETER["latitude_of_center",{home.lat_deg:.9f}],PARAMETER["longitude_of_center",{home.lon_deg:.9f}],'
        'PARAMETER["false_easting",0],PARAMETER["false_northing",0],UNIT["metre",1],AXIS["Easting",EAST],AXIS["Northing",NORTH]]'
    )


def write_map(out_dir: str | Path, image_path: str | Path, size: tuple[int, int], obs: list[LandmarkObs], ned: np.ndarray,
              fit: Fit, home: Home, max_residual_m: float) -> dict:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    src = Path(image_path)
    dst = out / MAP_IMAGE
    if src.suffix.lower() == ".png":
        if src.resolve() != dst.resolve():
            shutil.copyfile(src, dst)
    else:
        import cv2

        img = cv2.imread(str(src), cv2.IMREAD_UNCHANGED)
        if img is None or not cv2.imwrite(str(dst), img):
            raise AlignError(f"cannot convert {src} to PNG")
    m = fit.matrix
    a, b = m[0, 0], m[1, 0]
    width, height = size
    georef = {
        "format": FORMAT,
        "version": VERSION,
        "image": MAP_IMAGE,
        "image_width_px": width,
        "image_height_px": height,
        "home": {"lat_deg": home.lat_deg, "lon_deg": home.lon_deg},
        "frame": "local NED metres around home (protocol/geo.py); pixel x right, y down, pixel centres at integers",
        "pixel_to_ned": m.tolist(),
        "ned_to_pixel": invert(m).tolist(),
        "resolution_m_per_px": float(math.hypot(a, b)),
        "rotation_deg": float(math.degrees(math.atan2(-a, b))),
        "rms_m": fit.rms_m,
        "max_residual_m": fit.max_residual_m,
        "max_residual_allowed_m": max_residual_m,
        "landmarks": [
            {"name": o.name, "pixel_x": o.pixel_x, "pixel_y": o.pixel_y, "lat_deg": o.lat_deg, "lon_deg": o.lon_deg,
             "north_m": float(ned[i, 0]), "east_m": float(ned[i, 1]), "residual_m": float(fit.residual_m[i]),
             "used": bool(fit.used[i])}
            for i, o in enumerate(obs)
        ],
        "rejected": list(fit.rejected),
        "world_file": WORLD_FILE,
        "crs_proj4": proj4(home),
    }
    (out / GEOREF_JSON).write_text(json.dumps(georef, indent=2) + "\n")
    # World file: X = east, Y = north (metres from home); lines A, D, B, E, C, F of
    # X = A x + B y + C, Y = D x + E y + F, for the centre of pixel (x, y).
    A, B, C = m[1, 0], m[1, 1], m[1, 2]
    D, E, F = m[0, 0], m[0, 1], m[0, 2]
    (out / WORLD_FILE).write_text("".join(f"{v:.10f}\n" for v in (A, D, B, E, C, F)))
    (out / PRJ_FILE).write_text(wkt(home) + "\n")
    return georef


def image_size(path: str | Path) -> tuple[int, int]:
    import cv2

    p = Path(path)
    if not p.is_file():
        raise AlignError(f"image {p} does not exist")
    img = cv2.imread(str(p), cv2.IMREAD_UNCHANGED)
    if img is None or img.ndim < 2 or img.size == 0:
        raise AlignError(f"image {p} cannot be read (corrupt, or not an image)")
    return img.shape[1], img.shape[0]


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="offroad align", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--image", required=True, help="the aerial mosaic (SURVEY.png)")
    ap.add_argument("--landmarks", required=True, help="CSV: name,pixel_x,pixel_y,lat_deg,lon_deg")
    ap.add_argument("--out", required=True, metavar="MAP_DIR", help="where to write the aerial map")
    ap.add_argument("--home", metavar="LAT,LON", help="origin of the local frame [the first landmark]; use the vehicle's home")
    ap.add_argument("--max-residual", type=float, default=0.1, metavar="M", help="largest landmark residual accepted [0.1 m]")
    ap.add_argument("--max-reject", type=non_negative_int, default=1, metavar="N", help="bad landmarks that may be left out (needs 5+) [1]")
    ap.add_argument("--min-spread", type=non_negative_float, default=0.1, metavar="R",
                    help="least ratio of the landmarks' spread across to along their main line [0.1]")
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.max_residual <= 0:
            raise AlignError("--max-residual must be positive")
        obs = read_landmarks(args.landmarks)
        size = image_size(args.image)
        outside = [o.name for o in obs if not (-0.5 <= o.pixel_x <= size[0] - 0.5 and -0.5 <= o.pixel_y <= size[1] - 0.5)]
        if outside:
            raise AlignError(f"landmark(s) {', '.join(outside)} lie outside the {size[0]}x{size[1]} image")
        home = parse_home(args.home) if args.home else (Home(obs[0].lat_deg, obs[0].lon_deg) if obs else None)
        if home is None:
            raise AlignError("no landmarks given; the alignment needs 4 or more")
        fit, ned = align(obs, home, args.max_residual, args.max_reject, args.min_spread)
        georef = write_map(args.out, args.image, size, obs, ned, fit, home, args.max_residual)
    except AlignError as e:
        print(f"offroad align: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"offroad align: {e}", file=sys.stderr)
        return 2
    for lm in georef["landmarks"]:
        flag = "" if lm["used"] else "  REJECTED (left out of the fit)"
        print(f"  {lm['name']:<8} residual {lm['residual_m']:.3f} m{flag}")
    print(
        f"offroad align: {georef['resolution_m_per_px']:.4f} m/px, rotation {georef['rotation_deg']:.2f} deg, "
        f"RMS {georef['rms_m']:.3f} m, max {georef['max_residual_m']:.3f} m over {sum(lm['used'] for lm in georef['landmarks'])} landmarks"
        + (f"; rejected {', '.join(georef['rejected'])}" if georef["rejected"] else "")
        + f"; wrote {Path(args.out) / GEOREF_JSON}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
