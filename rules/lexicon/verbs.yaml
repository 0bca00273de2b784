# Verbs: interpretation rules of the paper's second sort (section 3.1). A verb is
# defined in the substrate symbolic language: the fluents its task achieves (goal),
# the primitive action a prohibition forbids (action), and the frames that say which
# words fill its roles.
#
#   frame:    roles in the order they follow the verb; `to: recipient` is a phrase
#             "to X" filling that role. Phrases the frame does not name ("from the
#             table", "in the kitchen") describe where the last object is at time 0.
#   goal:     fluents over the roles (capitalised); "not F" is negation as failure;
#             `agent` is the robot, `user` the person who speaks. A delivery to a person
#             ends with the thing in their hands (with); delivered(Theme,X) is in X's
#             hands, on or in the furniture X, or left in the room X (the substrate's).
#             Finding is seeing (seen), after looking at a place or a room.
#   time:     last (default): the goal holds at lasttime; any: at some time
#             (means to an end: going, finding, picking up).
#   action:   the primitive action, for "Do not ..." (omit: the goal state is forbidden).
#   defaults: a role the sentence may leave out, e.g. {recipient: me}; a list is tried in
#             order, and "previous" is the theme of the task before ("find Mary and
#             tell the time": to Mary).
#   state:    for verbs of happening ("will fall"): the fluent of the subject.
#   result:   true: "Make the milk hot." — the adjective after the theme names the goal,
#             and the task is the verb whose one goal that is over the theme (heat:
#             hot(Theme)); no goal, state or action of its own.
#   sent:     roles whose referent is where an earlier task of the sentence sent the
#             robot, unless a phrase says where it is ("Go to the bookcase, locate the
#             drink": the drink is taken to be at the bookcase, and the reply says so).
#   same_as:  reuse another verb's senses.
#   kinds:    (per verb) what may fill each role in the world: object, person, place
#             (furniture, a board's end, a room). "Grasp the kitchen." is then an error
#             that names the mismatch. A sense's own kinds override its verb's, and a
#             sense whose theme kind fits the theme is chosen first ("take Alex to the
#             exit" guides a person; "take the coke to the exit" carries a thing).
lexicon: 1

