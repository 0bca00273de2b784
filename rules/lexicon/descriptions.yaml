# Words that describe people and rank things (RoboCup@Home GPSR Categories II and III).
#
# People by gesture, pose and gender: "a person waving", "the sitting person", "a woman".
# A world says them of its people (`gesture: waving`, `pose: sitting`, `gender: female`),
# which gives the facts waving(alex), sitting(alex), female(alex). `after: true` lets the
# word follow its noun ("a person sitting"). A pose is a noun too, to count by:
# "how many people in the kitchen are sitting".
#
# Superlatives rank the things of a phrase by a measure of the world's objects (a world's
# object keys weight, volume, width, position: the facts measure(O,weight,N)):
# "the three heaviest objects on the side table", "the left most object". `ranks: M`
# names the measure, `most: true` picks the greatest (else the least). "The heaviest
# fruit on the bookcase" is a fruit on the bookcase that fewer than one fruit on the
# bookcase outweighs (fewer than three for "the three heaviest"): the comparison is over
# the phrase's own description, at time 0 (where the things are when the robot looks).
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
  biggest: {ranks: volume, most: true}
  largest: {predicate: biggest, ranks: volume, most: true}
  smallest: {ranks: volume}
  heaviest: {ranks: weight, most: true}
  lightest: {ranks: weight}
  thinnest: {ranks: width}
  left most: {predicate: left_most, ranks: position}
  right most: {predicate: right_most, ranks: position, most: true}
  leftmost: {predicate: left_most, ranks: position}
  rightmost: {predicate: right_most, ranks: position, most: true}

nouns:
  sitting: {plural: sitting, person: true}
  standing: {plural: standing, person: true}
  lying down: {sort: lying, plural: lying down, person: true}
  male: {plural: male, person: true, sort: male}
  female: {plural: female, person: true, sort: female}
