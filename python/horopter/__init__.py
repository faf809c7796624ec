"""Horopter: conformal geometric algebra G(4,1) perception for humanoid robots.

Submodules: horopter.cga (the algebra), horopter.stereo, horopter.binocular,
horopter.sim, horopter.slam, horopter.recognition, horopter.camera,
horopter.foveation (when the library was built with them). Errors are horopter.Error,
horopter.InvalidArgument (also a ValueError) and horopter.IoError (also an
OSError), carrying the C++ message. docs/python.md has the array policy and
examples.
"""

from . import _horopter
from ._horopter import Error, InvalidArgument, IoError

__all__ = ["Error", "InvalidArgument", "IoError", "cga"] + [m for m in ("camera", "stereo", "binocular", "sim", "slam", "recognition", "foveation") if hasattr(_horopter, m)]
__version__ = "0.1.0"

from . import cga  # noqa: E402  (after the errors: cga's functions raise them)
# horopter.camera, .stereo, .binocular, .sim, .slam, .recognition and
# .foveation import on demand (import horopter.slam); they exist when the
# library was built with those modules.
