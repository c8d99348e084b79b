"""Parametric studies over many bridges: the design sizing (:mod:`sizing`), the study
definition, its cases, stages and run (:mod:`parametric`) and the results table
(:mod:`store`) with its lock (:mod:`lock`).
"""

from __future__ import annotations

from solver.studies.lock import LockHolder, ResultsLock, ResultsLockedError
from solver.studies.parametric import (
    REFERENCES,
    STAGES,
    BridgeVariant,
    EurocodeOptions,
    InteractionOptions,
    ParametricStudy,
    StudyCase,
    StudyProgress,
    StudyResult,
    bridge_grid,
    critical_train,
    default_results_path,
    execute_case,
    format_duration,
    load_results,
    run_study,
    summarise,
)
from solver.studies.sizing import (
    BAND_FLOOR,
    CRITERIA,
    DEFAULT_CRITERIA,
    SEARCHES,
    SizingError,
    SizingOptions,
    SizingResult,
    SizingStep,
    size_section,
)
from solver.studies.store import (
    STATUS_DONE,
    STATUS_FAILED,
    ResultsFileError,
    ResultsStore,
)

__all__ = [
    "BAND_FLOOR",
    "CRITERIA",
    "DEFAULT_CRITERIA",
    "REFERENCES",
    "SEARCHES",
    "STAGES",
    "STATUS_DONE",
    "STATUS_FAILED",
    "BridgeVariant",
    "EurocodeOptions",
    "InteractionOptions",
    "LockHolder",
    "ParametricStudy",
    "ResultsFileError",
    "ResultsLock",
    "ResultsLockedError",
    "ResultsStore",
    "SizingError",
    "SizingOptions",
    "SizingResult",
    "SizingStep",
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
    "size_section",
    "summarise",
]
