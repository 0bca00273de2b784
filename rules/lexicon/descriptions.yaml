# Words that describe people and rank things (RoboCup@Home GPSR Categories II and III).
#
# People by gesture, pose and gender: "a person waving", "the sitting person", "a woman".
# A world says them of its people (`gesture: waving`, `pose: sitting`, `gender: female`),
# which gives the facts waving(alex), sitting(alex), female(alex). `after: true` lets the
# word follow its noun ("a person sitting"). A pose is a noun too, to count by:
# "how many people in the kitchen are sitting".
#
# Superlatives rank the things of a phrase by an attribute of the world's objects
# (weight, size in the GPSR object data): "the three heaviest objects on the side table",
# "the left most object". The predicate names the ranking; a world or substrate that
# knows the objects' weights and sizes defines it (the GPSR object lists give none).
lexicon: 1

adjectives:
  # gestures (Gestures.xml)
  waving: {after: true}
  raising their left arm: {predicate: raising_left_arm, after: true}
  raising their right arm: {predicate: raising_right_arm, after: true}
  pointing: {after: true}
  pointing to the left: {predicate: pointing_left, after: true}
  pointing to the right: {predicate: pointing_right, after: true}
  # poses
  sitting: {after: true}
  standing: {after: true}
  lying: {predicate: lying, after: true}
  lying down: {predicate: lying, after: true}
  # gender
  male: {}
  female: {}
  # superlatives
  biggest: {}
  largest: {predicate: biggest}
  smallest: {}
  heaviest: {}
  lightest: {}
  thinnest: {}
  left most: {predicate: left_most}
  right most: {predicate: right_most}
  leftmost: {predicate: left_most}
  rightmost: {predicate: right_most}

nouns:
  sitting: {plural: sitting, person: true}
  standing: {plural: standing, person: true}
  lying down: {sort: lying, plural: lying down, person: true}
  male: {plural: male, person: true, sort: male}
  female: {plural: female, person: true, sort: female}
