"""One way to read a model's solution: :func:`solution_frame`.

A block declares what it exposes as ``{component name: column name}`` with the unit in the column
name (``SOLUTION_COLUMNS`` of :mod:`hevptm.formulations.blocks.cabin` and
:mod:`hevptm.formulations.blocks.powersplit`, ``SCHEDULING_COLUMNS`` of
:mod:`hevptm.formulations.ac_mpc`); :func:`solution_frame` reads those components of a solved
block into one table over the horizon's nodes, in the model's own (SI) units — a variable scaled
at the solver interface (:mod:`hevptm.solvers.scaling`) is read back unscaled.  The rows are the
indices of the components read, so with one over the horizon's nodes they are the nodes, and a
component over the horizon's steps (one fewer) has no value at the last node (NaN).
"""

from __future__ import annotations

from typing import Iterable, Mapping

import numpy as np
import pandas as pd
import pyomo.environ as pyo

from .scaling import factor

__all__ = ["solution_frame"]


def solution_frame(block, columns: Mapping[str, str], names: Iterable[str] | None = None,
                   dt_s: float = 1.0) -> pd.DataFrame:
    """The solution of ``block``'s exposed components on its horizon.

    Parameters
    ----------
    block : Pyomo block or model
        Solved; its components are indexed by the horizon's nodes or steps.
    columns : mapping
        ``{component name: column name}`` (the block's declaration, e.g.
        :data:`hevptm.formulations.blocks.cabin.SOLUTION_COLUMNS`).
    names : iterable of str, optional
        The components to read (default all of ``columns``), in the order of the columns.
    dt_s : float
        Step of the horizon [s].

    Returns
    -------
    pandas.DataFrame
        Index ``t_s`` (node ``k`` at ``k * dt_s`` [s]), one float column per component, unscaled;
        NaN where a component has no index (the last node of a step-indexed one).

    Raises
    ------
    KeyError
        ``block`` has no component of that name, or ``columns`` does not declare it.
    """
    model = block.model()
    data = {}
    for name in (columns if names is None else names):
        if name not in columns:
            raise KeyError(f"{block.name}: '{name}' is not among the exposed components {sorted(columns)}")
        comp = block.component(name)
        if comp is None:
            raise KeyError(f"{block.name} has no component '{name}'")
        keys = list(comp.keys())
        values = np.fromiter((pyo.value(comp[k]) / factor(model, comp[k]) for k in keys), float, len(keys))
        data[columns[name]] = pd.Series(values, index=keys)
    frame = pd.DataFrame(data)
    frame.index = pd.Index(frame.index.to_numpy(float) * dt_s, name="t_s")
    return frame
