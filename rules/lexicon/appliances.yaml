# Appliances and what they do (issue 12): the microwave oven of the KeJia paper's last
# case study. The words only; what pressing a button does is taught in sentences
# (rules/transform/actions.yaml), not written here.
#
# A manual speaks of kinds ("food"), a task of things ("the milk"): a world says which
# things are of a kind (`category: food`), so a rule taught for food applies to them.
lexicon: 1

nouns:
  microwave: {}
  oven: {sort: microwave}
  milk: {plural: milk}
  bread: {plural: bread}
  start button: {of: control_of}   # "the start button of the microwave": control_of(B,M)
  pause button: {of: control_of}
  display: {}

adjectives:
  heating: {fluent: heating}    # holds(heating(M),T): the state "the microwave will heat" starts
  hot: {fluent: hot}
  locked: {fluent: locked}      # "only if the door is not locked"

verbs:
  heat:
    senses:
      # "Heat the milk.": make it hot (what taught rules say makes things hot)
      - {frame: [theme], goal: ["hot(Theme)"]}
      # "the microwave will heat", "… will stop heating": the happening
      - {frame: [], state: "heating(Subject)"}
