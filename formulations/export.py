"""Export an algebraic model for review: NL, LP, GAMS, MPS, LaTeX and a Markdown summary.

* ``nl``, ``lp``, ``gms``, ``mps`` use Pyomo's writers with readable names.  LP and MPS hold only
  linear (LP also quadratic) models; an NLP asked for in those formats is refused with a message
  naming the formats that do hold it.
* ``latex`` writes the model's compact indexed form (sets and indexed constraints, one line per
  constraint family) followed by a table of its variables and constraints.
* ``md`` lists every variable (index size, bound range, description with unit), every parameter
  (value range, description) and every constraint family, then the plant parameters with unit and
  source from ``data/``.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pyomo.environ as pyo
from pyomo.repn.standard_repn import generate_standard_repn

FORMATS = ("nl", "lp", "gms", "mps", "latex", "md")
_PYOMO_FORMAT = {"nl": "nl", "lp": "lp", "gms": "gams", "mps": "mps"}


class ExportError(ValueError):
    """The model cannot be written in the requested format."""


def max_degree(model: pyo.Block) -> int | None:
    """Largest polynomial degree of the objective and constraints (``None`` = nonlinear)."""
    deg = 0
    exprs = [o.expr for o in model.component_data_objects(pyo.Objective, active=True)]
    exprs += [c.body for c in model.component_data_objects(pyo.Constraint, active=True)]
    for e in exprs:
        d = generate_standard_repn(e, compute_values=False, quadratic=True).polynomial_degree()
        if d is None:
            return None
        deg = max(deg, d)
    return deg


def _range(values) -> str:
    vals = [v for v in values if v is not None]
    if not vals:
        return "—"
    lo, hi = min(vals), max(vals)
    return f"{lo:g}" if np.isclose(lo, hi) else f"{lo:g} … {hi:g}"


def _components(model, ctype):
    return list(model.component_objects(ctype, active=None if ctype is not pyo.Constraint else True,
                                        descend_into=True))


def _tex_escape(s: str) -> str:
    return s.replace("_", r"\_").replace("%", r"\%").replace("&", r"\&").replace("#", r"\#")


def variables_table(model) -> list[dict]:
    rows = []
    for v in _components(model, pyo.Var):
        data = list(v.values())
        rows.append({"name": v.name, "size": len(data),
                     "lb": _range([d.lb for d in data]), "ub": _range([d.ub for d in data]),
                     "fixed": sum(d.fixed for d in data), "doc": v.doc or ""})
    return rows


def constraints_table(model) -> list[dict]:
    return [{"name": c.name, "size": len(c), "doc": c.doc or ""} for c in _components(model, pyo.Constraint)]


def params_table(model) -> list[dict]:
    rows = []
    for p in _components(model, pyo.Param):
        vals = [pyo.value(d) for d in p.values()]
        rows.append({"name": p.name, "size": len(vals), "value": _range(vals), "doc": p.doc or ""})
    return rows


def to_markdown(model, name: str) -> str:
    """Readable summary of a model: variables, bounds, parameters, constraints, data provenance."""
    from .params import param_table

    obj = next(iter(model.component_objects(pyo.Objective, active=True)), None)
    deg = max_degree(model)
    kind = {0: "LP", 1: "LP", 2: "QP/QCP"}.get(deg, "NLP") if deg is not None else "NLP"
    n_int = sum(1 for v in model.component_data_objects(pyo.Var) if v.is_integer() or v.is_binary())
    lines = [f"# Model `{name}`", "", model.doc or "", "",
             f"- class: {'MI' if n_int else ''}{kind}; variables: {sum(1 for _ in model.component_data_objects(pyo.Var))}"
             f" ({n_int} integer); constraints: {sum(1 for _ in model.component_data_objects(pyo.Constraint, active=True))}",
             f"- objective: `{obj.name}` ({'minimize' if obj.sense == pyo.minimize else 'maximize'}) — {obj.doc or ''}"
             if obj is not None else "- objective: none", "", "## Variables", "",
             "| name | size | lower bound | upper bound | fixed | description [unit] |", "|---|---|---|---|---|---|"]
    lines += [f"| `{r['name']}` | {r['size']} | {r['lb']} | {r['ub']} | {r['fixed']} | {r['doc']} |"
              for r in variables_table(model)]
    prm = params_table(model)
    if prm:
        lines += ["", "## Parameters", "", "| name | size | value | description [unit] |", "|---|---|---|---|"]
        lines += [f"| `{r['name']}` | {r['size']} | {r['value']} | {r['doc']} |" for r in prm]
    lines += ["", "## Constraints", "", "| name | count | description |", "|---|---|---|"]
    lines += [f"| `{r['name']}` | {r['size']} | {r['doc']} |" for r in constraints_table(model)]
    lines += ["", "## Plant parameters (data/)", "", "| section | name | value | unit | source |", "|---|---|---|---|---|"]
    for r in param_table().itertuples():
        lines.append(f"| {r.section} | {r.name} | {r.value} | {r.unit} | {r.source} |")
    return "\n".join(lines) + "\n"


def to_latex(model, name: str, indexed_form: str | None) -> str:
    """LaTeX document: the compact indexed form, then variable and constraint tables."""
    body = getattr(model, "latex", None) or indexed_form
    if not body:
        raise ExportError(f"model '{name}' has no LaTeX indexed form (module constant LATEX)")
    out = [r"\documentclass{article}", r"\usepackage{amsmath,amssymb,booktabs}", r"\begin{document}",
           rf"\section*{{Model \texttt{{{_tex_escape(name)}}}}}", _tex_escape(model.doc or ""), "",
           r"\[", body.strip(), r"\]", "", r"\begin{tabular}{llll}\toprule",
           r"variable & size & bounds & description \\ \midrule"]
    for r in variables_table(model):
        out.append(rf"\texttt{{{_tex_escape(r['name'])}}} & {r['size']} & [{r['lb']}, {r['ub']}] & {_tex_escape(r['doc'])} \\")
    out += [r"\bottomrule\end{tabular}", "", r"\begin{tabular}{lll}\toprule", r"constraint & count & description \\ \midrule"]
    for r in constraints_table(model):
        out.append(rf"\texttt{{{_tex_escape(r['name'])}}} & {r['size']} & {_tex_escape(r['doc'])} \\")
    out += [r"\bottomrule\end{tabular}", r"\end{document}"]
    return "\n".join(out) + "\n"


def export_model(model, fmt: str, out: str | Path, name: str = "model", indexed_form: str | None = None) -> Path:
    """Write ``model`` to ``out`` in format ``fmt`` (one of :data:`FORMATS`); returns the path.

    The file is written to a temporary name and moved into place, so a failure never leaves a
    half-written export.
    """
    if fmt not in FORMATS:
        raise ExportError(f"format '{fmt}' is not one of {', '.join(FORMATS)}")
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if fmt in ("lp", "mps"):
        deg = max_degree(model)
        if deg is None or (fmt == "mps" and deg > 1) or deg > 2:
            what = "nonlinear" if deg is None else f"degree-{deg}"
            raise ExportError(f"model '{name}' is {what}; {fmt.upper()} holds only "
                              f"{'linear' if fmt == 'mps' else 'linear/quadratic'} models — use nl or gms")
    with tempfile.TemporaryDirectory(dir=out.parent, prefix=".export-") as tmpdir:
        tmp = Path(tmpdir) / out.name
        if fmt in _PYOMO_FORMAT:
            model.write(str(tmp), format=_PYOMO_FORMAT[fmt], io_options={"symbolic_solver_labels": True})
        elif fmt == "md":
            tmp.write_text(to_markdown(model, name))
        else:
            tmp.write_text(to_latex(model, name, indexed_form))
        # move the file and any companions (the NL writer's .row/.col name files) into place
        for f in Path(tmpdir).iterdir():
            f.replace(out.parent / f.name)
    return out
