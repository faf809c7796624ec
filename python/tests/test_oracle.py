"""The ganja.js reference cases of tests/data/ganja_g41.json (600 cases:
geometric, outer, left contraction, reverse, involution, conjugate) through
the Python dense Multivector, one case at a time and as a batch."""

import json
import os

import numpy as np
import pytest

import horopter.cga as cga


@pytest.fixture(scope="module")
def cases(data_dir):
    with open(os.path.join(data_dir, "ganja_g41.json")) as f:
        return json.load(f)["cases"]


UNARY = {"reverse": lambda a: ~a, "involute": lambda a: a.involute(), "conjugate": lambda a: a.conjugate()}
BINARY = {"geometric": lambda a, b: a * b, "outer": lambda a, b: a ^ b, "left_contraction": lambda a, b: a | b}


def test_every_oracle_case_through_the_dense_multivector(cases):
    assert len(cases) == 600
    seen = set()
    for c in cases:
        a = cga.Multivector(c["a"])
        if c["op"] in UNARY:
            got = UNARY[c["op"]](a)
        else:
            got = BINARY[c["op"]](a, cga.Multivector(c["b"]))
        err = np.max(np.abs(got.coeffs - np.array(c["result"])))
        assert err <= 1e-12, (c["op"], err)  # NaN fails too
        seen.add(c["op"])
    assert seen == set(UNARY) | set(BINARY)


def test_geometric_unrolled_and_method_forms_agree(cases):
    for c in cases:
        if c["op"] != "geometric":
            continue
        a, b = cga.Multivector(c["a"]), cga.Multivector(c["b"])
        assert np.max(np.abs(a.geometric_unrolled(b).coeffs - np.array(c["result"]))) <= 1e-12
    for c in cases:
        if c["op"] == "left_contraction":
            a, b = cga.Multivector(c["a"]), cga.Multivector(c["b"])
            assert a.lc(b) == a | b


@pytest.mark.parametrize("op", ["geometric", "outer", "left_contraction"])
def test_oracle_as_one_batch(cases, op):
    sel = [c for c in cases if c["op"] == op]
    a = np.array([c["a"] for c in sel])
    b = np.array([c["b"] for c in sel])
    want = np.array([c["result"] for c in sel])
    got = cga.dense_product(a, b, op)
    assert got.shape == (100, 32)
    assert np.max(np.abs(got - want)) <= 1e-12
