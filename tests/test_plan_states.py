"""A plan's states show what taught causal rules conclude: the fall a plan avoids."""

from __future__ import annotations

from pathlib import Path

from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan
from kejia.workbench.dialogue.request import plan_request

BALANCE = Path(__file__).resolve().parent.parent / "examples" / "balance"
FALLING = ("An object will fall if it is on the sticking-out end of a board and there is "
           "nothing on the other end of the board.")


def states(transformer, teach):
    outcome = plan_request(transformer, load_world(BALANCE), "Put the green can on the table.",
                           teach, None, max_steps=6)
    assert isinstance(outcome, Plan), outcome
    return [(s.action, set(s.state)) for s in outcome.steps]


def test_without_the_norm_the_plan_shows_the_red_can_falling(transformer):
    steps = states(transformer, (FALLING,))
    assert steps[0][0] == "pick_up(green_can)"
    assert "holds(falling(red_can))" in steps[0][1]  # once the other end is empty


def test_the_taught_plan_keeps_both_cans_up_at_every_step(transformer):
    steps = states(transformer, (FALLING, "Nothing may fall."))
    assert [a for a, _ in steps][:2] == ["pick_up(red_can)", "put_on(red_can,table1)"]
    assert not any("falling" in fact for _, state in steps for fact in state)
