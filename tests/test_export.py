"""Round trips of every registered model through every export format.

* NL: no comment lines but the header's, names in ``.col``/``.row``; re-imported by CasADi and
  solved (IPOPT for NLPs, HiGHS on the imported linear rows for LP/MILP) to the in-memory optimum.
* LP, MPS: re-solved by HiGHS from the file to the in-memory optimum, without Pyomo's format
  warning; nonlinear models are refused.
* GMS: the flat-file note, named expressions as defined variables, wrapped lines.
* LaTeX: pure ASCII, no unescaped special characters in text, balanced environments, every
  constraint family of the code tagged in the formulation (A/C, speed and example models); compiled
  with ``pdflatex`` when it is installed.
* Markdown: every variable (bounds per index range), Pyomo parameter, constraint, expression, the
  scenario inputs and every parameter of the data files used.
"""

from __future__ import annotations

import logging
import re
import shutil
import subprocess

import casadi as ca
import highspy
import numpy as np
import pyomo.environ as pyo
import pytest
import scipy.sparse as sp
from pyomo.contrib.solver.common.factory import SolverFactory as NewSolverFactory
from pyomo.core.expr.visitor import identify_variables

import hevptm.solvers  # noqa: F401  (registers hevptm_ipopt)
from hevptm.formulations import export, registry
from hevptm.formulations import powersplit_mip as psm
from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.sim.replay import baseline_loads

REL = 1e-8
IPOPT_TOL = {"tol": 1e-10, "print_level": 0, "max_iter": 500}
MIP_STEPS = 30          # MILP round trips on a 30 s instance of the registered scenario (solved to gap 0)
LATEX_CHECKED = ("example", "ac_scheduling", "ac_piloting", "speed_fit", "powersplit_mip", "powersplit_relaxed",
                 "stage1_block", "cabin_block", "powersplit_nlp", "joint")


@pytest.fixture(scope="module")
def mip_loads():
    sc = load_scenario()
    loads = baseline_loads(stop_and_go_trace().iloc[:MIP_STEPS].reset_index(drop=True), sc)
    return dict(loads, plant=sc.plant, soc0_pct=sc.initial.soc_pct)


def _build(name, mip_loads):
    entry = registry.get(name)
    if name.startswith("powersplit"):
        return entry.build(p_trac_w=mip_loads["p_trac_w"], p_ac_w=mip_loads["p_ac_w"], plant=mip_loads["plant"],
                           soc0_pct=mip_loads["soc0_pct"])
    return entry.build()


def _is_linear(model) -> bool:
    deg = export.max_degree(model)
    return deg is not None and deg <= 1


def _solve_in_memory(model) -> float:
    if _is_linear(model):
        res = NewSolverFactory("highs").solve(model, rel_gap=0.0, time_limit=120)
        assert res.termination_condition.name == "convergenceCriteriaSatisfied"
        return float(res.incumbent_objective)
    res = pyo.SolverFactory("hevptm_ipopt").solve(model, options=IPOPT_TOL)
    assert str(res.solver.termination_condition) == "optimal"
    return float(pyo.value(next(model.component_data_objects(pyo.Objective, active=True))))


def _highs_run(h) -> float:
    h.setOptionValue("output_flag", False)
    h.setOptionValue("mip_rel_gap", 0.0)
    h.run()
    assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal, h.modelStatusToString(h.getModelStatus())
    return float(h.getInfo().objective_function_value)


