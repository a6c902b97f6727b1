"""The aligned aerial map, as written by `offroad align` (docs/aerial-map.md): an image and a
georeference (pixel <-> local NED similarity around a home lat/lon)."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import cv2
import numpy as np

from protocol.geo import Home

GEOREF_JSON = "georef.json"
FORMAT = "offroad.aerial-map"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


class AerialMapError(ValueError):
    """A map that cannot be used; the message says which file and why."""


@dataclass(frozen=True)
class AerialMap:
    image: np.ndarray  # HxWx4 uint8 RGBA; alpha 0 where the mosaic has no data
    pixel_to_ned: np.ndarray  # 2x3: [north, east] = M @ [x, y, 1]
    ned_to_pixel: np.ndarray  # 2x3
    home: Home  # origin of the NED frame of the two matrices
    resolution_m: float  # metres per pixel
    path: Path | None = None

    @property
    def width_px(self) -> int:
        return self.image.shape[1]

    @property
    def height_px(self) -> int:
        return self.image.shape[0]

    def in_frame(self, home: Home) -> AerialMap:
        """The same map with its matrices in the local frame around another home (the
        vehicle's): over a map's extent, two nearby local frames differ by a shift."""
        n, e, _ = home.lla_to_ned(self.home.lat_deg, self.home.lon_deg)
        m = self.pixel_to_ned.copy()
        m[:, 2] += (n, e)
        return replace(self, pixel_to_ned=m, ned_to_pixel=_invert(m), home=Home(home.lat_deg, home.lon_deg, home.alt_m))


def _invert(m: np.ndarray) -> np.ndarray:
    a = np.linalg.inv(m[:, :2])
    return np.hstack([a, -(a @ m[:, 2:])])


def _matrix(g: dict, key: str, src: Path) -> np.ndarray:
    try:
        m = np.array(g[key], dtype=np.float64)
    except KeyError as e:
        raise AerialMapError(f"{src}: lacks {key!r}") from e
    except (TypeError, ValueError) as e:
        raise AerialMapError(f"{src}: {key!r} is not a 2x3 matrix of numbers") from e
    if m.shape != (2, 3) or not np.isfinite(m).all():
        raise AerialMapError(f"{src}: {key!r} is not a finite 2x3 matrix")
    return m


def load_map(path: str | Path) -> AerialMap:
    """Load a map from its directory (or its georef.json)."""
    p = Path(path)
    src = p / GEOREF_JSON if p.is_dir() else p
    if not src.is_file():
        raise AerialMapError(f"no aerial map at {p}: {src} does not exist (write one with `offroad align`)")
    try:
        g = json.loads(src.read_text())
    except (OSError, UnicodeDecodeError) as e:
        raise AerialMapError(f"{src}: cannot read: {e}") from e
    except json.JSONDecodeError as e:
        raise AerialMapError(f"{src}: not valid JSON ({e.msg} at line {e.lineno})") from e
    if not isinstance(g, dict) or g.get("format") != FORMAT:
        raise AerialMapError(f"{src}: not an aerial map georeference (format is not {FORMAT!r})")
    p2n = _matrix(g, "pixel_to_ned", src)
    if abs(np.linalg.det(p2n[:, :2])) < 1e-12:
        raise AerialMapError(f"{src}: pixel_to_ned is singular")
    n2p = _invert(p2n)
    if "ned_to_pixel" in g:
        given = _matrix(g, "ned_to_pixel", src)
        if not np.allclose(given, n2p, rtol=1e-6, atol=1e-3):
            raise AerialMapError(f"{src}: ned_to_pixel is not the inverse of pixel_to_ned")
    try:
        home = Home(float(g["home"]["lat_deg"]), float(g["home"]["lon_deg"]))
    except (KeyError, TypeError, ValueError) as e:
        raise AerialMapError(f"{src}: lacks home lat_deg/lon_deg") from e
    if not (-90 <= home.lat_deg <= 90 and -180 <= home.lon_deg <= 180):
        raise AerialMapError(f"{src}: home is out of range")
    name = g.get("image")
    if not isinstance(name, str) or not name:
        raise AerialMapError(f"{src}: lacks the image's file name")
    img_path = src.parent / name
    image = _read_image(img_path)
    w, h = g.get("image_width_px"), g.get("image_height_px")
    if w is not None and h is not None and (image.shape[1], image.shape[0]) != (w, h):
        raise AerialMapError(f"{img_path}: is {image.shape[1]}x{image.shape[0]}, the georeference says {w}x{h}")
    res = float(math.sqrt(abs(np.linalg.det(p2n[:, :2]))))
    return AerialMap(image, p2n, n2p, home, res, src.parent)


def _read_image(path: Path) -> np.ndarray:
    if not path.is_file():
        raise AerialMapError(f"map image {path} does not exist")
    try:
        with open(path, "rb") as f:
            head = f.read(8)
    except OSError as e:
        raise AerialMapError(f"map image {path}: cannot read: {e}") from e
    if path.suffix.lower() == ".png" and head != PNG_SIGNATURE:
        raise AerialMapError(f"map image {path} is not a PNG file (bad signature)")
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None or img.ndim not in (2, 3) or img.size == 0:
        raise AerialMapError(f"map image {path} is corrupt or truncated (cannot be decoded)")
    if img.dtype != np.uint8:
        img = cv2.convertScaleAbs(img, alpha=255.0 / max(float(img.max()), 1.0))
    if img.ndim == 2:
        img = cv2.cvtColor(img, cv2.COLOR_GRAY2RGBA)
    elif img.shape[2] == 3:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2RGBA)
    elif img.shape[2] == 4:
        img = cv2.cvtColor(img, cv2.COLOR_BGRA2RGBA)
    else:
        raise AerialMapError(f"map image {path} has {img.shape[2]} channels")
    return img
