"""Data files: derived values reproduce from what is stored, and no pointer names a missing thing."""

from __future__ import annotations

import importlib
import importlib.util
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.optimize import nnls

from hevptm.formulations.params import load_plant

ROOT = Path(__file__).resolve().parents[1]
#: Sweep specs (``data/sweeps/``) are study inputs — which parameters to vary — not parameter
#: values; they are checked by ``hevptm sweep`` itself (tests/test_fleet.py).
SPEC_FILES = sorted(ROOT.glob("data/sweeps/*.yaml"))
PARAM_FILES = sorted(set(ROOT.glob("data/**/*.yaml")) - set(SPEC_FILES))
#: Every file that may point at a file, module or function: data files and their READMEs, the
#: README, and the code's docstrings and comments (LaTeX's ``\_`` read as ``_``).
DOCS = sorted({*PARAM_FILES, *SPEC_FILES, *ROOT.glob("data/**/*.md"), ROOT / "README.md",
               *(p for d in ("formulations", "solvers", "control", "sim", "studies", "benchmarks") for p in (ROOT / d).rglob("*.py"))})
PATH_REF = re.compile(r"(?<![\w/.])((?:tests|formulations|solvers|control|sim|studies|data|benchmarks)/[\w./-]*\w)")
MODULE_REF = re.compile(r"\b(hevptm(?:\.\w+)+)")


def test_engine_fuel_line_reproduces_from_the_stored_curve():
    """The fit described in data/README.md, from engine.eff_curve_* of data/prius.yaml."""
    e = load_plant().engine
    p = np.linspace(3000.0, e.p_max_w, 300)
    p_fuel = p / np.interp(p / e.p_max_w, e.eff_curve_frac, e.eff_curve_eff)
    coef, _ = nnls(np.column_stack([np.ones_like(p), p, p * p]) / p_fuel[:, None], np.ones_like(p))
    np.testing.assert_allclose(coef, [e.fuel_a0_w, e.fuel_a1, e.fuel_a2_per_w], rtol=1e-6)
    fit = coef[0] + coef[1] * p + coef[2] * p * p
    assert np.max(np.abs(fit / p_fuel - 1)) == pytest.approx(0.036, abs=5e-4)


def _resolves(dotted: str) -> bool:
    parts = dotted.split(".")
    for i in range(len(parts), 1, -1):
        name = ".".join(parts[:i])
        try:
            if importlib.util.find_spec(name) is None:
                continue
        except ModuleNotFoundError:
            continue
        obj = importlib.import_module(name)
        for attr in parts[i:]:
            if not hasattr(obj, attr):
                return False
            obj = getattr(obj, attr)
        return True
    return False


def _entries(node, path=()):
    """``(path, entry)`` of every parameter of a ``{section: {name: {value, unit, source}}}`` tree
    (an entry is a mapping with ``value``; anything else that is not a mapping is a bare value)."""
    if isinstance(node, dict) and "value" in node:
        yield path, node
    elif isinstance(node, dict):
        for key, child in node.items():
            yield from _entries(child, (*path, str(key)))
    else:
        yield path, node


@pytest.mark.parametrize("f", PARAM_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_parameter_has_value_unit_and_source(f):
    entries = list(_entries(yaml.safe_load(f.read_text())))
    assert entries, f"{f.name} holds no parameters"
    bad = [".".join(path) for path, e in entries
           if not isinstance(e, dict) or set(e) != {"value", "unit", "source"}
           or not str(e["unit"]).strip() or not str(e["source"]).strip()]
    assert bad == [], f"{f.name}: entries without exactly value, unit and a non-empty source"


def test_the_entry_check_finds_a_bare_value_and_a_missing_source():
    doc = yaml.safe_load("s:\n  a: {value: 1, unit: m, source: x}\n  b: 2\n  c: {value: 3, unit: m, source: ''}\n")
    found = {".".join(p): e for p, e in _entries(doc)}
    assert found["s.b"] == 2 and found["s.c"]["source"] == "" and found["s.a"]["unit"] == "m"


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_stale_pointers(doc):
    text = doc.read_text().replace("\\_", "_")
    missing = [ref for ref in sorted(set(PATH_REF.findall(text)))
               if not (ROOT / ref).exists() and not (doc.parent / ref).exists() and "*" not in ref]
    assert missing == [], f"{doc.name} names files that do not exist"
    unresolved = [ref for ref in sorted(set(MODULE_REF.findall(text))) if not _resolves(ref)]
    assert unresolved == [], f"{doc.name} names modules or functions that do not exist"
