"""The plain-Python world model (docs/world-model.md): motion, radio contact, pictures, metrics.

Written independently of the ASP encodings so that the two can be compared:
:func:`evaluate` executes paths under a network model and measures them,
:func:`check_plan` verifies a plan document against its mission.
"""

from uavdsl.world.check import PlanCheck, PlanProblem, check_plan
from uavdsl.world.contact import (
    NETWORK_MODELS,
    AwareNetwork,
    NetworkModel,
    OptimisticNetwork,
    UnawareNetwork,
    contact_groups,
    linked_pairs,
    network_model,
)
from uavdsl.world.metrics import Evaluation, MetricsRecorder, StepState, evaluate

__all__ = [
    "NETWORK_MODELS",
    "AwareNetwork",
    "Evaluation",
    "MetricsRecorder",
    "NetworkModel",
    "OptimisticNetwork",
    "PlanCheck",
    "PlanProblem",
    "StepState",
    "UnawareNetwork",
    "check_plan",
    "contact_groups",
    "evaluate",
    "linked_pairs",
    "network_model",
]
