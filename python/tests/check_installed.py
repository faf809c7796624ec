"""Imports the installed horopter package from <prefix>/<site-packages>
(argv[2]) and checks that it is the installed copy and that it works."""

import os
import sys

prefix, site = os.path.realpath(sys.argv[1]), sys.argv[2]
sys.path.insert(0, site)
import horopter  # noqa: E402
import horopter.cga as cga  # noqa: E402

where = os.path.realpath(horopter.__file__)
assert where.startswith(prefix), f"imported {where}, not the copy under {prefix}"
assert os.path.realpath(horopter._horopter.__file__).startswith(prefix)
c = cga.meet(cga.sphere([0.0, 0.0, 0.0], 1.0), cga.sphere([1.0, 0.0, 0.0], 1.0))
assert abs(c.radius() - 0.75 ** 0.5) < 1e-15, c.radius()
try:
    cga.sphere([0, 0, 0], -1.0)
except horopter.InvalidArgument as e:
    assert isinstance(e, ValueError) and "radius" in str(e)
else:
    raise AssertionError("no InvalidArgument")
print("installed horopter at", os.path.dirname(where))
