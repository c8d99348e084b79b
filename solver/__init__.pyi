from .design.service import DesignCase, DesignResult, InteractionRequest, run_design
from .interaction.passage import reduce_structure, simulate
from .interaction.settings import InteractionSettings
from .interaction.study import InteractionStudy, run_interaction_study
from .interaction.track import SlabTrack, build_structure
from .interaction.vehicle import hslm_a_vehicle
from .model.bridge import Bridge
from .model.real_trains import real_train
from .model.sections import report_section
from .model.trains import hslm_a, hslm_a_all, trains_by_name, user_train
from .moving_force.check import EurocodeCheckInput, EurocodeCheckResult, run_eurocode_check
from .moving_force.modal import compute_modes

__all__ = [
    "Bridge",
    "DesignCase",
    "DesignResult",
    "EurocodeCheckInput",
    "EurocodeCheckResult",
    "InteractionRequest",
    "InteractionSettings",
    "InteractionStudy",
    "SlabTrack",
    "build_structure",
    "compute_modes",
    "hslm_a",
    "hslm_a_all",
    "hslm_a_vehicle",
    "real_train",
    "reduce_structure",
    "report_section",
    "run_design",
    "run_eurocode_check",
    "run_interaction_study",
    "simulate",
    "trains_by_name",
    "user_train",
]
