# The semantics' refusals and questions back, in English (grammar/messages.py reads and
# checks them; semantics.zh.yaml says the same in Chinese). A sentence that parses but has
# no meaning is refused with one of these: the key is fixed by the code, a {field} is
# filled in by it (grammar/messages.py lists each key's fields), line:column and the caret
# are added by grammar/errors.py. A message is a text, or {message: …, hint: …} when it
# says what to write instead.
schema: 1
language: en

messages:
  # --- actions, conditionals, procedures (grammar/_semantics_actions.py) ---------------
  action_claimed:
    message: "what you do is said in an if-clause"
    hint: "say what it does: 'If you press the start button, the microwave will heat.'"
  no_action:
    message: "'{verb}' names no action the robot can do"
    hint: "say an action: press, open, close, put"
  stops_not_gerund:
    message: "'{word} … stops': say the action as '-ing'"
    hint: "say 'Pressing the pause button stops the heating.'"
  starts_not_gerund:
    message: "'{word} … starts': say the action as '-ing'"
    hint: "say 'Pressing the start button starts the heating.'"
  only_if_modal: "'you {modal} … only if': say 'you can … only if'"
  while_alone:
    message: "'… while …' forbids one action alone"
    hint: "say it as a sentence of its own: 'Do not open the microwave while it is heating.'"
  purpose_alone:
    message: "'… to start/stop …' says what one action is for"
    hint: "say it as a sentence of its own: 'Press the pause button to stop heating.'"
  purpose_prohibited:
    message: "'Do not … to …': say what the action does instead"
    hint: "say 'Press the pause button to stop heating.'"
  purpose_one_action:
    message: "'… to start/stop …' follows one action on one thing"
    hint: "say 'Press the start button to start heating.'"
  starter_unsaid_purpose:
    message: "'to start {word}': what starts {word} is not said"
    hint: "name it: 'If you press the start button, the microwave will heat.' (or give the noun an 'of:' in the lexicon)"
  starter_unsaid_starts:
    message: "'… starts the {word}': what starts {word} is not said"
    hint: "name it: 'If you press the start button, the microwave will heat.' (or give the noun an 'of:' in the lexicon)"
  while_without_prohibition:
    message: "'while' is understood after 'Do not …' only"
    hint: "say 'Do not open the microwave while it is heating.'"
  not_a_fluent:
    message: "'{word}' is no state a thing can come to be in"
    hint: "say a state such as 'hot' or 'open'"
  procedure_not_to:
    message: "'{to} {verb} …,': a procedure begins with 'To'"
    hint: "say 'To heat food, open the door of the microwave, … .'"
  procedure_of_action:
    message: "'{verb}' is an action the robot already does"
    hint: "teach a procedure for a task that is not an action, as 'To heat food, …'"
  step_not_action:
    message: "step {number} of the procedure is no action"
    hint: "say each step as a task: 'open the door', 'press the start button'"
  step_forbids:
    message: "step {number} of the procedure forbids or waits"
    hint: "say what to do at each step: 'close the door'"
  step_not_known:
    message: "step {number} of the procedure, '{verb}', is no action the robot knows"
    hint: "say an action of the robot: open, close, put … in, press"
  make_one_thing:
    message: "'{verb}' takes one thing and the state it is to be in"
    hint: "say 'Make the milk hot.'"
  make_needs_state:
    message: "'{verb} …' needs the state after the thing"
    hint: "say 'Make the milk hot.'"
  make_not_fluent:
    message: "'{word}' is no state a task can bring about"
    hint: "say a state such as 'hot' or 'open'"
  make_no_task:
    message: "no task I know makes a thing {word}"
    hint: "add a verb whose goal is {goal} to the lexicon (as heat: hot(Theme))"
  stopped_by_action:
    message: "what stops a state is an action"
    hint: "say which: 'If you press the pause button, the microwave will stop heating.'"
  started_by_action:
    message: "what starts a state is an action"
    hint: "say which: 'The microwave starts heating when you press the start button.'"
  gerund_no_state_stops:
    message: "'{word}' is no state the lexicon knows that stops"
    hint: "say a happening the lexicon defines with a state, as 'heating' (heat: state heating(Subject))"
  gerund_no_state_starts:
    message: "'{word}' is no state the lexicon knows that starts"
    hint: "say a happening the lexicon defines with a state, as 'heating' (heat: state heating(Subject))"
  only_if_one_state: "after 'only if' say one state: 'only if the microwave is not heating'"

  # --- the sentence as a whole (grammar/_semantics_boxes.py) ---------------------------
  too_many_referents:
    message: "this sentence names more than {count} things"
    hint: "split it into several sentences"

  # --- clauses (grammar/_semantics_clauses.py) -----------------------------------------
  task_not_happening:
    message: "'{verb}' is a task, not something that happens"
    hint: "say 'Do not …' to forbid a task"
  task_not_happening_rule:
    message: "'{verb}' is a task, not something that happens"
    hint: "a rule's main clause says what happens: 'an object will fall'"
  may_only_negative:
    message: "'may' is understood in 'may not' and 'nothing may' only"
    hint: "say what must never happen: 'Nothing may fall.'"
  norm_with_if:
    message: "'may' says what must never happen; it takes no 'if'"
    hint: "say it alone ('Nothing may fall.'), or 'X will not fall if …'"
  not_a_sort:
    message: "'{word}' is not a sort of thing"
    hint: "say what it is: 'Jim is a person'"
  noun_as_adjective:
    message: "'{word}' is a noun here"
    hint: "say 'is a {noun}'"
  not_adjective_here: "'{word}' is not an adjective here"
  there_is_no_place:
    message: "'there is …' needs a place"
    hint: "say 'there is a can on the table'"
  nothing_happens:
    message: "'no …' or 'nothing' cannot be the subject of what happens"
    hint: "say it of any one: 'A can will not fall if …'"

  # --- noun phrases (grammar/_semantics_nouns.py) --------------------------------------
  nothing_after_prep: "'nothing' cannot follow a preposition here"
  universal_not_core:
    message: "'{word}' here: only what a task acts on or a sentence is about can be every one"
    hint: "say e.g. 'Put {word} cup on the table.' or 'Every cup is on the table.'"
  universal_counted:
    message: "'{word}' with a number or 'other' has no reading"
    hint: "say '{word} cup' for all the cups"
  any_needs_not:
    message: "'{word}' needs 'not' before it"
    hint: "say 'there is not {word} …' or 'there is something …'"
  double_negation:
    message: "'not' with '{word}' is a double negation"
    hint: "say it without 'not'"
  how_many_not_sort: "'how many {words}': '{words}' is not a sort of thing"
  count_not_sort:
    message: "'… are {words}': '{words}' is not a sort to count"
    hint: "say e.g. 'how many people in the kitchen are women'"
  not_a_noun: "'{word}' is not a noun"
  count_out_of_range:
    message: "'{number}': a number of things must be from 1 to {most}"
    hint: "name fewer things at a time"
  noun_missing: "a noun is missing here"
  manner_not_who: "'{phrase}' says how someone is, not who: a task needs a person or a thing there; say 'the person {phrase}'"
  phrase_ends_adjective:
    message: "'{word}' is an adjective; a noun phrase ends with a noun"
    hint: "e.g. 'the red can', 'Jim', 'the living room'"
  phrase_ends_verb:
    message: "'{word}' is a verb; a noun phrase ends with a noun"
    hint: "e.g. 'the red can', 'Jim', 'the living room'"
  phrase_ends_not_noun:
    message: "'{word}' is not a noun; a noun phrase ends with a noun"
    hint: "e.g. 'the red can', 'Jim', 'the living room'"
  name_of: "'{phrase} of …': a name takes no 'of'"
  other_unnamed: "'other {phrase}': no {phrase} was named before it in this sentence"
  attributive_noun:
    message: "'{word}' is a noun; it cannot describe '{phrase}'"
    hint: "add '{lemma} {phrase}' as a noun, or say 'the {phrase} in the {lemma}'"
  attributive_not_adjective:
    message: "'{word}' is not an adjective; it cannot describe '{phrase}'"
    hint: "add '{lemma} {phrase}' as a noun, or say 'the {phrase} in the {lemma}'"

  # --- pronouns (grammar/_semantics_referents.py) --------------------------------------
  plural_unresolved:
    message: "'{word}' needs several things named before it"
    hint: "name them, e.g. 'two cans' or 'the book and the cup'"
  pronoun_not_person: "'{word}' needs a person, but '{thing}' is a thing"
  no_antecedent_person:
    message: "'{word}' has nothing to refer to before it in this sentence"
    hint: "name the person, e.g. 'Jim'"
  no_antecedent_thing:
    message: "'{word}' has nothing to refer to before it in this sentence"
    hint: "name the thing, e.g. 'the book'"
  no_antecedent_left_out:  # a Chinese sentence's pronoun left out: 拿给我
    message: "'{word}' has nothing to refer to before it in this sentence"
    hint: "name the thing, e.g. 'the book'"

  # --- tasks (grammar/_semantics_tasks.py) ---------------------------------------------
  whereabouts_modal: "'you {modal} find …': say 'you can', 'you may' or 'you will find …'"
  back_no_place:
    message: "'back' to where? No place was said for '{phrase}'"
    hint: "say where they are: 'meet Mary at the desk, …, and guide her back'"
  back_no_one:
    message: "'back' to where? No place was said for the one to take back"
    hint: "say where they are: 'meet Mary at the desk, …, and guide her back'"
  relative_no_np: "'which is …' needs a noun phrase before it"
  coordinate_no_object: "'{verb}' has no object to add this to"
  no_frame:
    message: "'{verb}' does not fit here: {count} object(s)"
    hint: "the lexicon gives: {frames}"
  no_frame_phrases:
    message: "'{verb}' does not fit here: {count} object(s) and {preps}"
    hint: "the lexicon gives: {frames}"
  kind_mismatch: "'{phrase}' is a {what}, but '{verb}' needs {need} as its {role}"
  # a task that leaves out a part: what it needs, and the question back
  missing_role:
    message: "'{verb}' needs {needs}: {question}"
    hint: "say it in the sentence, or answer the question"
  ask_place: "Where should I {verb}?"
  ask_place_it: "Where should I {verb} {it}?"
  ask_recipient_place: "Where should I {verb} it, or to whom?"
  ask_recipient: "Who should I {verb} it to?"
  ask_theme: "What should I {verb}?"
  ask_role: "What is the {role}?"
  ask_elsewhere: "Where should I {verb} {it}? {place} is where {subject} already."

  # --- every / each (grammar/_semantics_universal.py) ----------------------------------
  belongs_one_thing:
    message: "'where it belongs' needs one thing before it"
    hint: "say 'Put each thing where it belongs.' or 'Put the cup back.'"
  belongs_pronoun: "'where {word} belongs': say 'it'"
  universal_question:
    message: "'{word}' in a question: I answer about one thing"
    hint: "ask 'Is the cup on the table?' or 'What is on the table?'"
  universal_rule:
    message: "'{word}' in an if-rule: a rule is about every one already"
    hint: "say 'A cup will fall if …'"
  universal_there_is:
    message: "'there is {word} …' has no reading"
    hint: "say '{capitalised} cup is on the table.'"
  universal_not:
    message: "'{word} … is not …': none of them, or not all of them?"
    hint: "say 'No cup is on the table.' or name the ones that are not"
  universal_prohibition:
    message: "'do not … {word} …': none of them, or not all?"
    hint: "say it of one thing: 'Do not open the kitchen door.'"
  universal_any_time:
    message: "'{verb} {word} …': each one at some time is no goal to plan"
    hint: "say where they should end: 'Put {word} cup on the table.'"
  universal_two:
    message: "two of '{word}' in one sentence: which goes with which?"
    hint: "say one of them with 'the': 'Put every cup in the box.'"
  universal_companion:
    message: "'{phrase}' with '{said}': one for all of them, or one each?"
    hint: "say which: '… the {noun}'"

  # --- questions (grammar/semantics.py) ------------------------------------------------
  where_needs_at: "'where' needs the preposition 'at' in the lexicon"
  yesno_needs_what:
    message: "a yes/no question needs what to check"
    hint: "ask 'Is the door open?' or 'Is the book on the table?'"
  question_nothing:
    message: "a question cannot ask about 'nothing' or 'no …'"
    hint: "ask 'What is on the table?' or 'Is anything on the table?'"


  # --- the Chinese manual's own forms (grammar/zh_actions.py) -------------------------
  zh_steps_no_thing:
    message: "'{verb}步骤' names no thing, and no step puts one somewhere"
    hint: "say what it is done to: {verb}食物的步骤：…"
  zh_before_action:
    message: "'{word}' before what you do"
    hint: "say 一按…，…就… (as soon as) or 按…，…就…"
  zh_effect_one_action:
    message: "before '，…就会' say one action on one thing"
    hint: "say 按开始键，微波炉就会加热。"
  zh_effect_what_comes:
    message: "after the action say what comes of it"
    hint: "say …，微波炉就会加热 (or 就会停止加热)"
  zh_ba_where_unsaid:
    message: "'把…{verb}…': where it goes is not said"
    hint: "say 把…{verb}在 X 上 (or a verb of where, as 放进)"
  zh_verb_no_state:
    message: "'{verb}' names no state a thing can be in"
    hint: "say a verb the lexicon gives a state, as 加热 (heat: heating(Subject))"
  zh_verb_no_gerund:
    message: "'{verb}' ({english}) has no '-ing' form in the lexicon"
    hint: "add '{english}ing: {{same_as: {english}}}' to rules/lexicon/verbs.yaml, as pressing"

  # --- the Chinese GPSR forms (grammar/zh_gpsr.py) ----------------------------------
  zh_no_day:
    message: "'{word}' is no day: '…是星期几' and '…是几号' ask what day a day is"
    hint: "say 今天 or 明天 before 是 (what day is today, tomorrow)"
  zh_word_unlisted:
    message: "'{word}' needs an entry in a Chinese lexicon file (the grammar's words stand for it)"
    hint: "add it to rules/lexicon/zh/gpsr.yaml"
  zh_given_to_alone:
    message: "'给 …' here needs things joined by 和 before it"
    hint: "say 拿书和杯子给我。 (Fetch me the book and the cup.) or 把它拿给我。"

  # --- the Chinese converter's own (grammar/zh_semantics.py, zh_names.py) -----------
  zh_no_counterpart: "this sentence has no English counterpart yet"
  zh_is_what_kind: "after 是 say what kind of thing it is: 一个人, 一本书"
  zh_ma_question:
    message: "a question with 吗 asks where a thing is or how it is"
    hint: "ask e.g. 书在桌子上吗？ or 门开着吗？"
  zh_no_ordinal:
    message: "'第{number}' has no ordinal in the English lexicon"
    hint: "add it under ordinals: in rules/lexicon/core.yaml"
  zh_ordinal_unknown:
    message: "'{said}' is no thing of the world ('the {noun}' names a numbered id such as {ident})"
    hint: "say it of a world with a numbered {sort} (kejia plan --world W), or say {head}"
  zh_how_many_task:
    message: "a how-many question is said as a task"
    hint: "say 告诉我{said}。 (Tell me how many … there are …)"
  zh_place_needs_loc: "'{marker} …' needs a word for where: 上 or 里"
  zh_verb_unlisted: "'{word}' as a verb needs an entry under verbs: in a Chinese lexicon file"
  zh_numbered_unknown:
    message: "'{said}' is no thing of the world ('{said}' names a numbered id such as {ident})"
    hint: "say it of a world with {ident} (kejia plan --world W), or say {head}"
  zh_numbered_described:
    message: "'{said}' is no thing of the world ('{said}' names a numbered id such as {ident})"
    hint: "a numbered id names one thing: say {head}{count}, without other words"
  zh_relative_claim:
    message: "'{said}' names the {noun} by its place, as 'the {noun} which is …' does: the LSNL says a thing's place before 的 in a task only (把{said}放在…), not in information"
    hint: "say where it is in a sentence of its own: {thing}在{place}。"
  zh_relative_done:
    message: "'{said}' names a thing by what was done with it (a relative clause of a verb, 'the … I gave you'): the LSNL, English too, has none"
    hint: "name it by what it is or where it is: 红色的{thing}, 桌子上的{thing}"
  zh_give_noun:
    message: "'{noun}' cannot stand here: 给{noun}{thing} gives {thing} to {noun} as to a person ('give the {english} …'), and {noun} is no person"
    hint: "to put it there say 把{thing}放在{noun}上。"
  zh_none_of_kind:
    message: "'没有{said}' says there is none of a kind: after 没有 name the kind alone"
    hint: "e.g. 桌子上没有罐子。 or 没有人在厨房里。"

