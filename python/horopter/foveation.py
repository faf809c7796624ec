"""horopter.foveation: see docs/python.md. Present when the library was built with
the foveation module."""

from ._horopter.foveation import *  # noqa: F401,F403
from ._horopter import foveation as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
