"""Plans for the bridge from the workbench's own planner (workbench/dialogue/request.py).

The world's names are words (world_words.rules_for), as in ``kejia plan``; nothing is
planned here.
"""

from __future__ import annotations

from collections.abc import Sequence

from kejia.kb.world import World
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.dialogue.outcomes import RequestOutcome
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.world_words import rules_for


def plan_task(world: World, task: str, teach: Sequence[str] = (), max_steps: int = 30,
              time_limit: float = 10.0) -> RequestOutcome:
    """The planner's outcome for `task` in `world` with the taught sentences (in process)."""
    transformer = Transformer(rules_for(load_rules([]), world))
    return plan_request(transformer, world, task, teach, None, max_steps, time_limit)
