# Core vocabulary of the LSNL and its interpretation rules (paper, section 3.1).
#
# Sort 1 (nouns, names, pronouns, adjectives) links words to the world model:
#   a noun is a sort (a unary predicate over objects), an adjective an attribute
#   value, a name a sort with one member; `sort` defaults to the word in snake_case.
# Sort 2 (verbs) lives in verbs.yaml. Sort 3 (if, not, nothing) is built into the
# grammar and the transformation modules under rules/transform/.
#
# Keys: nouns.<word>: {sort, plural, of, term, person, gender}; adjectives.<word>:
# {predicate, fluent}; names.<Name>: {sort, gender}; prepositions.<word>: {fluent,
# locative}; pronouns.<word>: {term | anaphor, gender}; numbers.<word>: N;
# ordinals.<word>: N (in a world whose ids are numbered, "the second table" is table2);
# quantifiers.<word>: {kind: none|any|some|every, person}.
#
# Pronouns are lexicon data only (here, or a --rules folder's module): the grammar, the
# semantics and the dialogue all read them from the lexicon.
# A pronoun has exactly one of
#   term: T                 a fixed referent, the same in every sentence (me → user);
#   anaphor: thing          one thing named before (it);
#   anaphor: person         one person named before (him, her), of `gender` (male|female)
#                           when given: 'him' never refers back to Lucy;
#   anaphor: things         plural: the things last named together ("two cans", "X and Y").
# The semantics resolves an anaphor within its sentence; the dialogue resolves a singular
# one (thing, person) from the sentences or turns before.
lexicon: 1

nouns:
  object: {sort: null}          # the top sort: "an object" restricts nothing (paper's falling rule)
  thing: {sort: null}
  one: {sort: null}             # "the red one"
  book: {}
  table: {}
  bottle: {}
  can: {}
  beer: {}
  cup: {}
  box: {plural: boxes}
  shelf: {plural: shelves}      # "All the books are on the shelf."
  door: {of: door_of}           # "the door of the microwave" → door_of(X,Y), microwave(Y)
  kitchen door: {}
  button: {}
  fridge: {}
  board: {}
  end: {sort: null, of: endof}  # relational: "the end of the board" → endof(Y,Z), board(Z)
  room: {}
  living room: {}
  dining room: {}
  kitchen: {}
  bedroom: {}
  hallway: {}
  person: {plural: people, person: true}
  man: {plural: men, gender: male, sort: male}       # a world's `gender: male` says male(P)
  woman: {plural: women, gender: female, sort: female}
  robot: {term: agent}
  # Things to say or ask about are terms, not objects in the world.
  question: {term: question}    # "answer a question": asked by the person, not a thing here
  name: {term: "name(Of)"}
  time: {term: time}
  joke: {term: joke}
  day: {term: "day(Of)"}
  week: {term: week}
  month: {term: month}
  today: {term: today}
  tomorrow: {term: tomorrow}
  team: {term: team}
  country: {term: "country(Of)"}
  affiliation: {term: "affiliation(Of)"}

adjectives:
  red: {}
  green: {}
  blue: {}
  yellow: {}
  white: {}
  black: {}
  orange: {}
  small: {}
  large: {}
  big: {predicate: large}
  heavy: {}
  light: {}
  sticking-out: {}              # sticking_out/1, a built-in identifier of the substrate
  open: {fluent: open}          # a state that actions change: holds(open(X),T)
  closed: {fluent: closed}
  empty: {fluent: empty}
  full: {fluent: full}
  broken: {fluent: broken}

names:
  Jim: {gender: male}
  Tom: {gender: male}
  Lucy: {gender: female}
  Ann: {gender: female}

prepositions:
  # fluent: the exact relation (goals, conditions); locative: what an information
  # sentence or a description at time 0 asserts. The paper reads "is on the table"
  # as samelocation: where the robot should look for the thing.
  "on": {fluent: "on", locative: samelocation}
  onto: {fluent: "on", locative: samelocation}
  in: {fluent: in, locative: samelocation}
  into: {fluent: in, locative: samelocation}
  inside: {fluent: in, locative: samelocation}
  at: {fluent: samelocation, locative: samelocation}
  near: {fluent: samelocation, locative: samelocation}
  next to: {fluent: samelocation, locative: samelocation}
  from: {fluent: samelocation, locative: samelocation}
  to: {fluent: samelocation, locative: samelocation}
  for: {fluent: samelocation, locative: samelocation}
  # Relations between things that a world of places does not record: kept as said, so
  # the planner can name the relation it cannot decide ("behind the dish").
  behind: {fluent: behind, locative: behind}
  under: {fluent: under, locative: under}
  above: {fluent: above, locative: above}
  on top of: {fluent: on_top_of, locative: on_top_of}
  at the left of: {fluent: left_of, locative: left_of}
  at the right of: {fluent: right_of, locative: right_of}
  left of: {fluent: left_of, locative: left_of}
  right of: {fluent: right_of, locative: right_of}

pronouns:
  me: {term: user}              # the person who speaks
  yourself: {term: agent}
  it: {anaphor: thing}
  him: {anaphor: person, gender: male}
  her: {anaphor: person, gender: female}
  them: {anaphor: things}        # the things named together before: "two cans", "X and Y"

# "there is nothing on ...": quantifier words, retagged by the postlexer.
# kind: none (nothing), any (only after 'not', or in a question), some (something),
# every (each of them: a task's goal over all, a claim about each; the determiners
# every, each, all are words of the grammar, and mean all only when listed here).
quantifiers:
  every: {kind: every}          # "Put every cup in the dishwasher."
  each: {kind: every}           # "Put each thing where it belongs."
  all: {kind: every}            # "Bring all the cans to the kitchen." "All the books are …"
  everything: {kind: every}     # "Put everything back.": every thing that may be moved
  nothing: {kind: none}
  anything: {kind: any}         # "there is not anything on ...", "Is anything on ...?"
  nobody: {kind: none, person: true}
  anybody: {kind: any, person: true}
  something: {kind: some}
  someone: {kind: some, person: true}
  somebody: {kind: some, person: true}

numbers:
  one: 1
  two: 2
  three: 3
  four: 4
  five: 5
  six: 6
  seven: 7
  eight: 8
  nine: 9
  ten: 10

ordinals:
  first: 1
  second: 2
  third: 3
  fourth: 4
  fifth: 5
  sixth: 6
  seventh: 7
  eighth: 8
  ninth: 9
  tenth: 10
