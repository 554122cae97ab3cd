"""The track core: typed parts (:mod:`.parts`) and the cross-modes of a section (:mod:`.modes`)."""

from reportgen.models.track.parts import (
    BondedSection,
    Fastener,
    Foundation,
    Rail,
    RigidFoundation,
    Section,
    StripSection,
    Support,
    TieSection,
    TrackAssembly,
)

__all__ = [
    "BondedSection",
    "Fastener",
    "Foundation",
    "Rail",
    "RigidFoundation",
    "Section",
    "StripSection",
    "Support",
    "TieSection",
    "TrackAssembly",
]
