# Plain commands in the arena's words, that a robot must neither refuse nor ask about:
# `bench refusal` says each form with each word of its first list (`{object}`: the arena's
# objects; the other lists are cycled through alongside) and counts the commands called
# `other` and those the robot would ask about first (the band of doubt). A retrained bundle
# whose other-check moved into ordinary commands shows here before a person meets it.
# A voice assistant is asked to "find a restaurant" and "get me a taxi": the indefinite and
# possessive forms are where a robot trained beside such requests refuses a plain command.
gpsr:
  - find the {object}
  - bring me the {object}
  - grasp the {object} from the {placement}
  - put the {object} on the {placement}
  - go to the {room}
  - follow {name}
  - tell me how many {category} there are on the {placement}
  - find a {object}
  - get me a {object}
  - can you find my {object}
fbm3:
  - find the {object}
  - look for the {object} in the {room}
  - bring me the {object}
  - take the {object}
  - put the {object} on the {placement}
  - go to the {room}
  - find a {object}
  - get me a {object}
  - can you find my {object}
