# The robot's words in English (workbench/dialogue/templates.py reads and checks them).
# Each key is one reply; {name} fields are filled in by the dialogue, and a template must
# use every field its key has (templates.REPLIES lists them). A mapping of one/two/other
# forms is chosen by {count}. zh.yaml has the same keys in Chinese.
schema: 1
language: en

replies:
  # a task's outcome
  assumed: "{assumption}."
  assumed_someone_said: "taking it, as you said, that someone is {relation} {place}"
  assumed_someone_sent: "taking it that someone is {relation} {place}, where you sent me"
  assumed_said: "taking it, as you said, that {thing} is {relation} {place}"
  assumed_sent: "taking it that {thing} is {relation} {place}, where you sent me"
  assumed_found: "taking it, as you said, that {things} ({category}) can be found {relation} the {place}"
  assumed_unknown: "taking it that there are things on the {place} to look at (I know of none): what I tell is what I find there"
  plan_heading: {one: "Plan of {count} step:", other: "Plan of {count} steps:"}
  plan_nothing: "Nothing to do: that holds already."
  plan_step: "  {t}. {action}"
  plan_title: {one: "Plan of {count} step", other: "Plan of {count} steps"}
  ask_where: "Where is {thing}?"
  ask_where_look: "Where should I look for {phrase}?"
  ask_where_put: "Where in {place} should I put it: on the {options} or the {last}?"
  clarify_default: "What do you mean?"
  clarify_candidates: "\n(answer with words such as \"the red one\", or an id: {candidates})"
  because_of: "\n  because of {what}  ({source})"
  clarify_which: "Which one do you mean by '{phrase}': {options}?"
  # a candidate: {thing} is its id, {telling} what tells it apart, {named} its words
  # ("the red can"); English names it by id, the one an answer may give
  clarify_option: "{thing} ({telling})"
  clarify_option_bare: "{thing}"
  clarify_option_id: "{thing} ({telling})"
  which_or: " or "
  clarify_means_none: "{question} ('{answer}' means none of them)"
  clarify_means_still: "{question} ('{answer}' means still {chosen})"
  no_such: "there is no {thing} here"
  too_few: "'{phrase}' asks for {needed}, but there are only {count}: {things}"
  # a thing placed by a relation the world does not record (workbench/dialogue/relations.py)
  undecided_relation: "I cannot tell what is {relation} the {landmark}: the world records where things are (on, in, at a place, and left or right of each other where it gives positions), not what is {relation} what"
  full_stop: "."
  # why a task is impossible, or has no plan
  infeasible: "I cannot {doing}: {reasons}."
  infeasible_unmade: "no action of mine makes the {thing} {state}"
  infeasible_unmade_term: "no action of mine makes {fluent} true"
  infeasible_anyway: "the goal cannot be reached even if no effect were ever undone"
  reasons_separator: "; "
  # the substrate's reasons: the English of rules/substrate/household/substrate.yaml
  # (explanations), said again from Infeasible's data only where these give it back exactly
  reason_too_large: "only small objects can be picked up, and the {thing} is {size}"
  reason_unreachable: "the {room} cannot be reached"
  reason_closed: ": {doors} is closed"
  reason_forbids: " and '{sentence}' forbids {doing}"
  no_plan_within: "no plan within {count} steps"
  no_plan_in_time: "no plan found within the time limit of {seconds} s ({count} steps tried)"
  # a taught procedure a plan went through: {task} is its term (heat(milk1)), {doing}
  # the same in words ("heat the milk"; kejia plan's text says the term too)
  planned_by: "Planned by the procedure '{procedure}' for {task}: {steps}."
  planned_by_from: "Planned by the procedure '{procedure}' ({source}) for {task}: {steps}."
  plan_follows: "the plan follows it for {task}: its {steps}"
  steps_listed:
    one: "step {numbers}"
    other: "steps {numbers}"
  # teaching, refusals, forgetting, undo
  refused: "I cannot accept that: it contradicts what I know. Nothing was changed."
  refused_sentence: "  [{id}] {sentence}"
  refused_fact: "  {fact}  ({source})"
  refused_itself: "  (it contradicts itself)"
  known: "I know that already: {entries}"
  entry: "[{id}] {text}"
  entries_separator: "; "
  list_separator: ", "
  not_checked: "I could not check that against what I know: {reason}. Nothing was changed."
  learned: "Learned [{id}] {text}"
  learned_rule: "\n    {asp}"
  placed_new: "\n  {thing} is new, {relation} {place}"
  placed_now: "\n  {thing} is now {relation} {place}"
  note_fits_nothing: "  (note: nothing in this world is {phrase}, so this says nothing about it yet)"
  already_forgotten: "I have already forgotten [{id}] {text} (\"Undo.\" brings back the last change)."
  forgot: "Forgot [{id}] {text}"
  switched_on: "[{id}] {text} is now in force."
  switched_off: "[{id}] {text} is now switched off."
  cannot_forget: "I cannot forget [{id}] {text}: without it, what I know contradicts itself. Nothing was changed."
  cannot_switch_off: "I cannot switch off [{id}] {text}: without it, what I know contradicts itself. Nothing was changed."
  not_told: "I was not told that {sentence}. Taught: {taught}"
  nothing_taught: "nothing yet"
  nothing_to_forget: "There is nothing to forget: nothing taught is in force."
  nothing_to_undo: "There is nothing to undo."
  took_back: "Took back [{id}] {text}"
  in_force_again: "[{id}] {text} is in force again."
  off_again: "[{id}] {text} is off again."
  forgotten_again: "[{id}] {text} is forgotten again."
  # "Why?"
  nothing_to_explain: "There is nothing to explain yet: give me a task or ask a question, then ask \"Why?\"."
  why_refused: "I refused '{text}' because it contradicts:\n{because}"
  why_learned: "Because you told me so: {text}"
  why_unknown: "I found no plan for '{text}' within my limits ({because}). That does not prove there is none: give it more time (--time-limit) or more steps (--max-steps), or a smaller task."
  why_cancelled: "You cancelled '{text}' before I found a plan; give the task again to plan it."
  why_changed: "Because you asked me to: {text}"
  why_stopped: "I could not explain it: {text}"
  why_checked: "\n(I checked {done} of the {total} sentences you taught me within the time limit of {seconds} s; the others may matter too.)"
  why_asked: "I asked because I could not tell what you meant:\n{text}"
  why_plan: "The plan for '{task}' ({actions})"
  why_plan_empty: "nothing to do"
  why_plan_taught: " follows from what you taught me:\n{reasons}"
  why_plan_untaught: " needs none of the sentences you taught me."
  why_plan_world: "\nand from the world:\n{facts}"
  why_plan_reason: "  [{id}] {sentence}\n      without it: {instead}"
  why_plan_impossible: "  [{id}] {sentence}\n      without it, {reason}"
  why_plan_other: "  [{id}] {sentence}\n      without it: {actions}"
  why_plan_followed: "  [{id}] {sentence}\n      {how}"
  why_nothing: "nothing"
  why_answer_reason: "  [{id}] {sentence}  (without it: {instead})"
  why_answer_taught: "{answer} I know it from what you taught me:\n{reasons}"
  why_answer_world: "{answer} I know it from the world ({source})."
  why_placed_on: "{thing} is on {place}  ({source})"
  why_placed_in: "{thing} is in {place}  ({source})"
  why_told: "you told me: [{id}] {text}"
  # answers to questions; place_* say a place after its preposition
  answer_yes: "Yes."
  answer_no: "Not as far as I know."
  answer_where: "{thing} is {places}."
  answer_where_unknown: "I do not know where {thing} is."
  answer_nothing: "Nothing that I know of is {where}."
  answer_there: "{where}: {things}."
  answer_told: "{name} (in the same place, as you told me)"
  answer_the: "the {name}"
  answer_sorted: "{name} ({id})"
  answer_end: "{end}, an end of {board}"
  answer_end_out: "{end}, the sticking-out end of {board}"
  there: "there"
  and: " and "
  or: " or "
  place_on: "on {place}"
  place_in: "in {place}"
  place_at: "at {place}"
  place_with: "with {place}"
  place_other: "{relation} {place}"
  # "Do it."
  no_plan_yet: "There is no plan to carry out yet: ask me a task first."
  no_plan_now: "There is no plan to carry out: '{task}' has none now ({reason})"
  carrying_out: {one: "Carrying out the plan for '{task}' in pybullet ({count} step):",
                 other: "Carrying out the plan for '{task}' in pybullet ({count} steps):"}
  cancelled_after:
    one: "Cancelled after {count} step carried out: the simulation stopped there (what the KB knows is unchanged)."
    other: "Cancelled after {count} steps carried out: the simulation stopped there (what the KB knows is unchanged)."

  # the TUI (workbench/tui): the badge of each kind of reply in the dialogue pane (only
  # a mark when the reply starts with it), the user's turn, the plan pane's no-plan line
  label_learned: "learned"
  label_known: "known"
  label_switched: "switched"
  label_forgotten: "forgotten"
  label_undone: "undone"
  label_plan: "plan"
  label_answer: "answer"
  label_explanation: "explanation"
  label_executed: "done"
  label_not_met: "not done"
  label_cancelled: "cancelled"
  label_clarify: "question"
  label_nothing: "nothing"
  label_refused: "refused"
  label_infeasible: "impossible"
  label_unknown: "no plan"
  label_unknown_referent: "not found"
  label_error: "error"
  label_you: "you"
  pane_no_plan: "{status}: "
  pane_no_task: "No task yet: give one, such as \"Put the green can on the table.\""
  pane_initial: "initial state"
  pane_state_initial: "Initial state"
  pane_state_after: "State after step {t}"
  pane_nothing_holds: "(nothing holds)"
  pane_stale: "(the knowledge changed since: give the task again for a new plan)"
  pane_answer: "{task}  ({answer})"
  # kejia plan's text; {english} is the planner's own words, {said} the reply's
  cli_plan: "plan of {length} ({ms} ms):"
  cli_length: {one: "{count} step", other: "{count} steps"}
  cli_length_bound: {one: "{count} step; at least {bound}, {method}", other: "{count} steps; at least {bound}, {method}"}
  cli_length_unbounded: {one: "{count} step; no lower bound known, {method}", other: "{count} steps; no lower bound known, {method}"}
  cli_planned: "planned by the procedure '{procedure}' for {task}: {steps}"
  cli_changes: "changes: {changes}"
  cli_question: "{english}"
  cli_answer_with: "answer with --answer \"the red one\" or an id: {candidates}"
  cli_no_plan: "{status}: {english}"
