"""A mooring line of several segments, anchor to fairlead, with point masses and buoys at the joints.

Data only (SI units, no physics constants stored): what the multi-segment catenary and the
finite-element line need, and what a MoorDyn input file or the system file describes.

* A :class:`Segment` is a homogeneous piece: a :class:`.line_type.LineType` (whose ``length_m`` is
  the segment's unstretched length) and the number of finite elements it gets.
* A :class:`Joint` sits between two consecutive segments: a point mass in air (a clump weight, or a
  buoy's own structure), a displaced volume (a buoy), a drag area and an added mass. Its net
  weight ``(mass_kg - rho volume_m3) g`` is positive down (a clump) or negative (a buoy).
* A :class:`LineComposition` is the segments from the anchor (first) to the fairlead (last) and
  the ``len(segments) - 1`` joints between them (``joints[i]`` joins ``segments[i]`` and
  ``segments[i + 1]``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from moorcosim.fmus.common.validation import InputError, check_integer, check_range

from .line_type import LineType

__all__ = ["Segment", "Joint", "LineComposition"]


@dataclass(frozen=True)
class Segment:
    """One homogeneous segment: its line type (``line_type.length_m`` is its unstretched length, m)
    and its finite-element count (>= 1)."""

    line_type: LineType
    n_elements: int = 10

    def __post_init__(self):
        if not isinstance(self.line_type, LineType):
            raise InputError("line_type", self.line_type, "must be a LineType")
        check_integer("n_elements", self.n_elements, 1)


@dataclass(frozen=True)
class Joint:
    """What sits at the joint of two segments (SI units).

    mass_kg : mass in air, kg, >= 0 (a clump weight; a buoy's structure).
    volume_m3 : displaced volume, m^3, >= 0 (a buoy).
    drag_area_m2 : Cd times the projected area, m^2, >= 0 (drag 0.5 rho CdA |u| u).
    added_mass_kg : added mass, kg, >= 0 (isotropic).
    """

    mass_kg: float = 0.0
    volume_m3: float = 0.0
    drag_area_m2: float = 0.0
    added_mass_kg: float = 0.0

    def __post_init__(self):
        for name, unit in (("mass_kg", "kg"), ("volume_m3", "m3"), ("drag_area_m2", "m2"),
                           ("added_mass_kg", "kg")):
            check_range(name, getattr(self, name), 0.0, None, unit=unit)
            object.__setattr__(self, name, float(getattr(self, name)))

    def net_weight_N(self, rho_kg_m3: float, g_m_s2: float) -> float:
        """Weight in water (mass_kg - rho volume_m3) g, N: > 0 pulls down (clump), < 0 lifts (buoy)."""
        return (self.mass_kg - rho_kg_m3 * self.volume_m3) * g_m_s2


@dataclass(frozen=True)
class LineComposition:
    """Segments from the anchor to the fairlead and the joints between them (module docstring)."""

    segments: tuple
    joints: tuple = field(default=())

    def __post_init__(self):
        segments = tuple(self.segments)
        if not segments or not all(isinstance(s, Segment) for s in segments):
            raise InputError("segments", self.segments, "must be one or more Segment, anchor first")
        joints = tuple(self.joints) if self.joints else tuple(Joint() for _ in segments[1:])
        if len(joints) != len(segments) - 1 or not all(isinstance(j, Joint) for j in joints):
            raise InputError("joints", self.joints,
                             f"must be {len(segments) - 1} Joint (one between each two segments)")
        object.__setattr__(self, "segments", segments)
        object.__setattr__(self, "joints", joints)

    @classmethod
    def uniform(cls, line_type: LineType, n_elements: int = 20) -> "LineComposition":
        """A line of one segment."""
        return cls((Segment(line_type, n_elements),))

    @property
    def length_m(self) -> float:
        """Total unstretched length, m."""
        return sum(s.line_type.length_m for s in self.segments)

    @property
    def n_elements(self) -> int:
        """Total finite-element count."""
        return sum(s.n_elements for s in self.segments)

    def joint_arc_lengths_m(self) -> list[float]:
        """Unstretched arc length of each joint from the anchor, m."""
        out, s = [], 0.0
        for segment in self.segments[:-1]:
            s += segment.line_type.length_m
            out.append(s)
        return out
