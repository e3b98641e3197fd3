"""Layout rules, checked on the source's syntax trees (not by searching text):

* the rooms by role and their one direction of imports,
  ``studies → sim → control → solvers → formulations → data`` (:data:`LAYERS`): a room imports
  only from the rooms below it — ``formulations/`` (physics, models) from none of the others,
  ``solvers/`` (optimizers) from ``formulations/``, ``control/`` (controllers) from those two,
  ``sim/`` (simulators and the replay of solutions on the plant) from those three, ``studies/``
  from all;
* nothing private crosses a module boundary: no module of a room or of ``benchmarks/`` imports a
  leading-underscore name of another hevptm module or reaches one through a module it imported
  (tests may exercise a module's private helpers);
* imports sit at the top of a module; one inside a function or class carries its reason in a
  comment on its line;
* a value enters from ``data/`` once: no controller, solver or study reads the plant or controller
  files itself — they receive the scenario (:func:`hevptm.formulations.scenario.load_scenario`);
* one way to write results: the studies write files only through :mod:`hevptm.studies.io`
  (atomic, valid JSON) and figures through :func:`hevptm.studies.plots.save_figure`.
"""

from __future__ import annotations

import ast
import io
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: The rooms, lowest first: each imports only from the rooms before it.
LAYERS = ("formulations", "solvers", "control", "sim", "studies")
PACKAGES = {room: f"hevptm.{room}" for room in LAYERS}
CODE_DIRS = (*LAYERS, "benchmarks", "tests")
#: The loaders of the plant and controller files; only the scenario builder calls them.
DATA_LOADERS = {"load_plant", "load_controllers", "load_ac_mpc", "load_battery_ecm", "load_run_conditions"}


def _modules(*dirs):
    for d in dirs:
        for path in sorted((ROOT / d).rglob("*.py")):
            yield path


def _module_name(path: Path) -> str | None:
    rel = path.relative_to(ROOT).with_suffix("")
    top = rel.parts[0]
    if top not in PACKAGES:
        return None
    parts = [PACKAGES[top], *rel.parts[1:]]
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _from_module(node: ast.ImportFrom, package: str) -> str:
    """The absolute module of ``from ... import`` in ``package`` (relative imports resolved)."""
    if not node.level:
        return node.module or ""
    base = package.split(".")
    base = base[:len(base) - (node.level - 1)] if node.level > 1 else base
    return ".".join(base + ([node.module] if node.module else []))


def _package_of(path: Path, name: str | None) -> str:
    name = name or _module_name(path) or ""
    return name if path.name == "__init__.py" else name.rpartition(".")[0]


def _imported_modules(path: Path, name: str | None = None) -> list[tuple[int, str]]:
    """``(line, absolute module name)`` of every import of ``path``, the module ``name`` (default
    from its place in the tree; relative imports resolved against it)."""
    tree = ast.parse(path.read_text(), str(path))
    package = _package_of(path, name)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            mod = _from_module(node, package)
            out.append((node.lineno, mod))
            out += [(node.lineno, f"{mod}.{a.name}") for a in node.names]
    return out


def _violations(src_dir: str, forbidden: tuple[str, ...]) -> list[str]:
    bad = []
    for path in _modules(src_dir):
        for line, mod in _imported_modules(path):
            if any(mod == f or mod.startswith(f + ".") for f in forbidden):
                bad.append(f"{path.relative_to(ROOT)}:{line} imports {mod}")
    return bad


@pytest.mark.parametrize("room", LAYERS[:-1])
def test_a_room_imports_nothing_from_the_rooms_above_it(room):
    above = LAYERS[LAYERS.index(room) + 1:]
    assert _violations(room, tuple(PACKAGES[r] for r in above)) == []


def test_every_package_folder_is_a_room():
    """A top-level folder with Python modules is a room of :data:`LAYERS`, a package of the
    distribution (``pyproject.toml``), or the benchmarks and tests."""
    folders = {p.parent.relative_to(ROOT).parts[0] for p in ROOT.glob("*/*.py")} - {"benchmarks", "tests", "data"}
    assert folders == set(LAYERS)
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert all(f'"hevptm.{room}" = "{room}"' in pyproject for room in LAYERS)


def _private_crossings(path: Path, name: str | None = None) -> list[str]:
    """Leading-underscore names of other hevptm modules that module ``path`` imports or reaches
    through a module it imported (``mod._name``)."""
    tree = ast.parse(path.read_text(), str(path))
    package = _package_of(path, name)
    modules, bad = set(), []

    def private(n: str) -> bool:
        return n.startswith("_") and not n.startswith("__")

    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            mod = _from_module(node, package)
            if not mod.startswith("hevptm"):
                continue
            for a in node.names:
                if private(a.name):
                    bad.append(f"{path.name}:{node.lineno} imports {mod}.{a.name}")
                else:
                    modules.add(a.asname or a.name)
        elif isinstance(node, ast.Import):
            modules |= {a.asname for a in node.names if a.asname and a.name.startswith("hevptm")}
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and private(node.attr) and isinstance(node.value, ast.Name) \
                and node.value.id in modules:
            bad.append(f"{path.name}:{node.lineno} uses {node.value.id}.{node.attr}")
    return bad


def test_nothing_private_crosses_a_module_boundary():
    bad = [b for top in (*LAYERS, "benchmarks") for path in _modules(top) for b in _private_crossings(path)]
    assert bad == []


