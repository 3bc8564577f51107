"""Readers and writers of other codes' input files (the MoorDyn v2 input file: :mod:`.moordyn_file`)."""
from .moordyn_file import (
    MoorDynBody,
    MoorDynFileError,
    MoorDynFileWarning,
    MoorDynInput,
    MoorDynLine,
    MoorDynLineType,
    MoorDynMooringLine,
    MoorDynPoint,
    MoorDynRod,
    MoorDynRodType,
    line_compositions,
    parse_moordyn,
    read_moordyn,
    write_moordyn,
)

__all__ = [
    "MoorDynBody",
    "MoorDynFileError",
    "MoorDynFileWarning",
    "MoorDynInput",
    "MoorDynLine",
    "MoorDynLineType",
    "MoorDynMooringLine",
    "MoorDynPoint",
    "MoorDynRod",
    "MoorDynRodType",
    "line_compositions",
    "parse_moordyn",
    "read_moordyn",
    "write_moordyn",
]
