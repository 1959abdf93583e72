"""Rows of JSON objects -> columns of NumPy arrays (rdfl.read_sweep)."""
import numbers

import numpy as np


def _is_number(v):
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


def rows_to_columns(rows):
    """Columns in first-seen order. A column whose values are all numbers (or missing) is
    float64 with NaN for missing; all bools -> bool; anything else an object array (None
    for missing) holding the values themselves (str, list, dict)."""
    names = []
    for row in rows:
        for key in row:
            if key not in names:
                names.append(key)
    columns = {}
    for name in names:
        values = [row.get(name) for row in rows]
        present = [v for v in values if v is not None]
        if present and all(_is_number(v) for v in present):
            columns[name] = np.array([np.nan if v is None else float(v) for v in values], dtype=np.float64)
        elif present and len(present) == len(values) and all(isinstance(v, bool) for v in present):
            columns[name] = np.array(values, dtype=bool)
        else:
            column = np.empty(len(values), dtype=object)
            for i, v in enumerate(values):  # element-wise: a list of lists must stay a list per row
                column[i] = v
            columns[name] = column
    return columns
