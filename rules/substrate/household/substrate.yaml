# The substrate of a household robot (the paper's section 3.2): the declaration the
# planner reads. Keys:
#   programs:  the ASP files of the substrate (#program base / state(t) / step(t)).
#   relaxed:   the delete relaxation, used to prove a task impossible (optional); it
#              defines reach/1 (what could ever hold) and reads forbidden/1.
#   fluents:   name: {arity, kind: inertial | derived, shown}; shown fluents are the
#              plan's states (default: the inertial ones).
#   actions:   name: {parameters: [sort, ...], doing: how "… forbids DOING" says it}.
#   unmoved:   {things: P, fluents: [F, ...]}: a thing of P/1 (base) keeps its fluents F of
#              time 0 (it is their first argument) in every state: the steps ground
#              nothing of it, and the planner shows it where it was (optional).
#   goals:     what a goal fluent needs the substrate to offer, as a guard atom of its
#              actions: {needs: NAME} is the fact NAME; with about: N, the rule
#              NAME(Nth argument) :- what the goal says of it (about: [N, M]: of two
#              arguments); final: only for a goal at the last time step; otherwise:
#              the fact offered when the rule does not name those arguments (then
#              taught rules that read the fluent need it too); negated: the need
#              holds where the fluent is read negated too. A fluent may list several.
#   explanations: why a task is provably impossible, in words:
#     too_large:   a thing of the kind the task names that the fluent never reaches,
#                  lacking the allowed sort; {thing} (its own sort: none of generic)
#                  and {size} (one of sizes, else otherwise).
#     unreachable: a room the task needs where the agent is never placed (place/2 of
#                  the relaxed model); the closed doors (kind door, whose opened fluent
#                  is never reached) and the prohibitions of the opener action.
substrate: 1
programs: [household.lp, appliances.lp]   # appliances.lp: issue 12
relaxed: household_relaxed.lp

fluents:
  at: {arity: 2, kind: inertial}
  on: {arity: 2, kind: inertial}
  in: {arity: 2, kind: inertial}
  holding: {arity: 1, kind: inertial}
  with: {arity: 2, kind: inertial}
  open: {arity: 1, kind: inertial}
  pushed: {arity: 1, kind: inertial}
  told: {arity: 2, kind: inertial, shown: false}
  answered: {arity: 2, kind: inertial, shown: false}
  accompanied: {arity: 1, kind: inertial, shown: false}
  followed: {arity: 1, kind: inertial, shown: false}
  faced: {arity: 1, kind: inertial, shown: false}
  looked: {arity: 1, kind: inertial}
  seen: {arity: 1, kind: inertial}
  poured: {arity: 2, kind: inertial}         # pour(O,C): O's contents went into C
  samelocation: {arity: 2, kind: derived}
  handempty: {arity: 0, kind: derived}
  closed: {arity: 1, kind: derived}
  displays: {arity: 2, kind: derived, shown: true}   # shows(D,S,F): appliances.lp
  delivered: {arity: 2, kind: derived}
  left_of: {arity: 2, kind: derived, shown: false}    # from positions, at time 0 only
  right_of: {arity: 2, kind: derived, shown: false}

# household.lp's relevance block: a fixed thing stays where it is (and no step reads it)
unmoved: {things: fixed, fluents: [at, on, in]}

actions:
  goto: {parameters: [place], doing: going there}
  pick_up: {parameters: [object], doing: picking it up}
  put_down: {parameters: [object], doing: putting it down}
  put_on: {parameters: [object, surface], doing: putting it there}
  put_in: {parameters: [object, container], doing: putting it in there}
  hand_over: {parameters: [object, addressee], doing: handing it over}
  open: {parameters: [door], doing: opening it}
  close: {parameters: [door], doing: closing it}
  push: {parameters: [button], doing: pushing it}
  look: {parameters: [place], doing: looking there}
  tell: {parameters: [addressee, topic], doing: telling it}
  answer: {parameters: [addressee], doing: answering}
  accompany: {parameters: [person, place], doing: leading them there}
  follow: {parameters: [person], doing: following them}
  pour: {parameters: [object, object], doing: pouring it}
  wait: {parameters: [], doing: waiting}   # a step for a taught state to start (appliances.lp)

goals:
  told: {needs: topic, about: 2}           # tell(P,C) for every C a goal wants told
  with:
    - {needs: recipient, about: 2, final: true}     # "Give Jim the can": to Jim, no one else
    - {needs: relevant, about: 1, otherwise: everything, negated: true}
  delivered:
    - {needs: recipient, about: 2, final: true}
    - {needs: relevant, about: 1, otherwise: everything, negated: true}
  # samelocation is grounded only for the pairs a goal or a taught rule names (every
  # pair when a rule reads it of things it does not name: together)
  samelocation:
    - {needs: paired, about: [1, 2], otherwise: together}
    - {needs: relevant, about: 1, otherwise: everything, negated: true}
    - {needs: relevant, about: 2, otherwise: everything, negated: true}
  # look(X) only when a task finds something; a rule that reads seen of things it does
  # not name needs looking too; "Find every cup" reads seen negated in an auxiliary
  seen: {needs: sought, about: 1, otherwise: looking, negated: true}
  looked: {needs: looking}
  answered: {needs: asked}                 # answer(P) only when a question is asked
  accompanied: {needs: led, about: 1}      # only guiding and following tasks move people,
  followed: {needs: led, about: 1}         # only the people they name
  poured:                                  # pour(O,C) only when a task pours, O into C
    - {needs: pouring}
    - {needs: relevant, about: 1, otherwise: everything, negated: true}
    - {needs: relevant, about: 2, otherwise: everything, negated: true}
  # Relevance (household.lp, base): the plan acts only on the things a goal or a taught
  # rule names in a fluent of where things are (relevant/1), and on what is in their
  # way; a rule about things it does not name ("Nothing may fall.") makes every thing
  # relevant (everything/0).
  at: {needs: relevant, about: 1, otherwise: everything, negated: true}
  on:
    - {needs: relevant, about: 1, otherwise: everything, negated: true}
    - {needs: relevant, about: 2, otherwise: everything, negated: true}
  in:
    - {needs: relevant, about: 1, otherwise: everything, negated: true}
    - {needs: relevant, about: 2, otherwise: everything, negated: true}
  holding: {needs: relevant, about: 1, otherwise: everything, negated: true}

explanations:
  too_large:
    kind: object
    fluent: holding
    allowed: small
    sizes: [large, medium]
    otherwise: not small
    generic: [object, person, surface, container, door, small, medium, large]
    says: "only small objects can be picked up, and the {thing} is {size}"
  unreachable:
    agent: agent
    place: rplace
    door: door
    opened: open
    opener: open
    says: "the {room} cannot be reached"
    closed: ": {doors} is closed"