def _solve_nl_file(path) -> tuple[float, ca.NlpBuilder]:
    """Import an NL file in CasADi and solve it: IPOPT (nonlinear) or HiGHS on its linear rows."""
    b = ca.NlpBuilder()
    b.import_nl(str(path), {})
    n = len(b.x)
    xs = ca.SX.sym("x", n)
    f, g = ca.Function("nlp", [ca.vertcat(*b.x)], [b.f, ca.vertcat(*b.g)]).expand()(xs)
    lbx, ubx = np.array(b.x_lb, float), np.array(b.x_ub, float)
    if ca.depends_on(ca.jacobian(ca.vertcat(f, g), xs), xs):  # nonlinear: IPOPT through CasADi
        solver = ca.nlpsol("s", "ipopt", {"x": xs, "f": f, "g": g}, {"print_time": False, "ipopt": dict(IPOPT_TOL)})
        sol = solver(x0=np.array(b.x_init, float), lbx=lbx, ubx=ubx, lbg=b.g_lb, ubg=b.g_ub)
        assert solver.stats()["success"], solver.stats()["return_status"]
        return float(sol["f"]), b
    f0, c, g0, A = ca.Function("lin", [xs], [f, ca.jacobian(f, xs), g, ca.jacobian(g, xs)])(np.zeros(n))
    A = sp.csc_matrix(A.sparse())
    g0 = np.asarray(g0.full(), float).ravel()
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n, len(b.g)
    lp.col_cost_ = np.asarray(c.full(), float).ravel()
    lp.col_lower_, lp.col_upper_ = lbx, ubx
    lp.row_lower_ = np.array(b.g_lb, float) - g0
    lp.row_upper_ = np.array(b.g_ub, float) - g0
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_, lp.a_matrix_.index_, lp.a_matrix_.value_ = A.indptr, A.indices, A.data
    lp.offset_ = float(f0)
    if any(b.discrete):
        lp.integrality_ = [highspy.HighsVarType.kInteger if d else highspy.HighsVarType.kContinuous for d in b.discrete]
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.passModel(lp)
    return _highs_run(h), b


@pytest.fixture(scope="module")
def optimum(mip_loads):
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = _solve_in_memory(_build(name, mip_loads))
        return cache[name]
    return get


# ---------------------------------------------------------------------------------------- NL
@pytest.mark.parametrize("name", registry.names())
def test_nl_loads_in_casadi_and_solves_to_the_in_memory_optimum(tmp_path, name, mip_loads, optimum):
    model = _build(name, mip_loads)
    path = export.export_model(model, "nl", tmp_path / f"{name}.nl", name)
    text = path.read_text()
    header, body = text.split("\n", 10)[:10], text.split("\n")[10:]
    assert not any("#" in line for line in body), "NL body must carry no comments"
    n_var, n_con, n_obj = (int(t) for t in header[1].split()[:3])
    cols = (tmp_path / f"{name}.col").read_text().splitlines()
    rows = (tmp_path / f"{name}.row").read_text().splitlines()
    assert len(cols) == n_var and len(rows) == n_con + n_obj
    assert all(re.fullmatch(r"[\w.\[\],]+", c) for c in cols + rows)
    obj, b = _solve_nl_file(path)
    assert len(b.x) == n_var and len(b.g) == n_con
    ref = optimum(name)
    assert obj == pytest.approx(ref, rel=REL, abs=1e-10)


def test_nl_columns_name_the_model_variables(tmp_path):
    model = registry.get("ac_piloting").build()
    export.export_model(model, "nl", tmp_path / "p.nl", "ac_piloting")
    cols = (tmp_path / "p.col").read_text().splitlines()
    # no presolve: the parameter variables (equal bounds) stay as columns, e.g. the initial state
    assert "t_cab[0]" in cols and "t_ref[3]" in cols and "w_bl[0]" in cols
    exprs = [c.body for c in model.component_data_objects(pyo.Constraint, active=True)] + [model.obj.expr]
    used = {v.name for e in exprs for v in identify_variables(e, include_fixed=False)}
    assert set(cols) == used and len(cols) == len(used)


# ------------------------------------------------------------------------------------ LP / MPS
@pytest.mark.parametrize("fmt", ["lp", "mps"])
@pytest.mark.parametrize("name", registry.names())
def test_lp_mps_resolve_in_highs_or_are_refused(tmp_path, name, fmt, mip_loads, optimum, caplog):
    model = _build(name, mip_loads)
    out = tmp_path / f"{name}.{fmt}"
    if not _is_linear(model):
        with pytest.raises(export.ExportError, match="use nl or gms"):
            export.export_model(model, fmt, out, name)
        assert not out.exists()
        return
    with caplog.at_level(logging.WARNING):
        export.export_model(model, fmt, out, name)
    assert "does not match specified file format" not in caplog.text
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".") or p.is_dir()]
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    assert h.readModel(str(out)) == highspy.HighsStatus.kOk
    assert _highs_run(h) == pytest.approx(optimum(name), rel=REL, abs=1e-10)


def test_lp_format_under_another_suffix_needs_no_warning(tmp_path, caplog, mip_loads):
    model = _build("powersplit_relaxed", mip_loads)
    with caplog.at_level(logging.WARNING):
        export.export_model(model, "lp", tmp_path / "model.txt", "powersplit_relaxed")
    assert caplog.text == "" and (tmp_path / "model.txt").read_text().startswith("\\")


