"""Python arguments as the library takes them: scenarios, --set overrides, tables."""

import json
import numbers
import os
from collections.abc import Mapping

import numpy as np


def source(scenario):
    """(text, is_text): a path names a scenario file; a dict is the scenario's YAML tree."""
    if isinstance(scenario, Mapping):
        return json.dumps(_plain(scenario, "scenario")), True
    if isinstance(scenario, (str, os.PathLike)):
        return os.fspath(scenario), False
    raise TypeError(
        "scenario: expected a file path or a dict of sections, got " + type(scenario).__name__
    )


def set_list(sets):
    """The --set texts of `sets`: a dict {"key.path": value} (nested dicts give key paths),
    a list of "key.path=value" strings, or None."""
    if sets is None:
        return []
    if isinstance(sets, Mapping):
        out = []
        _flatten("", sets, out)
        return out
    if isinstance(sets, (list, tuple)):
        for s in sets:
            if not isinstance(s, str):
                raise TypeError(
                    "set: a list holds 'key.path=value' strings, got " + type(s).__name__
                )
        return list(sets)
    raise TypeError(
        "set: expected a dict {'key.path': value} or a list of 'key.path=value' strings, got "
        + type(sets).__name__
    )


def _flatten(prefix, mapping, out):
    for key, value in mapping.items():
        if not isinstance(key, str):
            raise TypeError(f"set: keys are key paths (str), got {key!r}")
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, Mapping) and value:
            _flatten(path, value, out)
        else:
            out.append(f"{path}={_yaml(path, value)}")


def _yaml(path, value):
    """The value as the YAML text of a --set (what the command line would be given)."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, str):
        return value
    if value is None:
        return "null"
    if isinstance(value, (list, tuple, Mapping, np.ndarray)):
        return json.dumps(_plain(value, f"set[{path!r}]"))
    raise TypeError(
        f"set[{path!r}]: expected a bool, number, str, list or dict, got {type(value).__name__}"
    )


def _plain(value, where):
    """JSON-ready copy of a nested value (numpy scalars and arrays as Python numbers)."""
    if isinstance(value, Mapping):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise TypeError(f"{where}: keys are str, got {k!r}")
            out[k] = _plain(v, where)
        return out
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [_plain(v, where) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return float(value)
    if value is None or isinstance(value, str):
        return value
    raise TypeError(f"{where}: expected bools, numbers, str, lists and dicts, got {type(value).__name__}")


def csv_table(path, as_frame=None):
    """A plain CSV file (a header row; results.csv of a study) as a table: each column int if
    every value is, else float if every value is a number, else text."""
    import csv

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = (rows[0], rows[1:]) if rows else ([], [])
    columns = []
    for i, name in enumerate(header):
        cells = [r[i] if i < len(r) else "" for r in body]
        for kind, convert in (("int", int), ("real", float)):
            try:
                columns.append((name, kind, np.array([convert(c) for c in cells])))
                break
            except ValueError:
                continue
        else:
            columns.append((name, "text", cells))
    return table(columns, as_frame)


def have_pandas():
    try:
        import pandas  # noqa: F401
    except ImportError:
        return False
    return True


def table(columns, as_frame=None):
    """Columns [(name, kind, values)] as a numpy structured array, or a pandas DataFrame
    (as_frame True; None: when pandas is installed)."""
    arrays = []
    for name, kind, values in columns:
        if kind == "text":
            width = max((len(v) for v in values), default=1) or 1
            values = np.array(values, dtype=f"U{width}")
        arrays.append((name, np.asarray(values)))
    if as_frame is None:
        as_frame = have_pandas()
    if as_frame:
        import pandas

        return pandas.DataFrame({name: values for name, values in arrays})
    rows = len(arrays[0][1]) if arrays else 0
    out = np.empty(rows, dtype=[(name, values.dtype) for name, values in arrays])
    for name, values in arrays:
        out[name] = values
    return out
