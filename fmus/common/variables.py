"""Variable tables: the single source of an FMU's interface.

One :class:`VariableTable` per FMU lists every variable with its name, causality, type,
unit, description and default. The pythonfmu slave registers its variables from it, the
model description takes its units from it, and the README's variable tables are generated
from it (:func:`markdown_table`). This module never imports pythonfmu.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Iterator, Union

from .units import check_unit

Scalar = Union[float, int, bool, str]

CAUSALITIES = ("parameter", "input", "output", "local")
TYPES = {"Real": float, "Integer": int, "Boolean": bool, "String": str}


@dataclass(frozen=True)
class Variable:
    """One FMU variable.

    ``unit`` is required for Reals (use ``"1"`` for dimensionless) and must be empty for the
    other types. ``default`` is the start value: the FMU runs standalone with it.
    """

    name: str
    causality: str
    type: str
    unit: str
    description: str
    default: Scalar
    variability: str = ""  # derived when empty: parameters "fixed", others "continuous"/"discrete"

    def __post_init__(self):
        if self.causality not in CAUSALITIES:
            raise ValueError(f"{self.name}: causality {self.causality!r} is not one of {CAUSALITIES}")
        if self.type not in TYPES:
            raise ValueError(f"{self.name}: type {self.type!r} is not one of {tuple(TYPES)}")
        if not self.description.strip():
            raise ValueError(f"{self.name}: every variable needs a description")
        if self.type == "Real":
            check_unit(self.unit)
        elif self.unit:
            raise ValueError(f"{self.name}: only Real variables carry a unit")
        if not self.variability:
            if self.causality == "parameter":
                variability = "fixed"
            elif self.type == "Real":
                variability = "continuous"
            else:
                variability = "discrete"
            object.__setattr__(self, "variability", variability)
        object.__setattr__(self, "default", TYPES[self.type](self.default))


def real(name, causality, unit, description, default=0.0, **kw) -> Variable:
    """Shorthand for a Real :class:`Variable`."""
    return Variable(name, causality, "Real", unit, description, default, **kw)


def real_family(stem, n, causality, unit, description, default=0.0) -> list[Variable]:
    """The Real variables ``stem[1]`` .. ``stem[n]`` (an indexed family: query points, strips, nodes),
    all alike; their value references are contiguous in a table."""
    return [real(f"{stem}[{i}]", causality, unit, description, default) for i in range(1, n + 1)]


def integer(name, causality, description, default=0, **kw) -> Variable:
    """Shorthand for an Integer :class:`Variable`."""
    return Variable(name, causality, "Integer", "", description, default, **kw)


def boolean(name, causality, description, default=False, **kw) -> Variable:
    """Shorthand for a Boolean :class:`Variable`."""
    return Variable(name, causality, "Boolean", "", description, default, **kw)


def string(name, causality, description, default="", **kw) -> Variable:
    """Shorthand for a String :class:`Variable`."""
    return Variable(name, causality, "String", "", description, default, **kw)


@dataclass(frozen=True)
class VariableTable:
    """The ordered variables of one FMU; the position in the table is the value reference."""

    fmu_name: str
    description: str
    variables: tuple[Variable, ...] = field(default_factory=tuple)

    def __post_init__(self):
        names = [v.name for v in self.variables]
        duplicates = sorted({n for n in names if names.count(n) > 1})
        if duplicates:
            raise ValueError(f"{self.fmu_name}: duplicate variable names {duplicates}")

    def __iter__(self) -> Iterator[Variable]:
        return iter(self.variables)

    def __len__(self) -> int:
        return len(self.variables)

    def index(self, name: str) -> int:
        """Value reference (position) of the variable ``name``."""
        for i, v in enumerate(self.variables):
            if v.name == name:
                return i
        raise KeyError(f"{self.fmu_name} has no variable {name!r}")

    def indices(self, names: Iterable[str]) -> list[int]:
        """Value references of several variables, in the order given."""
        return [self.index(n) for n in names]

    def select(self, causality: str) -> list[Variable]:
        """The variables of one causality, in table order."""
        return [v for v in self.variables if v.causality == causality]


def _shown(v: Variable) -> str:
    return f"{v.default!r}" if v.type == "String" else f"{v.default}"


def markdown_table(table: VariableTable) -> str:
    """The table as Markdown (name, causality, type, unit, default, description).

    Indexed families such as ``query_x[1] ... query_x[40]`` are shown as one row
    ``query_x[i]`` with i running over the family.
    """
    rows: list[tuple[str, ...]] = []
    seen: dict[str, int] = {}
    for v in table:
        stem, bracket, rest = v.name.partition("[")
        if bracket:
            key = stem + "[i]" + rest.partition("]")[2]
            if key in seen:
                continue
            members = [w for w in table if w.name.partition("[")[0] == stem
                       and w.name.partition("]")[2] == rest.partition("]")[2]]
            seen[key] = len(members)
            index = rest.partition("]")[0]
            if "," in index:   # a matrix family, e.g. added_stiffness[i,j]: its rows and columns
                rows_n = len({w.name.partition("[")[2].split(",")[0] for w in members})
                cols_n = len(members) // max(rows_n, 1)
                name = f"`{stem}[i,j]{rest.partition(']')[2]}` (i = 1..{rows_n}, j = 1..{cols_n})"
            else:
                name = f"`{key}` (i = 1..{len(members)})"
            defaults = [_shown(w) for w in members]
            default = defaults[0] if len(set(defaults)) == 1 else f"{defaults[0]} .. {defaults[-1]}"
        else:
            name = f"`{v.name}`"
            default = _shown(v)
        rows.append((name, v.causality, v.type, v.unit or "-", default, v.description))
    header = ("name", "causality", "type", "unit", "default", "description")
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)
