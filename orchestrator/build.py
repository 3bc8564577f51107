"""Build the moorcosim FMUs with pythonfmu: ``moorcosim build-fmus --out DIR``.

Each FMU's ``resources/`` holds its slave script (named uniquely, because pythonfmu imports
it as a top-level module and two FMUs whose slaves share a name cannot live in one process)
and a copy of the whole ``moorcosim.fmus`` physics package under ``resources/moorcosim/``.
Every FMU bundles the same complete package, so whichever FMU a process loads first can
serve the imports of all the others.
"""
from __future__ import annotations

import shutil
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import moorcosim.fmus
from moorcosim.fmus.hull.interface import DEFAULT_STRIPS
from moorcosim.fmus.mooring_line.interface import DEFAULT_WATER_NODES
from moorcosim.fmus.waves.interface import DEFAULT_POINTS

PHYSICS_PACKAGE = Path(moorcosim.fmus.__file__).parent


@dataclass(frozen=True)
class FmuRecipe:
    """How to build one FMU: its slave script and the build-time arguments of its class."""

    name: str
    slave: Path
    build_args: dict
    options: dict  # FMI capability flags for pythonfmu's builder


def recipes(waves_points: int, line_water_nodes: int, line_node_outputs: int, hull_strips: int) -> list[FmuRecipe]:
    """The FMUs that exist so far."""
    return [
        FmuRecipe("Waves", PHYSICS_PACKAGE / "waves" / "waves_slave.py", {"n_points": waves_points}, {}),
        FmuRecipe("MooringLine", PHYSICS_PACKAGE / "mooring_line" / "mooring_line_slave.py",
                  {"water_nodes": line_water_nodes, "node_outputs": line_node_outputs},
                  {"canGetAndSetFMUstate": True}),
        FmuRecipe("Hull", PHYSICS_PACKAGE / "hull" / "hull_slave.py", {"n_strips": hull_strips},
                  {"canGetAndSetFMUstate": True}),
    ]


def _stage_package(staging: Path) -> Path:
    """Copy ``moorcosim.fmus`` (sources only) to ``staging/moorcosim/fmus``; return ``staging/moorcosim``."""
    target = staging / "moorcosim" / "fmus"
    shutil.copytree(PHYSICS_PACKAGE, target, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return target.parent


def build_fmus(out_dir: str | Path, waves_points: int = DEFAULT_POINTS, line_water_nodes: int = DEFAULT_WATER_NODES,
               line_node_outputs: int = 0, hull_strips: int = DEFAULT_STRIPS) -> list[Path]:
    """Build every FMU into ``out_dir``; return the paths of the ``.fmu`` files.

    ``waves_points``: query points of Waves.fmu (default 56: the hull's 40 water points and 4 water
    nodes on each of 4 lines, so one Waves.fmu serves the coupled spar); ``line_water_nodes``: top
    nodes of MooringLine.fmu that take water kinematics; ``line_node_outputs``: 0, or the number of
    node-position outputs of MooringLine.fmu (then it must equal n_elements + 1 at run time);
    ``hull_strips``: Morison strips of Hull.fmu (it has hull_strips + 1 water points).
    """
    from pythonfmu import FmuBuilder

    if not FmuBuilder.has_binary():
        # pythonfmu imported from an FMU's extracted resources (a bundled copy without binaries)
        raise RuntimeError(f"pythonfmu was imported from {Path(sys.modules['pythonfmu'].__file__).parent}, "
                           "which has no FMU binaries: build from a process that has not run an FMU, or with "
                           "`moorcosim build-fmus`")

    for name, value, low in (("waves_points", waves_points, 1), ("line_water_nodes", line_water_nodes, 0),
                             ("line_node_outputs", line_node_outputs, 0), ("hull_strips", hull_strips, 1)):
        if not isinstance(value, int) or value < low:
            raise ValueError(f"{name} = {value!r} is out of range: must be a whole number >= {low}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    built = []
    saved_path = list(sys.path)
    try:
        with tempfile.TemporaryDirectory(prefix="moorcosim_build_") as tmp:
            package = _stage_package(Path(tmp))
            for recipe in recipes(waves_points, line_water_nodes, line_node_outputs, hull_strips):
                # a slave module imported by a running FMU (from its extracted resources) would be
                # found by name instead of the package's own: forget it so the builder reads ours
                sys.modules.pop(recipe.slave.stem, None)
                fmu = FmuBuilder.build_FMU(
                    recipe.slave,
                    dest=out_dir / f"{recipe.name}.fmu",
                    project_files=[package],
                    newargs=recipe.build_args or None,
                    **recipe.options,
                )
                built.append(Path(fmu))
    finally:
        sys.path[:] = saved_path  # pythonfmu inserts the slave's folder into sys.path
    return built
