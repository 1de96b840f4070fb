"""A traced function over the rows of an array (contact.vectorised).

Reference: the traced float function itself, called row by row (a second evaluation of the
same statements on Python floats). The IEEE-exact operations give the same floats; numpy's
transcendental functions may differ from :mod:`math` in the last bit, hence 1e-15.
"""

from __future__ import annotations

import numpy as np
import pytest

from contact import vectorised
from contact.compiled import compile_law
from contact.vectorised import row_function, vectorise_source


def _law(x, y, ops):
    """Every operation a traced law has: branches (one nested, one whose other side is a
    square root of a negative number), min / max, the math functions."""
    r = ops.hypot(x, y)
    inner = ops.select(x > 0.5, lambda: ops.sqrt(x - 0.5),
                       lambda: ops.select(y > 1.0, lambda: -y, lambda: x * y))
    clipped = ops.min(ops.max(x - y, -0.3), 0.4)
    loaded = ops.if_loaded(x - 0.2, lambda: ops.exp(-x) * ops.sin(y) + ops.cos(x), 0.0)
    return (r, inner, clipped, loaded, ops.atan(x / y), ops.tanh(y - x), ops.abs(x - 1.0),
            ops.power(x * x + 0.1, 1.5), 2.0)


def _fn():
    return compile_law(_law, ("x", "y"))


def _per_row(fn, inputs):
    return np.array([fn(*row) for row in inputs.tolist()], dtype=float)


def test_rows_equal_the_function_called_per_row():
    fn = _fn()
    inputs = np.random.default_rng(11).uniform(-0.5, 2.0, (500, 2))
    inputs[::7, 1] = 1.5  # the nested branch's other side too
    reference = _per_row(fn, inputs)
    values = row_function(fn)(inputs)
    assert values.shape == reference.shape == (500, 9)
    assert np.isfinite(values).all()  # the branches not chosen leave no NaN behind
    scale = np.abs(reference).max(axis=0)
    assert (np.abs(values - reference) <= 1.0e-15 * scale).all()
    # the IEEE-exact operations: bit for bit (the sqrt branch, min/max, abs, the constant)
    for column in (1, 2, 6, 8):
        assert np.array_equal(values[:, column], reference[:, column])
    assert np.all(values[:, 8] == 2.0)  # a constant output fills every row


def test_rows_do_not_depend_on_the_block_size(monkeypatch):
    """Each row is computed alone: blocks of 7 rows give the floats of one block."""
    fn = _fn()
    inputs = np.random.default_rng(2).uniform(-0.5, 2.0, (45, 2))
    whole = row_function(fn)(inputs)
    monkeypatch.setattr(vectorised, "BLOCK_ROWS", 7)
    assert np.array_equal(row_function(fn)(inputs), whole)


def test_no_rows_give_an_empty_table_with_the_outputs_columns():
    assert row_function(_fn())(np.empty((0, 2))).shape == (0, 9)


def test_what_a_traced_function_does_not_have_is_refused():
    with pytest.raises(ValueError, match="chained comparison"):
        vectorise_source("def traced(x):\n    t1 = 0.0 < x < 1.0\n    return (t1,)\n")
    with pytest.raises(ValueError, match="'and' / 'or'"):
        vectorise_source("def traced(x):\n    t1 = x > 0.0 and x < 1.0\n    return (t1,)\n")
    with pytest.raises(ValueError, match="math.floor"):
        vectorise_source("def traced(x):\n    t1 = _m.floor(x)\n    return (t1,)\n")
    with pytest.raises(ValueError, match="not of a traced function"):
        vectorise_source("def traced(x):\n    for k in range(3):\n        x = x + 1.0\n"
                         "    return (x,)\n")
    with pytest.raises(ValueError, match="no traced source"):
        row_function(lambda x: (x,))
