"""The README's result tables against ``numbers.json`` (:mod:`hevptm.studies.reproduce`).

A table of the README is *marked* by an HTML comment on the line before it that says which figure
of ``numbers.json`` each cell prints::

    <!-- numbers: key baseline.{row}.{col}; rows udds-eq3 hwfet-eq3; cols - fuel_g soc_end_pct - -->
    | cycle | fuel [g] | SOC end [%] | note |
    |---|---|---|---|
    | UDDS | 353.0 | 59.87 | ... |
    | HWFET | 437.8 | 59.97 | ... |

``key`` is the template of a figure's key (``{col}`` is replaced by the column's name, then ``{row}``
by the row's, also inside a column's name), ``rows`` names the table's body rows in order and
``cols`` its columns; ``-`` leaves a row or column unchecked, and
``a/b/c`` matches the numbers of one cell in order (``24.3 [21.4, 27.2]`` is ``mean/lo/hi``,
``2.60 → 0.40`` is ``twin/eco``).  A printed number agrees with its figure when they differ by at
most half a unit of its last printed digit (``59.87`` holds 59.865–59.875).  A blank cell says
that there is no such figure: it agrees when ``numbers.json`` has none; so does a dash standing
alone among a cell's numbers (``—`` or ``–``: ``+0.09 / — / -0.54`` is three figures, the second
absent).  A column's name may end in ``:N`` or ``:+N`` (``mean_saving_pct:1``): the decimals (and a
plus sign) the rewrite prints a figure with where the cell holds a dash and no other row a number, so
that a table of dashes is filled by the first run that has its figures.  Markers inside fenced code
blocks are examples, not marks.

A key names its run in its first two parts (``<study>.<run>.…``).  Given the runs a
``numbers.json`` holds (its ``runs``), the figures of other runs are *pending*: not checked, not
rewritten, and listed by :func:`pending` — a table of a run that the last full run did not make
yet keeps the figures of the run its text names.

:func:`check` lists every disagreement (and every marked key ``numbers.json`` lacks);
:func:`rewrite` prints the figures into the marked cells at the precision already printed (a dash
whose figure exists takes the precision of the same column's numbers in the table's other rows), so
after a new full run ``python -m hevptm.studies.reproduce_readme README.md DIR/numbers.json
--rewrite`` updates every marked table; ``tests/test_reproduce_readme.py`` checks the README against
the committed numbers of the last full run, ``data/reproduce/numbers-full.json``.  Given a reproduce
run directory instead of a ``numbers.json`` (``... README.md DIR --write-numbers FILE``), the
figures are read again from the run's files by the present extractors
(:func:`renumber`), so keys added to an extractor after the run was made
are filled without running it again.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

from . import io, reproduce, rundir

__all__ = ["MarkedTable", "MarkError", "marked_tables", "check", "marked_keys", "pending", "rewrite", "load_numbers",
           "renumber", "main"]

_MARK = re.compile(r"^\s*<!--\s*numbers:\s*(.*?)\s*-->\s*$")
#: A printed number: optional sign (ASCII or Unicode minus), digits, decimals, exponent.
_NUMBER = re.compile(r"(?<![\w.])([+\-−]?)(\d+(?:\.\d+)?)(?:[eE]([+\-−]?\d+))?(?![\w.])")
#: A cell's figures in order: printed numbers (as ``_NUMBER``) and dashes standing alone (no figure).
_TOKEN = re.compile(_NUMBER.pattern + r"|(?<![\w.])(?P<dash>[—–])(?![\w.])")
#: A column's name of a figure: its key part, and optionally ``:N`` / ``:+N`` decimals (signed).
_SUB = re.compile(r"^(?P<name>[^:]+)(?::(?P<plus>\+)?(?P<decimals>\d+))?$")


class MarkError(ValueError):
    """A marker or its table is malformed (naming the README line)."""


@dataclass(frozen=True)
class MarkedTable:
    """A marked table: its marker's line (1-based), key template, row and column names, and the
    line numbers (0-based) of its body rows."""

    line: int
    key: str
    rows: tuple
    cols: tuple
    body: tuple


def _cells(line: str) -> list[str]:
    s = line.strip()
    if s.startswith("|"):
        s = s[1:]
    if s.endswith("|"):
        s = s[:-1]
    return s.split("|")


def marked_tables(text: str) -> list[MarkedTable]:
    """Every marked table of ``text`` (see the module docstring).

    Raises
    ------
    MarkError
        A marker without ``key``, ``rows`` or ``cols``, not followed by a table, or whose row or
        column count differs from its table's.
    """
    lines = text.splitlines()
    out = []
    fenced = False
    for i, line in enumerate(lines):
        if line.lstrip().startswith("```"):
            fenced = not fenced
        m = None if fenced else _MARK.match(line)
        if not m:
            continue
        fields = {}
        for part in m.group(1).split(";"):
            words = part.split()
            if words:
                fields[words[0]] = words[1:]
        where = f"README line {i + 1}"
        if set(fields) != {"key", "rows", "cols"} or len(fields["key"]) != 1:
            raise MarkError(f"{where}: a numbers marker needs `key TEMPLATE; rows NAMES...; cols NAMES...`, got "
                            f"{m.group(1)!r}")
        j = i + 1
        while j < len(lines) and not lines[j].strip():
            j += 1
        table = []
        while j < len(lines) and lines[j].lstrip().startswith("|"):
            table.append(j)
            j += 1
        if len(table) < 3:
            raise MarkError(f"{where}: the marker is not followed by a table (a header, a separator and rows)")
        body = tuple(table[2:])
        ncols = len(_cells(lines[table[0]]))
        if len(fields["cols"]) != ncols:
            raise MarkError(f"{where}: cols names {len(fields['cols'])} columns, the table has {ncols}")
        if len(fields["rows"]) != len(body):
            raise MarkError(f"{where}: rows names {len(fields['rows'])} rows, the table has {len(body)}")
        out.append(MarkedTable(i + 1, fields["key"][0], tuple(fields["rows"]), tuple(fields["cols"]), body))
    return out


def _value(sign: str, digits: str, exp: str | None) -> tuple[float, float]:
    """The printed value and half a unit of its last digit."""
    decimals = len(digits.split(".")[1]) if "." in digits else 0
    e = int(exp.replace("−", "-")) if exp else 0
    v = float(digits) * 10.0 ** e * (-1.0 if sign in ("-", "−") else 1.0)
    return v, 0.5 * 10.0 ** (e - decimals)


def _run_of(key: str) -> str:
    """The run (``study/run``) a key names in its first two parts."""
    return "/".join(key.split(".")[:2])


def _figures(table: MarkedTable, lines: list[str], runs=None):
    """``(line, cell index, token, key, decimals)`` of every checked figure of ``table``: ``token`` is
    the match of a printed number or of a lone dash, None for a blank cell (a key per name of its
    column) or for a cell whose count of figures is not its column's (``key`` is then the message);
    ``decimals`` is the column name's ``:N`` (``(N, plus sign)``) or None.  With ``runs`` (``study/run``
    names), the figures of other runs are left out (:func:`pending`)."""
    for row, ln in zip(table.rows, table.body):
        if row == "-":
            continue
        cells = _cells(lines[ln])
        for c, (col, cell) in enumerate(zip(table.cols, cells)):
            if col == "-":
                continue
            subs = [_SUB.match(sub) for sub in col.split("/")]
            if not all(subs):
                raise MarkError(f"README line {ln + 1}: column {col!r}: a name is KEY or KEY:N or KEY:+N")
            keys = [None if m["name"] == "-" else table.key.replace("{col}", m["name"]).replace("{row}", row)
                    for m in subs]
            fmts = [(int(m["decimals"]), bool(m["plus"])) if m["decimals"] else None for m in subs]
            if runs is not None and not any(k is not None and _run_of(k) in runs for k in keys):
                continue
            found = list(_TOKEN.finditer(cell))
            if not cell.strip():  # no figure printed: there must be none
                for key, fmt in zip(keys, fmts):
                    if key is not None:
                        yield ln, c, None, key, fmt
                continue
            if len(found) != len(subs):
                yield ln, c, None, f"{len(subs)} numbers ({col}) expected, {len(found)} printed: {cell.strip()!r}", None
                continue
            for mm, key, fmt in zip(found, keys, fmts):
                if key is not None:
                    yield ln, c, mm, key, fmt


def _measured(runs) -> set | None:
    return None if runs is None else {str(r) for r in runs}


def check(text: str, numbers: dict, runs=None) -> list[str]:
    """The disagreements between the marked tables of ``text`` and ``numbers`` (key → value), one line
    each: a key ``numbers`` lacks, a cell whose numbers do not match its column's names, a printed
    figure that differs from its value by more than half a unit of its last digit, a blank or a dash
    where ``numbers`` has a figure.  With ``runs`` (the ``study/run`` names a ``numbers.json`` holds),
    only the figures of those runs are checked (the others are :func:`pending`)."""
    lines = text.splitlines()
    problems = []
    for t in marked_tables(text):
        for ln, c, mm, key, _ in _figures(t, lines, _measured(runs)):
            if mm is None or mm.group("dash"):
                if mm is not None or not _cells(lines[ln])[c].strip():  # no figure printed: there must be none
                    if numbers.get(key) is not None:
                        what = "blank" if mm is None else f"printed {mm.group(0)}"
                        problems.append(f"README line {ln + 1}: {key} is {what}, numbers.json "
                                        f"{float(numbers[key]):.10g}")
                else:
                    problems.append(f"README line {ln + 1}: {key}")
                continue
            if key not in numbers or numbers[key] is None:
                problems.append(f"README line {ln + 1}: {key} is not in numbers.json")
                continue
            printed, half = _value(*mm.groups()[:3])
            actual = float(numbers[key])
            if not math.isfinite(actual) or abs(printed - actual) > half * (1 + 1e-9) + 1e-12:
                problems.append(f"README line {ln + 1}: {key} printed {mm.group(0)}, numbers.json {actual:.10g}")
    return problems


def marked_keys(text: str) -> list[tuple[int, str, bool]]:
    """``(README line, key, expected)`` of every figure the marked tables name, pending or not:
    ``expected`` is True for a printed number and for a figure whose column names its decimals
    (``:N``, a dash to be filled), False for a blank cell or another lone dash (a figure that may be
    absent)."""
    lines = text.splitlines()
    return [(ln + 1, key, fmt is not None or (mm is not None and not mm.group("dash")))
            for t in marked_tables(text) for ln, _, mm, key, fmt in _figures(t, lines) if " " not in key]


def pending(text: str, runs) -> dict[str, int]:
    """``{study/run: count}`` of the marked figures of runs not in ``runs`` (left as printed)."""
    lines = text.splitlines()
    measured = _measured(runs)
    out: dict[str, int] = {}
    for t in marked_tables(text):
        for _, _, _, key, _ in _figures(t, lines):
            if " " not in key and _run_of(key) not in measured:
                out[_run_of(key)] = out.get(_run_of(key), 0) + 1
    return dict(sorted(out.items()))


def _format_decimals(value: float, decimals: int, plus: bool) -> str:
    body = f"{abs(value):.{decimals}f}"
    if value < 0 and float(body) != 0:
        return "-" + body
    return ("+" if plus else "") + body


def _format_like(mm: re.Match, value: float) -> str:
    sign, digits, exp = mm.groups()[:3]
    decimals = len(digits.split(".")[1]) if "." in digits else 0
    if exp:
        e = int(exp.replace("−", "-"))
        body = f"{abs(value) / 10.0 ** e:.{decimals}f}e{exp}"
    else:
        body = f"{abs(value):.{decimals}f}"
    if value < 0 and float(body.split("e")[0]) != 0:
        return ("−" if sign == "−" else "-") + body
    return ("+" if sign == "+" else "") + body


def rewrite(text: str, numbers: dict, runs=None) -> str:
    """``text`` with every checked figure of the marked tables printed from ``numbers`` at the
    precision already printed (keys ``numbers`` lacks are left as they are; with ``runs``, so are the
    figures of other runs).  A lone dash whose figure exists is printed like the first number of the
    same column and position in the table's other rows, or at the decimals its column names
    (``:N``, ``:+N``; left as it is without either)."""
    lines = text.splitlines(keepends=True)
    plain = [ln.rstrip("\n") for ln in lines]
    edits: dict[int, list] = {}
    for t in marked_tables(text):
        figs = [f for f in _figures(t, plain, _measured(runs)) if f[2] is not None]
        # the place of each figure: (cell index, its position among the cell's figures)
        place = {id(mm): (c, sum(1 for g in figs if g[:2] == (ln, c) and g[2].start() < mm.start()))
                 for ln, c, mm, _, _ in figs}
        like = {}  # place -> the first printed number there in the table
        for ln, c, mm, key, _ in figs:
            if not mm.group("dash"):
                like.setdefault(place[id(mm)], mm)
        for ln, c, mm, key, fmt in figs:
            if numbers.get(key) is None:
                continue
            v = float(numbers[key])
            model = like.get(place[id(mm)]) if mm.group("dash") else mm
            if model is not None:
                edits.setdefault(ln, []).append((c, mm, _format_like(model, v)))
            elif fmt is not None:
                edits.setdefault(ln, []).append((c, mm, _format_decimals(v, *fmt)))
    for ln, es in edits.items():
        cells = _cells(plain[ln])
        for c in sorted({c for c, _, _ in es}):
            cell = cells[c]
            for _, mm, new in sorted((e for e in es if e[0] == c), key=lambda e: -e[1].start()):
                cell = cell[:mm.start()] + new + cell[mm.end():]
            cells[c] = cell
        lead = plain[ln][:len(plain[ln]) - len(plain[ln].lstrip())]
        lines[ln] = lead + "|" + "|".join(cells) + "|" + ("\n" if lines[ln].endswith("\n") else "")
    return "".join(lines)


def load_numbers(path: str | Path) -> dict:
    """A ``numbers.json`` written by ``hevptm reproduce`` (``{"profile", "runs", "missing",
    "numbers"}``); a bare mapping of keys to figures is taken as its ``numbers``, with no ``runs``."""
    doc = json.loads(Path(path).read_text(encoding="utf-8"))
    return doc if isinstance(doc, dict) and "numbers" in doc else {"numbers": doc}


def renumber(out: Path, profile: str | None = None, profiles: str | Path | None = None) -> dict:
    """The ``numbers.json`` of the reproduce run directory ``out``, its figures read again from its
    runs' files by the present extractors (:func:`hevptm.studies.reproduce.registry`): keys added to
    an extractor since the run are filled, the run is not repeated.  ``profile`` defaults to the
    run's own (``.hevptm/run.json``).  Every figure a run recorded (``units/<study>/<run>.json``) must
    come out the same: a run whose files give another value was changed after it finished.

    Raises
    ------
    ReproduceError
        ``out`` is not a reproduce run directory, or a run's files no longer give its recorded figures.
    """
    out = Path(out)
    try:
        marker = io.read_json(out / rundir.META_DIR / "run.json", "run marker")
    except FileNotFoundError:
        raise reproduce.ReproduceError(f"{out}: not a run directory of hevptm reproduce (no "
                                       f"{rundir.META_DIR}/run.json)") from None
    if marker.get("command") != reproduce.Config.COMMAND:
        raise reproduce.ReproduceError(f"{out}: a run directory of `hevptm {marker.get('command')}`, not of "
                                       "hevptm reproduce")
    profile = profile or (marker.get("arguments") or {}).get("profile")
    runs = reproduce.load_profiles(profiles).get(profile, [])
    if not runs:
        raise reproduce.ReproduceError(f"{out}: profile {profile!r} has no runs in the profiles file")
    studies = reproduce.registry()
    records, missing = {}, []
    for r in runs:
        try:
            recorded = io.read_json(out / "units" / f"{r.unit}.json", "reproduce unit")["numbers"]
        except FileNotFoundError:
            missing.append(r.unit)
            continue
        numbers = dict(studies[r.study].extract(out / r.unit))
        changed = [k for k, v in recorded.items() if numbers.get(k) != v]
        if changed:
            raise reproduce.ReproduceError(f"{out / r.unit}: its files give other figures than it recorded "
                                           f"({', '.join(changed[:3])}{', ...' if len(changed) > 3 else ''}); "
                                           "re-run it")
        records[r.unit] = {"numbers": numbers}
    return {"profile": profile, "runs": sorted(records), "missing": missing, "numbers": reproduce.numbers_of(records)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="Check (or --rewrite) the README's marked tables against numbers.json.")
    p.add_argument("readme")
    p.add_argument("numbers", help="a numbers.json of hevptm reproduce, or a reproduce run directory (its figures "
                                   "read again from its runs' files by the present extractors)")
    p.add_argument("--rewrite", action="store_true", help="print the figures into the marked cells")
    p.add_argument("--write-numbers", metavar="FILE", default=None,
                   help="with a run directory: write the figures read again from it as a numbers.json")
    a = p.parse_args(argv)
    if Path(a.numbers).is_dir():
        try:
            doc = renumber(Path(a.numbers))
        except (reproduce.ReproduceError, io.ResultFileError, FileNotFoundError) as exc:
            print(f"reproduce_readme: {exc}", file=sys.stderr)
            return 2
        if a.write_numbers:
            io.write_json(Path(a.write_numbers), doc)
    elif a.write_numbers:
        p.error("--write-numbers needs a reproduce run directory, not a numbers.json")
    else:
        doc = load_numbers(a.numbers)
    numbers, runs = doc["numbers"], doc.get("runs")
    text = Path(a.readme).read_text(encoding="utf-8")
    if a.rewrite:
        io.atomic_write_text(Path(a.readme), rewrite(text, numbers, runs))
        text = Path(a.readme).read_text(encoding="utf-8")
    problems = check(text, numbers, runs)
    for line in problems:
        print(line)
    n = sum(1 for t in marked_tables(text))
    left = pending(text, runs) if runs is not None else {}
    if left:
        print("pending (runs not in numbers.json, figures left as printed): " +
              ", ".join(f"{r} ({k})" for r, k in left.items()), file=sys.stderr)
    print(f"{n} marked tables, {len(problems)} disagreements", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