# A plan said in words (kejia plan --say, kejia ask --say, the TUI's plan pane).
plan:
  say: "I will {steps}."
  nothing: "I need not do anything: that holds already."
  separator: ", "
  last_separator: " and "
  thing: "the {noun}"
  described: "{colour} {noun}"
  things: {two: "both {plural}", other: "the {number} {plural}"}
  plural: "{noun}s"
  person: "{name}"
  you: "you"
  it: "it"
  them: "them"
  come_back: "come back"
  other: "do {action}"
  task: "{verb} {things}"

# Each action of the household substrate in words; its fields are its parameters' sorts
# (rules/substrate/household/substrate.yaml), a repeated sort numbered: {object2}.
actions:
  goto: "go to {place}"
  pick_up: "take {object}"
  put_down: "put {object} down"
  put_on: "put {object} on {surface}"
  put_in: "put {object} in {container}"
  hand_over: "give {object} to {addressee}"
  open: "open {door}"
  close: "close {door}"
  push: "push {button}"
  look: "look at {place}"
  tell: "tell {addressee} {topic}"
  answer: "answer {addressee}"
  accompany: "take {person} to {place}"
  follow: "follow {person}"
  pour: "pour {object} into {object2}"
  wait: "wait"

# Plurals that are not the noun with an s.
plurals:
  glass: glasses
  box: boxes
  knife: knives
  dish: dishes
  person: people
