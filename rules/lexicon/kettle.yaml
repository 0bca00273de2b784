# An electric kettle (issue 12: a second appliance in the microwave's style). Its words
# only — what the switch does, what boiling does to water, and how to boil water are taught
# by reading its manual (examples/kettle/manual.txt), as the microwave's are. No rule,
# no Python: the sentence forms are those of rules/transform/actions.yaml and
# procedures.yaml.
lexicon: 1

nouns:
  kettle: {}
  # the kettle's lid is its door in the substrate (opened where the kettle is; what is in
  # it goes in and out only while it is open): "the lid of the kettle" → door(L),
  # door_of(L,K), kettle(K)
  lid: {sort: door, of: door_of}
  # a control of its appliance: "the switch of the kettle" → control_of(S,K)
  switch: {of: control_of}
  water: {plural: water}

adjectives:
  boiling: {fluent: boiling}    # holds(boiling(K),T): the state "the kettle will boil" starts

verbs:
  boil:
    senses:
      # "Boil the water.": make it hot (what the taught rules say makes water hot)
      - {frame: [theme], goal: ["hot(Theme)"]}
      # "the kettle will boil", "… will stop boiling": the happening
      - {frame: [], state: "boiling(Subject)"}
