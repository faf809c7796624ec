"""horopter.binocular: see docs/python.md. Present when the library was built with
the binocular module."""

from ._horopter.binocular import *  # noqa: F401,F403
from ._horopter import binocular as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