verbs:
  make:
    senses:
      - {frame: [theme], result: true}
  give:
    kinds: {theme: object, recipient: [person, place]}
    senses:
      - {frame: [recipient, theme], goal: ["with(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
      - {frame: [theme, to: recipient], goal: ["delivered(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
      - {frame: [theme, for: recipient], goal: ["with(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
      - {frame: [theme], defaults: {recipient: me},
         goal: ["with(Theme,Recipient)"], action: "hand_over(Theme,Recipient)"}
  bring:                          # GPSR: "…and bring it" names no one, so ask whom to
    kinds: {theme: object, recipient: [person, place]}
    senses:
      - {frame: [recipient, theme], goal: ["with(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
      - {frame: [theme, to: recipient], goal: ["delivered(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
      - {frame: [theme, for: recipient], goal: ["with(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
  carry:                          # says nothing of whom to: ask
    kinds: {theme: object, recipient: [person, place]}
    senses:
      - {frame: [theme, to: recipient], goal: ["delivered(Theme,Recipient)"]}
      - {frame: [recipient, theme], goal: ["with(Theme,Recipient)"]}
  fetch: {same_as: give}
  deliver:                        # says nothing of whom to: ask
    kinds: {theme: object, recipient: [person, place]}
    senses:
      - {frame: [recipient, theme], goal: ["with(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
      - {frame: [theme, to: recipient], goal: ["delivered(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
      - {frame: [theme, for: recipient], goal: ["with(Theme,Recipient)"],
         action: "hand_over(Theme,Recipient)"}
  hand: {same_as: give}
  take:
    kinds: {theme: object, recipient: [person, place]}
    senses:
      - {frame: [theme, to: recipient], goal: ["delivered(Theme,Recipient)"]}
      - {frame: [recipient, theme], goal: ["with(Theme,Recipient)"]}
      - {frame: [theme], goal: ["holding(Theme)"], time: any, action: "pick_up(Theme)"}
      # "Take Alex to the exit": a person taken somewhere is guided there
      - {frame: [theme, to: place], kinds: {theme: person, place: place},
         goal: ["samelocation(Theme,Place)", "accompanied(Theme)"],
         action: "accompany(Theme,Place)"}
  get: {same_as: take}
  grasp: {same_as: take}
  grab: {same_as: take}
  pick up:
    kinds: {theme: object}
    senses:
      - {frame: [theme], goal: ["holding(Theme)"], time: any, action: "pick_up(Theme)"}
  put:
    kinds: {theme: object, place: place}
    senses:
      - {frame: [theme, "on": place], goal: ["on(Theme,Place)"], action: "put_on(Theme,Place)"}
      - {frame: [theme, onto: place], goal: ["on(Theme,Place)"], action: "put_on(Theme,Place)"}
      # in a container: furniture, or a thing such as the microwave (a world's container: true)
      - {frame: [theme, in: place], goal: ["in(Theme,Place)"], action: "put_in(Theme,Place)",
         kinds: {place: [place, object]}}
      - {frame: [theme, into: place], goal: ["in(Theme,Place)"], action: "put_in(Theme,Place)",
         kinds: {place: [place, object]}}
      - {frame: [theme, inside: place], goal: ["in(Theme,Place)"], action: "put_in(Theme,Place)",
         kinds: {place: [place, object]}}
      - {frame: [theme, next to: place], goal: ["samelocation(Theme,Place)", handempty]}
      # "Put each thing where it belongs.", "Put the cup back.": on or in its place
      - {frame: [theme, to: place], goal: ["delivered(Theme,Place)"]}
  place: {same_as: put}
  put down:
    kinds: {theme: object}
    senses:
      - {frame: [theme], goal: ["not holding(Theme)"], action: "put_down(Theme)"}
  drop: {same_as: put down}
  move:
    kinds: {theme: object, place: place}
    senses:
      - {frame: [theme, "on": place], goal: ["on(Theme,Place)"]}
      - {frame: [theme, onto: place], goal: ["on(Theme,Place)"]}
      - {frame: [theme, in: place], goal: ["in(Theme,Place)"]}
      - {frame: [theme, into: place], goal: ["in(Theme,Place)"]}
      - {frame: [theme, to: place], goal: ["delivered(Theme,Place)"]}
  go:
    kinds: {place: place}
    senses:
      - {frame: [to: place], goal: ["samelocation(agent,Place)"], time: any, action: "goto(Place)"}
      - {frame: [into: place], goal: ["samelocation(agent,Place)"], time: any, action: "goto(Place)"}
  navigate: {same_as: go}
  walk: {same_as: go}
  drive: {same_as: go}
  enter:
    kinds: {place: place}
    senses:
      - {frame: [place], goal: ["samelocation(agent,Place)"], time: any, action: "goto(Place)"}
  follow:
    kinds: {theme: person, place: place}
    senses:
      - {frame: [theme, to: place], goal: ["samelocation(Theme,Place)", "accompanied(Theme)"],
         action: "accompany(Theme,Place)"}
      # "Meet Robin and follow her": go with her wherever she walks (follow/1)
      - {frame: [theme], goal: ["followed(Theme)"], action: "follow(Theme)"}
  guide:
    kinds: {theme: person, place: place}
    senses:
      - {frame: [theme, to: place], goal: ["samelocation(Theme,Place)", "accompanied(Theme)"],
         action: "accompany(Theme,Place)"}
  escort: {same_as: guide}
  lead: {same_as: guide}
  accompany: {same_as: guide}
  # "Meet Alex at the desk": be with the person (the phrase says where they are).
  meet:
    kinds: {theme: person}
    senses:
      - {frame: [theme], goal: ["samelocation(agent,Theme)"], time: any, sent: [theme]}
  # "Pour some cereals into the bowl": the robot holds the cereal at the bowl and pours
  # (the substrate's pour/2); the box stays in its hand, its contents go into the bowl.
  pour:
    kinds: {theme: object, place: [object, place]}
    senses:
      - {frame: [theme, into: place], goal: ["poured(Theme,Place)"], action: "pour(Theme,Place)"}
      - {frame: [theme, in: place], goal: ["poured(Theme,Place)"], action: "pour(Theme,Place)"}
  reach: {same_as: enter}
  get into: {same_as: enter}
  open:
    senses:
      - {frame: [theme], goal: ["open(Theme)"], action: "open(Theme)"}
  close:
    senses:
      - {frame: [theme], goal: ["closed(Theme)"], action: "close(Theme)"}
  shut: {same_as: close}
  push:
    senses:
      - {frame: [theme], goal: ["pushed(Theme)"], action: "push(Theme)"}
  press: {same_as: push}
  # the gerund that names an action: "Pressing the pause button stops the heating."
  pressing: {same_as: push}
  pushing: {same_as: push}
  find:
    kinds: {theme: [object, person]}
    senses:
      - {frame: [theme], goal: ["seen(Theme)"], sent: [theme]}
  locate: {same_as: find}
  look for: {same_as: find}
  search for: {same_as: find}
  tell:
    kinds: {recipient: person}
    senses:
      - {frame: [recipient, theme], goal: ["told(Recipient,Theme)"]}
      - {frame: [theme, to: recipient], goal: ["told(Recipient,Theme)"]}
      # "Look for Mary and tell the time": told to the one found before, else to me.
      - {frame: [theme], defaults: {recipient: [previous, me]}, goal: ["told(Recipient,Theme)"]}
  say: {same_as: tell}
  speak: {same_as: tell}
  answer:
    kinds: {recipient: person}
    senses:
      # "Answer a question to John at the dining table": the phrase after John is his
      - {frame: [theme, to: recipient], goal: ["answered(Theme,Recipient)"]}
      - {frame: [theme], defaults: {recipient: [previous, me]},
         goal: ["answered(Theme,Recipient)"]}
  fall:
    senses:
      - {frame: [], state: "falling(Subject)"}
  break:
    senses:
      - {frame: [], state: "broken(Subject)"}
