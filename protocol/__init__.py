"""Contracts between the parts: the MAVLink dialect, links, signing, tlogs, frames of reference
and the peripheral stream. Imported by every other package; imports none of them."""
