# The RoboCup@Home GPSR arena vocabulary (objects, categories, rooms, placements,
# beacons and names), written from ../shared/gpsr/data (GPSRCmdGen entity lists, MIT).
# Objects named in the plural (crackers, noodles) are the names of one object each.
lexicon: 1

nouns:
  # categories
  cleaning stuff: {plural: "cleaning stuff"}
  container: {}
  cutlery: {plural: "cutlery"}
  drink: {}
  food: {plural: "food"}
  fruit: {}
  snack: {}
  tableware: {plural: "tableware"}
  # objects
  cloth: {}
  scrubby: {}
  sponge: {}
  cascade pod: {}
  tray: {}
  basket: {}
  bag: {}
  fork: {}
  knife: {}
  spoon: {}
  chocolate drink: {}
  coke: {}
  grape juice: {}
  orange juice: {}
  sprite: {}
  cereal: {}
  noodles: {plural: "noodles"}
  sausages: {plural: "sausages"}
  apple: {}
  orange: {}
  paprika: {}
  pringles: {plural: "pringles"}
  crackers: {plural: "crackers"}
  potato chips: {plural: "potato chips"}
  dish: {}
  bowl: {}
  cup: {}
  # rooms and places
  corridor: {}
  entrance: {}
  bedroom: {}
  bed: {}
  side table: {}
  desk: {}
  dining room: {}
  dining table: {}
  living room: {}
  exit: {}
  couch: {}
  end table: {}
  bookcase: {}
  kitchen: {}
  cupboard: {}
  storage table: {}
  sink: {}
  counter: {}
  dishwasher: {}
  # gestures (Gestures.xml): things one sees people do, not things in the world
  waving: {term: gesture(waving)}
  raising their left arm: {term: gesture(raising_left_arm)}
  raising their right arm: {term: gesture(raising_right_arm)}
  pointing: {term: gesture(pointing)}
  left: {term: left}
  right: {term: right}
  date: {term: date}
  # what one tells of a person (Category II): placeholders where the world cannot know
  gender: {term: "gender(Of)"}
  pose: {term: "pose(Of)"}
  # people
  girl: {gender: female, sort: female}   # no world says age: a girl is a female person
  boy: {gender: male, sort: male}

names:
  Alex: {}
  Charlie: {}
  Elizabeth: {gender: female}
  Francis: {}
  James: {gender: male}
  Jennifer: {gender: female}
  John: {gender: male}
  Linda: {gender: female}
  Mary: {gender: female}
  Michael: {gender: male}
  Patricia: {gender: female}
  Robert: {gender: male}
  Robin: {}
  Skyler: {}
  William: {gender: male}
