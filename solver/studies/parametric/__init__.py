"""Parametric studies: many bridges × trains × speeds × track qualities × realisations.

A :class:`ParametricStudy` spans bridge variants (section type × span × number of spans ×
section height, or "sized") and the analyses to run on each; :func:`run_study` expands it
into independent cases with stable ids, runs them on an executor
(:mod:`solver.executors`: serial, local processes, Dask) and stores every finished case at
once in the study's results table (:class:`solver.studies.store.ResultsStore`). Running the same
study again runs only what is missing.

A study has up to three stages, each a set of independent cases:

``sizing``
    One case per bridge variant without a height: the shallowest section that meets the
    EN 1990 A2 limits for HSLM A1–A10 (:func:`solver.studies.sizing.size_section`, report 3.1.1).
``eurocode``
    One case per bridge and train: the moving-force design check over the speed range
    (:func:`solver.moving_force.check.run_eurocode_check`).
``interaction``
    One case per bridge, speed, track quality, realisation and reference (the bridge itself,
    the same profile on plain track, the bridge with a smooth rail): one passage of the
    critical HSLM train (:func:`solver.interaction.passage.simulate`, report 3.1).

Later stages use earlier results (the sized height, the critical train), read back from the
results table, so a resumed study continues exactly where it stopped. Every case carries
everything it needs (the profile of realisation ``j`` is regenerated from the study seed), so
every executor gives the same numbers.
"""

from __future__ import annotations

from solver.studies.parametric.cases import StudyCase
from solver.studies.parametric.definition import (
    REFERENCES,
    STAGES,
    BridgeVariant,
    EurocodeOptions,
    InteractionOptions,
    ParametricStudy,
    bridge_grid,
)
from solver.studies.parametric.run import (
    StudyProgress,
    StudyResult,
    default_results_path,
    format_duration,
    run_study,
)
from solver.studies.parametric.stages import execute_case
from solver.studies.parametric.summary import critical_train, load_results, summarise

__all__ = [
    "REFERENCES",
    "STAGES",
    "BridgeVariant",
    "EurocodeOptions",
    "InteractionOptions",
    "ParametricStudy",
    "StudyCase",
    "StudyProgress",
    "StudyResult",
    "bridge_grid",
    "critical_train",
    "default_results_path",
    "execute_case",
    "format_duration",
    "load_results",
    "run_study",
    "summarise",
]