# ---------------------------------------------------------------------------------------- GMS
@pytest.mark.parametrize("name", registry.names())
def test_gms_is_wrapped_and_says_it_is_flat(tmp_path, name):
    model = registry.get(name).build()
    text = export.export_model(model, "gms", tmp_path / f"{name}.gms", name).read_text()
    assert text.startswith("* Model") and "is flat" in text
    assert max(len(line) for line in text.splitlines() if not line.startswith(("*", "$"))) <= export.GMS_LINE_WIDTH
    n_named = len(export._named_expressions_used(model))
    assert text.count("defined_eq") >= n_named  # declared and defined once each
    assert "SOLVE" in text.upper()


def test_gms_defined_variables_keep_the_model_equivalent():
    model = registry.get("speed_fit").build()
    ref = _solve_in_memory(model)
    clone, n = export._with_defined_variables(model)
    assert n > 40
    res = pyo.SolverFactory("hevptm_ipopt").solve(clone, options=IPOPT_TOL)
    assert str(res.solver.termination_condition) == "optimal"
    assert pyo.value(clone.cost) == pytest.approx(ref, rel=1e-7)


# -------------------------------------------------------------------------------------- LaTeX
_ESCAPED = re.compile(r"\\[_%&#${}]|\\\\|\\[a-zA-Z]+\*?|\\[,;:! ]")


def _text_outside_math(tex: str) -> str:
    tex = re.sub(r"\\\[.*?\\\]", " ", tex, flags=re.S)
    tex = re.sub(r"(?<!\\)\$.*?(?<!\\)\$", " ", tex, flags=re.S)
    return tex


def check_latex(tex: str) -> None:
    """Raise AssertionError on characters that pdflatex would stop at or print as other glyphs."""
    assert tex.isascii(), sorted({c for c in tex if ord(c) > 127})
    assert tex.count(r"\[") == tex.count(r"\]")
    assert len(re.findall(r"(?<!\\)\$", tex)) % 2 == 0
    envs = []
    for kind, env in re.findall(r"\\(begin|end)\{(\w+\*?)\}", tex):
        if kind == "begin":
            envs.append(env)
        else:
            assert envs and envs.pop() == env, env
    assert not envs
    depth = 0
    for ch in re.sub(r"\\[{}]", "", tex):
        depth += (ch == "{") - (ch == "}")
        assert depth >= 0
    assert depth == 0
    text = _ESCAPED.sub(" ", _text_outside_math(tex))
    for line in text.splitlines():
        bad = set(line) & set("_^#%$~<>|\\")
        assert not bad, (bad, line)


def test_tex_escape_escapes_every_special_character():
    s = r"a_b ^2 50% A&B #1 $x ~y <z> |w| back\slash {br} T_evap^sp [°C] … η ≤ ✓"
    out = export.tex_escape(s)
    check_latex(out)
    assert r"\_" in out and r"\textasciicircum{}" in out and r"\textless{}" in out and r"\textbar{}" in out
    assert r"\textdegree{}" in out and r"\eta" in out and "[U+2713]" in out


@pytest.mark.parametrize("name", registry.names())
def test_latex_escapes_everything_and_compiles(tmp_path, name):
    model = registry.get(name).build()
    path = export.export_model(model, "latex", tmp_path / f"{name}.tex", name)
    tex = path.read_text()
    check_latex(tex)
    assert r"\begin{aligned}" in tex and "Parameters (data files)" in tex
    if shutil.which("pdflatex"):
        run = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", path.name], cwd=tmp_path,
                             capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stdout[-2000:]
        assert (tmp_path / f"{name}.pdf").stat().st_size > 10_000


def _tagged_names(latex: str) -> set[str]:
    return {n.replace(r"\_", "_") for n in re.findall(r"\\mathtt\{([^{}]*)\}", latex)}


@pytest.mark.parametrize("name", LATEX_CHECKED)
def test_latex_names_every_constraint_family_of_the_code(name):
    kwargs = {"fix_vp_to_mean": True} if name == "speed_fit" else {}
    _check_tags(registry.get(name).build(**kwargs))


@pytest.mark.parametrize("options", [dict(fuel="bigm"), dict(soc_cuts="plain"), dict(terminal="cost"),
                                     dict(min_on_s=3, min_off_s=2), dict(relax=True, fuel="bigm")])
