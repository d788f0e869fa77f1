"""Every public name of swath and swath.utilities has a docstring, and every seed function the
project implements (kernels/include/swath/utilities.h and io/include/swath/isd.h, the scalar
seed faces) is in swath.utilities under its seed name."""

import inspect
import pathlib
import re

import swath

ROOT = pathlib.Path(__file__).resolve().parents[2]


def public(module):
    return [(n, getattr(module, n)) for n in dir(module) if not n.startswith("_")]


def test_everything_has_a_docstring():
    undocumented = []
    for name, value in public(swath) + [("utilities." + n, v) for n, v in public(swath.utilities)]:
        if inspect.ismodule(value) and name != "utilities":
            continue
        if not (getattr(value, "__doc__", None) or "").strip():
            undocumented.append(name)
    for name in ["image_to_ground", "ground_to_image", "model_name", "image_size", "warnings"]:
        if not (getattr(swath.SensorModel, name).__doc__ or "").strip():
            undocumented.append("SensorModel." + name)
    assert undocumented == []


def test_every_seed_function_is_bound():
    declared = set()
    for header in ["kernels/include/swath/utilities.h", "io/include/swath/isd.h",
                   "io/include/swath/text.h"]:
        text = (ROOT / header).read_text()
        declared |= set(re.findall(r"^[A-Za-z:<>_, ]*?[\s&*]([a-zA-Z_][A-Za-z0-9_]*)\(", text, re.M))
    operators = {"operator"}
    missing = sorted(n for n in declared - operators if not hasattr(swath.utilities, n))
    assert missing == []
    assert len(declared) > 60
