"""horopter.sim: see docs/python.md. Present when the library was built with
the sim module (and stereo)."""

from ._horopter.sim import *  # noqa: F401,F403
from ._horopter import sim as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