# The words the code builds messages from.
words:
  # what a task that leaves out a part needs ('take' needs a place: …)
  needs_place: "a place"
  needs_recipient_place: "a place or someone to take it to"
  needs_recipient: "someone to give it to"
  needs_theme: "a thing"
  needs_role: "{role}"
  needs_elsewhere: "a place other than where it is"
  # what a role needs ('find' needs a thing or a person as its theme)
  need_object: "a thing"
  need_person: "a person"
  need_place: "a place"
  need_or: " or "
  role_theme: "theme"
  role_recipient: "recipient"
  role_place: "place"
  role_source: "source"
  # how a question back names what the command said
  named_it: "it"
  named_him: "him"
  named_her: "her"
  named_them: "them"
  subject_it: "it is"
  subject_him: "he is"
  subject_her: "she is"
  subject_them: "they are"
  subject_name: "{name} is"
  # the verb frames of the lexicon, in a refusal that no frame fits
  frames_none: "none (it is not a task)"
  frames_and: "; "
  preps_and: ", "
  # the kind of a term a noun names (kind_mismatch's {what}: a gesture is no thing)
  kind_affiliation: "affiliation"
  kind_agent: "agent"
  kind_country: "country"
  kind_date: "date"
  kind_day: "day"
  kind_gender: "gender"
  kind_gesture: "gesture"
  kind_joke: "joke"
  kind_left: "left"
  kind_month: "month"
  kind_name: "name"
  kind_pose: "pose"
  kind_question: "question"
  kind_right: "right"
  kind_team: "team"
  kind_time: "time"
  kind_today: "today"
  kind_tomorrow: "tomorrow"
  kind_week: "week"
