"""horopter.camera: see docs/python.md. Present when the library was built with
the camera module."""

from ._horopter.camera import *  # noqa: F401,F403
from ._horopter import camera as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