def test_the_private_check_finds_both_forms(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text("from hevptm.formulations.params import _p, check_range\nfrom . import engine as engines\n"
                     "from pyomo.opt import _private_of_pyomo\nengines._check_workers(1)\nengines.run_units()\n")
    assert _private_crossings(probe, "hevptm.studies.probe") == [
        "probe.py:1 imports hevptm.formulations.params._p", "probe.py:4 uses engines._check_workers"]


def test_the_import_check_sees_relative_and_absolute_imports(tmp_path):
    """The checker resolves ``from ...solvers import x`` in a sub-package and plain imports alike."""
    probe = tmp_path / "probe.py"
    probe.write_text("from ...solvers import dp\nimport hevptm.studies.io\nfrom .. import params\n")
    found = [m for _, m in _imported_modules(probe, "hevptm.formulations.blocks.probe")]
    assert "hevptm.solvers.dp" in found and "hevptm.studies.io" in found and "hevptm.formulations.params" in found


def _comments_by_line(source: str) -> dict[int, str]:
    out = {}
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type == tokenize.COMMENT:
            out[tok.start[0]] = tok.string
    return out


def _nested_imports(path: Path) -> list[tuple[int, ast.stmt]]:
    """Imports inside a function or class body (at any depth); module-level ``if``/``try`` is top."""
    tree = ast.parse(path.read_text(), str(path))
    found = []

    def visit(node, inside: bool):
        for child in ast.iter_child_nodes(node):
            nested = inside or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Lambda))
            if isinstance(child, (ast.Import, ast.ImportFrom)) and inside:
                found.append((child.lineno, child))
            visit(child, nested)

    visit(tree, False)
    return found


@pytest.mark.parametrize("top", CODE_DIRS)
def test_imports_at_the_top_unless_a_reason_is_stated(top):
    bad = []
    for path in _modules(top):
        if path.name == "test_layout.py":
            continue
        source = path.read_text()
        comments = _comments_by_line(source)
        for line, node in _nested_imports(path):
            end = getattr(node, "end_lineno", line) or line
            if not any(comments.get(k, "").strip("# ").strip() for k in range(line, end + 1)):
                bad.append(f"{path.relative_to(ROOT)}:{line}: {ast.unparse(node)}")
    assert bad == [], "imports inside functions need a comment at the import that says why"


def test_nested_import_check_finds_one(tmp_path):
    p = tmp_path / "m.py"
    p.write_text("import os\n\ndef f():\n    import json\n    import sys  # only here: a reason\n    return json\n")
    assert [line for line, _ in _nested_imports(p)] == [4, 5]
    assert _comments_by_line(p.read_text()) == {5: "# only here: a reason"}


def test_no_controller_solver_or_study_reads_the_plant_or_controller_files():
    """They receive a scenario; :mod:`hevptm.formulations.scenario` is where the files are read."""
    bad = []
    for path in _modules(*LAYERS[1:]):
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                names = {a.name for a in node.names} & DATA_LOADERS
                if names:
                    bad.append(f"{path.relative_to(ROOT)}:{node.lineno} imports {sorted(names)}")
            elif isinstance(node, ast.Attribute) and node.attr in DATA_LOADERS:
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno} calls {node.attr}")
    assert bad == []


#: Calls that write a file; in ``studies/`` only :mod:`hevptm.studies.io` and
#: :func:`hevptm.studies.plots.save_figure` make them (a line that writes something other than a
#: result says so in a comment starting "not a result").
WRITERS = {"savefig", "to_csv", "to_json", "to_parquet", "write_text", "write_bytes", "dump"}
RESULT_WRITERS = {"studies/io.py": None, "studies/plots.py": {"save_figure"}}


def _file_writes(path: Path) -> list[tuple[int, str, str]]:
    """``(line, call, enclosing function)`` of every file-writing call of a module: the methods
    of :data:`WRITERS` (``to_csv`` only with a target) and ``open`` with a writing mode."""
    tree = ast.parse(path.read_text(), str(path))
    found = []

    def visit(node, func: str):
        for child in ast.iter_child_nodes(node):
            name = child.name if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)) else func
            if isinstance(child, ast.Call):
                f = child.func
                attr = f.attr if isinstance(f, ast.Attribute) else (f.id if isinstance(f, ast.Name) else "")
                if attr in WRITERS and not (attr in ("to_csv", "to_json") and not child.args):
                    found.append((child.lineno, attr, func))
                elif attr == "open":
                    modes = [a for a in child.args[1:2]] + [k.value for k in child.keywords if k.arg == "mode"]
                    if any(isinstance(m, ast.Constant) and set(str(m.value)) & set("wax+") for m in modes):
                        found.append((child.lineno, "open", func))
            visit(child, name)

    visit(tree, "")
    return found


def test_studies_write_results_one_way():
    bad = []
    for path in _modules("studies"):
        rel = str(path.relative_to(ROOT))
        allowed = RESULT_WRITERS.get(rel, set())
        if rel in RESULT_WRITERS and allowed is None:
            continue
        comments = _comments_by_line(path.read_text())
        for line, call, func in _file_writes(path):
            if func in allowed or comments.get(line, "").lstrip("# ").startswith("not a result"):
                continue
            bad.append(f"{rel}:{line}: {call} in {func or 'module'}")
    assert bad == [], "write results with hevptm.studies.io (figures with plots.save_figure)"


def test_the_write_check_finds_direct_writes(tmp_path):
    p = tmp_path / "m.py"
    p.write_text("import json\n\ndef f(df, fig, path):\n    df.to_csv(path)\n    s = df.to_csv()\n"
                 "    fig.savefig(path)\n    json.dump({}, open(path, 'w'))\n    open(path).read()\n")
    assert [(line, call) for line, call, _ in _file_writes(p)] == [(4, "to_csv"), (6, "savefig"), (7, "dump"),
                                                                    (7, "open")]
