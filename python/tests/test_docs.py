"""Every public function, class and method of the package has a docstring
beyond pybind11's signature line."""

import importlib
import inspect

import pytest

import horopter

MODULES = ["horopter.cga"] + [f"horopter.{m}" for m in ("camera", "stereo", "binocular", "sim", "slam", "recognition", "foveation")
                                   if hasattr(horopter._horopter, m)]


def has_text(obj):
    doc = inspect.getdoc(obj) or ""
    lines = [l for l in doc.splitlines() if l.strip()]
    # pybind11: "name(sig) -> ret" lines and "Overloaded function." / "1. name(...)" headers
    name = getattr(obj, "__name__", "?")
    text = [l for l in lines if not ((l.startswith(name + "(") and ") -> " in l) or l == "Overloaded function."
                                     or (l[:1].isdigit() and ". " in l[:4]))]
    return bool(text)


@pytest.mark.parametrize("modname", MODULES)
def test_everything_public_is_documented(modname):
    mod = importlib.import_module(modname)
    missing = []
    for name in mod.__all__:
        obj = getattr(mod, name)
        if not has_text(obj):
            missing.append(name)
        if inspect.isclass(obj):
            for mname, m in vars(obj).items():
                if mname.startswith("_") or not callable(m) and not isinstance(m, property):
                    continue
                if not has_text(m if isinstance(m, property) else getattr(obj, mname)):
                    missing.append(f"{name}.{mname}")
    assert not missing, missing
