"""Explanations of every prediction and decision, one record per planning step (paper, IV-C).

- `behaviours`: behaviours of an observed vehicle read from its history (BehaviourDetector).
- `records`: the numbers of a record: per goal (prior, r_hat, r_bar, posterior, paths), per root action.
- `wording`: number formatting, goals and lanes in words.
- `vehicle_text`: the sentences about an observed vehicle (VehicleNarrator).
- `ego_text`: the sentences about the ego's choice and its alternatives.
- `explainer`: one record per planning step from the PlanningReport (Explainer).
- `files`: explanations.jsonl / explanations.md (ExplanationWriter, a run hook), reading them back.

Every number in a text is formatted from the recognition/MCTS values of that step.
"""

from igp2_sumo.experiments.explanations.behaviours import Behaviour, BehaviourDetector, BehaviourParams
from igp2_sumo.experiments.explanations.explainer import Explainer
from igp2_sumo.experiments.explanations.files import (JSONL_NAME, MD_NAME, ExplanationError, ExplanationWriter,
                                                       load_explanations, nearest_record, render_document,
                                                       render_markdown, render_text)
from igp2_sumo.experiments.explanations.records import goal_numbers
from igp2_sumo.experiments.explanations.wording import goal_action_phrase

__all__ = ["Behaviour", "BehaviourDetector", "BehaviourParams", "ExplanationError", "ExplanationWriter", "Explainer",
           "JSONL_NAME", "MD_NAME", "goal_action_phrase", "goal_numbers", "load_explanations", "nearest_record",
           "render_document", "render_markdown", "render_text"]
