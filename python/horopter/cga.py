"""horopter.cga: G(4,1) entities, versors, meets, the dense Multivector and
batch functions over (N, 3) / (N, k) / (N, 32) float64 arrays.

Conventions (bases, signs, orientations) are the C++ core's:
docs/conventions.md. repr() of every element round-trips:
eval(repr(x), vars(horopter.cga)) == x.
"""

from ._horopter.cga import *  # noqa: F401,F403
from ._horopter import cga as _native

__all__ = [n for n in dir(_native) if not n.startswith("_")]
