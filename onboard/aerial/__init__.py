"""The aerial map on board: load the aligned map, cut the patch at a pose."""

from onboard.aerial.map import AerialMap, AerialMapError, load_map
from onboard.aerial.patch import PATCHES, Patch, PatchCutter, PatchSpec, patch_at, patch_spec, patch_to_ned

__all__ = ["AerialMap", "AerialMapError", "load_map", "Patch", "PatchCutter", "PatchSpec", "PATCHES", "patch_at", "patch_spec", "patch_to_ned"]
