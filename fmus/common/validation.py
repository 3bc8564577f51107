"""Input checks that name the bad field, its value and the allowed range.

Every physics entry point checks its inputs with these helpers and raises
:class:`InputError`, so that a user sees ``Hs = -1 m is out of range: must be > 0``
instead of a NaN or a traceback from deep inside numpy.
"""
from __future__ import annotations

import math

import numpy as np


class InputError(ValueError):
    """A physical input outside its allowed range; the message names field, value and range."""

    def __init__(self, field: str, value, allowed: str, unit: str = "", index: tuple[int, ...] | None = None):
        self.field = field
        self.index = index  # position of the offending element when the input was an array
        self.value = value
        self.allowed = allowed
        self.unit = unit
        shown = _format_value(value)
        unit_txt = f" {unit}" if unit and unit != "1" else ""
        super().__init__(f"{field} = {shown}{unit_txt} is out of range: {allowed}")


def _format_value(value) -> str:
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.6g}"
    return str(value)


def _first_bad(name: str, values: np.ndarray, bad: np.ndarray) -> tuple[str, object, tuple | None]:
    """Name, value and index of the first element flagged in ``bad`` (``name[i]`` for arrays)."""
    if values.ndim == 0:
        return name, values.item(), None
    index = tuple(int(i) for i in np.argwhere(bad)[0])
    label = ",".join(str(i) for i in index)
    return f"{name}[{label}]", values[index].item(), index


def check_finite(name: str, value, unit: str = ""):
    """Return ``value`` (scalar or array) if every element is finite, else raise InputError."""
    if type(value) is float:  # fast path for the common scalar (called in time loops)
        if math.isfinite(value):
            return value
        raise InputError(name, value, "must be a finite number", unit, None)
    values = np.asarray(value, dtype=float)
    bad = ~np.isfinite(values)
    if np.any(bad):
        field, shown, index = _first_bad(name, values, bad)
        raise InputError(field, shown, "must be a finite number", unit, index)
    return value


def check_range(
    name: str,
    value,
    low: float | None = None,
    high: float | None = None,
    *,
    low_inclusive: bool = True,
    high_inclusive: bool = True,
    unit: str = "",
):
    """Return ``value`` if it is finite and within [low, high] (bounds optional, open or closed).

    Works element-wise on arrays and names the first offending element.
    """
    if type(value) is float and math.isfinite(value):  # fast path for the common scalar
        if ((low is None or (value >= low if low_inclusive else value > low))
                and (high is None or (value <= high if high_inclusive else value < high))):
            return value
    check_finite(name, value, unit)
    values = np.asarray(value, dtype=float)
    bad = np.zeros(values.shape, dtype=bool)
    if low is not None:
        bad |= values < low if low_inclusive else values <= low
    if high is not None:
        bad |= values > high if high_inclusive else values >= high
    if np.any(bad):
        field, shown, index = _first_bad(name, values, bad)
        raise InputError(field, shown, describe_range(low, high, low_inclusive, high_inclusive, unit), unit, index)
    return value


def check_positive(name: str, value, unit: str = ""):
    """Return ``value`` if it is finite and > 0, else raise InputError."""
    return check_range(name, value, 0.0, None, low_inclusive=False, unit=unit)


def check_integer(name: str, value, low: int | None = None, high: int | None = None) -> int:
    """Return ``value`` as int if it is a whole number within [low, high], else raise InputError."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        if not (isinstance(value, (float, np.floating)) and math.isfinite(value) and float(value).is_integer()):
            raise InputError(name, value, "must be a whole number")
    ivalue = int(value)
    if (low is not None and ivalue < low) or (high is not None and ivalue > high):
        raise InputError(name, ivalue, describe_range(low, high, True, True, ""))
    return ivalue


def describe_range(low, high, low_inclusive, high_inclusive, unit) -> str:
    """The allowed range of a value for error messages, e.g. 'must be > 0 m' or 'must be in [1, 20]'."""
    u = f" {unit}" if unit and unit != "1" else ""
    if low is not None and high is not None:
        left = "[" if low_inclusive else "("
        right = "]" if high_inclusive else ")"
        return f"must be in {left}{_format_value(low)}, {_format_value(high)}{right}{u}"
    if low is not None:
        op = ">=" if low_inclusive else ">"
        return f"must be {op} {_format_value(low)}{u}"
    if high is not None:
        op = "<=" if high_inclusive else "<"
        return f"must be {op} {_format_value(high)}{u}"
    return "must be a finite number"