def test_mip_latex_follows_the_options_it_was_built_with(options, mip_loads):
    model = psm.build_powersplit_mip_model(mip_loads["p_trac_w"], mip_loads["p_ac_w"], mip_loads["plant"],
                                           soc0_pct=mip_loads["soc0_pct"], **options)
    _check_tags(model)
    tex = model.latex
    assert ("big-M" in tex) == (options.get("fuel") == "bigm")
    assert ("(continuous relaxation)" in tex) == bool(options.get("relax"))
    assert ("(\\mathtt{soc\\_cut},\\ \\text{plain})" in tex) == (options.get("soc_cuts") == "plain" or
                                                                  options.get("fuel") == "bigm")
    check_latex(export.to_latex(model, "powersplit_mip"))


def _check_tags(model):
    tagged = _tagged_names(model.latex)
    cons = {c.local_name for c in model.component_objects(pyo.Constraint, active=True, descend_into=True)}
    assert cons <= tagged, f"constraint families missing from the LaTeX: {sorted(cons - tagged)}"
    known = {c.local_name for ctype in (pyo.Var, pyo.Constraint, pyo.Expression, pyo.Objective)
             for c in model.component_objects(ctype, descend_into=True)}
    assert tagged <= known, f"LaTeX names that are not in the model: {sorted(tagged - known)}"
    # every variable is named in the formulation (as a decision, bounds or parameter tag)
    variables = {v.local_name for v in model.component_objects(pyo.Var, descend_into=True)}
    assert variables <= tagged, f"variables missing from the LaTeX: {sorted(variables - tagged)}"


def test_ac_latex_defines_the_power_and_cabin_right_hand_sides():
    for name in ("ac_scheduling", "ac_piloting", "example"):
        latex = registry.get(name).build().latex
        for defined in (r"P_{comp}(W_{bl},T_{cab},T_{amb},T_{evap}) = \frac{Q_e}{\mathrm{COP}}", r"P_{bl}(W_{bl}) = p_0",
                        r"f_{T_{cab}}:", r"T_{int,i+1} = T_{int,i} + \frac{\Delta}{C_{int}}", r"\eta_{AC}(V) = 1 + g"):
            assert defined in latex, (name, defined)


# ------------------------------------------------------------------------------------ Markdown
@pytest.mark.parametrize("name", registry.names())
def test_markdown_lists_every_variable_parameter_and_data_source(tmp_path, name):
    entry = registry.get(name)
    model = entry.build()
    md = export.export_model(model, "md", tmp_path / f"{name}.md", name).read_text()
    for ctype in (pyo.Var, pyo.Param, pyo.Constraint, pyo.Expression):
        for c in model.component_objects(ctype, active=True if ctype is pyo.Constraint else None, descend_into=True):
            assert f"`{c.name}`" in md, c.name
    assert entry.data_files
    for r in export.data_parameters(entry.data_files):
        assert f"| {r['file']} | {r['section']} | `{r['name']}` |" in md
    assert "## Scenario inputs" in md and entry.scenario[1:30] in md


def test_markdown_shows_bounds_per_index_range_and_the_ac_weights_provenance(tmp_path):
    md = export.export_model(registry.get("ac_scheduling").build(), "md", tmp_path / "s.md", "ac_scheduling").read_text()
    # node 0 is a parameter held by equal bounds, nodes 1..12 are decisions; the evaporator bounds hold from node 1
    assert "| `t_cab` | 1 | 30 | 30 | parameter (lb = ub) | 0 |" in md
    assert "| `t_cab` | 12 | — | — | decision | 1 … 12 |" in md
    assert "| `t_evap` | 12 | 0 | 12 | decision | 1 … 12 |" in md
    assert "| ac_mpc.yaml | ac_mpc | `b_ioch_wk` |" in md and "| ac_mpc.yaml | ac_mpc | `w_c_w_per_k2` |" in md
    # the speed preview enters as eta per step: its values are listed
    assert re.search(r"\| `eta` \| 0 … 11 \| 12 \| parameter \(lb = ub\) \| 1, 1, .*1\.2826", md)
    # builder arguments of the scenario
    assert "| `n_steps` | 12 |" in md and "| `dt_s` | 5.0 |" in md


def test_variable_runs_split_fixed_and_free_entries():
    m = pyo.ConcreteModel()
    m.x = pyo.Var(range(5), bounds=(0, 10))
    m.x[0].fix(3.0)
    m.x[4].setub(5.0)
    runs = export.variable_runs(m.x)
    assert [(r["index"], r["role"], r["ub"]) for r in runs] == [("0", "fixed", "10"), ("1 … 4", "decision", "5 … 10")]
