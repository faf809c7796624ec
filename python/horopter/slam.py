"""horopter.slam: see docs/python.md. Present when the library was built with
the slam module (and stereo)."""

from ._horopter.slam import *  # noqa: F401,F403
from ._horopter import slam as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
