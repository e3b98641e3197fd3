"""Elementary functions that work on floats, NumPy arrays and Pyomo expressions alike.

The physics modules call these instead of ``numpy`` or ``pyomo.environ`` directly, so that one
definition of each equation serves both the plant simulator (NumPy) and the algebraic models
(Pyomo).
"""

from __future__ import annotations

import numbers

import numpy as np
import pyomo.environ as pyo


def is_numeric(x) -> bool:
    """True for Python numbers and NumPy scalars/arrays; False for Pyomo components/expressions."""
    return isinstance(x, (numbers.Number, np.ndarray, np.generic))


def exp(x):
    """``e**x`` for numbers, arrays or Pyomo expressions."""
    return np.exp(x) if is_numeric(x) else pyo.exp(x)


def sqrt(x):
    """Square root for numbers, arrays or Pyomo expressions."""
    return np.sqrt(x) if is_numeric(x) else pyo.sqrt(x)


def smooth_pos(x, eps: float):
    """Smooth positive part, ``(x + sqrt(x^2 + eps^2)) / 2``; tends to ``max(x, 0)`` as eps -> 0.

    Used where a model needs a differentiable ``max(x, 0)`` (Pyomo), with ``eps`` in the unit of x.
    """
    return 0.5 * (x + sqrt(x * x + eps * eps))
