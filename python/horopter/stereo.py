"""horopter.stereo: see docs/python.md. Present when the library was built with
the stereo module."""

from ._horopter.stereo import *  # noqa: F401,F403
from ._horopter import stereo as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
