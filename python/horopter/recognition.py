"""horopter.recognition: see docs/python.md. Present when the library was built with
the recognition module."""

from ._horopter.recognition import *  # noqa: F401,F403
from ._horopter import recognition as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
