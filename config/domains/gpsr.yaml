# RoboCup@Home General Purpose Service Robot, as in shared/docs/annotation.md.
name: gpsr
# keyword: slot values are the keywords as said, without leading articles or possessives.
span_style: keyword
other_action: other
slots: [object, person, source, destination, what_to_tell]
actions:
  motion: [destination, source]
  meet: [person, destination]
  grasp: [object, source]
  place: [object, destination]
  take: [object, source, destination, person]
  tell: [what_to_tell, person, destination, object]
  answer: [person, destination]
  find: [object, person, destination]
  guide: [person, source, destination]
  follow: [person, source, destination]
# Which slots a pronoun of each kind may refer back to, most recent first.
antecedents:
  object: [object]
  person: [person]
  place: [destination, source]
