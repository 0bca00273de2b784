# What kejia sim (and "Do it.") says of a run in physics, in English (sim_bridge/report.py;
# workbench/dialogue/templates.py reads and checks it as it checks en.yaml: each key's
# fields are fixed, every field must be used, a mapping of one/two/other is chosen by
# {count}). sim.zh.yaml has the same keys in Chinese.
schema: 1
language: en

lines:
  heading: "{task}  (a plan of {count} steps; {executed} steps executed in pybullet)"
  step: "  {t}. {action}: {mark} ({detail})"
  ok: "ok"
  failed: "FAILED"
  at_start: "at the start"
  before_step: "before step {step}"
  at_step: "at step {step}"
  new_request: "      new request {where}: {task}"
  divergence: "      divergence {where}{faults}:"
  faults: " (fault {faults})"
  missing: "      predicted, not observed: {atoms}"
  unexpected: "      observed, not predicted: {atoms}"
  seen: "      seen: {what}"
  display_seen: "{display} showed {observed}, where {predicted} was predicted"
  readings_and: " and "
  nothing: "nothing"
  learned: "      learned: {sentence}"
  replanned: "      replanned from the observed state: {actions}"
  nothing_left: "(nothing left to do)"
  replanned_none: "      replanned from the observed state: {status} (below)"
  repeated_press: "      repeated: {action} (the press did not take)"
  repeated: "      repeated: {action} (it did not turn out as predicted)"
  never_happened: "  fault {fault} never happened"
  stopped: "{status}: {reason}"
  gave_up: "still diverging after {count} replans"
  gave_up_seen: "; at the last, step {step} {action}: {seen}"
  seen_separator: "; "
  # a run's status, as the lines above and below say it
  status_infeasible: "infeasible"
  status_no_plan: "no plan"
  status_unknown: "no plan"
  status_clarify: "clarify"
  status_unknown_referent: "unknown referent"
  status_error: "error"
  status_gave_up: "gave up"
  status_cancelled: "cancelled"
  goal: "goal"
  goals_both: "goals of both tasks"
  goals_all: "goals of all {count} tasks"
  met: "{goal} met in the observed state, {course}; scene built in {build} ms, steps executed in {execute} ms of CPU"
  not_met: "{goal} NOT met in the observed state, {course}; scene built in {build} ms, steps executed in {execute} ms of CPU"
  as_planned: "as planned"
  not_as_planned: "not as planned: {divergences}, {replans}"
  divergences: {one: "{count} divergence", other: "{count} divergences"}
  replans: {one: "{count} replan", other: "{count} replans"}
  snapshots: {one: "{count} snapshot in {folder}", other: "{count} snapshots in {folder}"}
  detail_separator: "; "

# What a routine says of its step (sim_bridge/routines.py says it in English: these texts
# are read back from it, field by field, then said in the run's language).
details:
  at: "at {place}"
  observed: "observed"
  not_observed: "not observed: {atom}"
  pressed: "{button} pressed"
  not_down: "{button} did not stay down"
  shows_nothing: "{display} shows nothing"
  shows: "{display} shows {readings}"
  open: "{door} is open"
  closed: "{door} is closed"
  no_way: "no way from {here} to {there} through open doors"
  blocked: "blocked by {thing}"
  out_of_reach: "{thing} is out of reach"
  too_big: "{thing} is too big to grasp"
  no_free_hand: "no free hand"
  not_holding: "not holding {thing}"
  no_room: "no free room on {thing}"
  not_simulated: "{action} is not simulated yet"
  nothing_to_simulate: "nothing to simulate"
