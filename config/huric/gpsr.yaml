# HuRIC 2.1 FrameNet frames -> GPSR commands (read by robot_nlu.data.huric.load_mapping).
# A frame listed under `frames` becomes a command of `action`; each of its frame elements
# listed under `elements` becomes that slot; elements not listed stay in the phrase, tagged O.
# Every frame not listed (Being_located, Inspecting, Change_operational_state, ...) becomes an
# `other` phrase without slots. Arriving ("enter the kitchen"), Manipulation ("grasp the book")
# and Releasing ("leave the book in the bedroom") are what GPSR calls motion, grasp and place.
domain: gpsr
frames:
  Motion:
    action: motion
    # Path ("through the main door", "along the wall") is a via-point; GPSR has no slot for it,
    # so it stays in the phrase untagged. Direction, Manner, Area and the mover (Theme) too.
    elements: {Goal: destination, Source: source}
  Locating:
    action: find
    # object, or person when the sought head word names a person (see `person` below).
    elements: {Sought_entity: object, Theme: object, Ground: destination}
  Taking:
    action: grasp
    elements: {Theme: object, Source: source}
    # fetched with no one named is brought all the same (annotation.md, item 9 of "People's own
    # words"); a later command that delivers it keeps this a grasp
    verbs: {get: take, fetch: take, retrieve: take}
  Placing:
    action: place
    elements: {Theme: object, Goal: destination}
  Bringing:
    action: take
    elements: {Theme: object, Goal: destination, Source: source, Beneficiary: person, Recipient: person}
  Giving:
    action: take
    elements: {Theme: object, Goal: destination, Source: source, Beneficiary: person, Recipient: person}
  Arriving:
    action: motion
    elements: {Goal: destination}
  Manipulation:
    action: grasp
    elements: {Entity: object}
  Releasing:
    action: place
    elements: {Theme: object, Goal: destination}
  Cotheme:
    action: follow
    # Path ("around the house") is dropped like Motion's: no via-point slot.
    elements: {Cotheme: person, Goal: destination, Source: source}

# Where an object lies, said after it inside HuRIC's Theme ("the coke that is in the kitchen"),
# is the command's own slot in GPSR, as the generator and annotation.md (item 5 of "People's own
# words") say it, where those words name a place of the arena: object=coke, source=kitchen; after
# one of its objects the phrase is a relation ("take the knife on the cutting board", a cutting
# board being a dish: object=knife on the cutting board). Relations to another thing ("the beer pack near the door", "the cup in front of the tv") stay
# one span; so does a place after a relation ("the glass near the book on the table" -> object
# "glass near the book", source "table", as the generator's related objects say it). A second
# place ends the first: "the cover on the bed in the bedroom" -> source "bed".
object_place:
  slot: object
  prepositions: [on, in, inside, on top of, at, under, underneath]
  # said between the object and where it lies (the grammar's $lying)
  between: [that is, which is, that are, which are, "that's", lying, standing, sitting, resting,
            kept, left, placed]
  relations: [in front of, on the left of, on the right of, at the left of, at the right of,
              on the side of, at the side of, at the end of, in the middle of, at the back of,
              on the back of, in the back of, at the front of, in the corner of]
  # only where the words after the preposition name a place of this arena (a room, placement or
  # location, or the head noun of one; not one of its objects) are they the command's place
  arena: default
  into: {grasp: source, take: source, find: destination}

# Elements of `other` frames that may name what a later pronoun points back at ("there are some
# napkins on the table, can you bring them here"): kept as Instruction.mentions only when a
# later command's pronoun resolves to them.
mentions:
  Being_located: {Theme: object, Location: destination, Place: destination}
  Being_in_category: {Item: object}
  Inspecting: {Ground: object}
  Change_operational_state: {Device: object}
  Closure: {Containing_object: object, Container_portal: object}
  Attaching: {Item: object, Goal: destination}
  Perception_active: {Phenomenon: object}

# An element mapped to `replaces` whose head word is one of `words` (or an arena name) is the
# `slot` instead, where the command's action allows it (find a person, mentions of people).
person:
  slot: person
  replaces: object
  arena: default
  words: [me, us, him, her, myself, person, people, man, woman, men, women, guy, guys, girl, boy,
          lady, gentleman, child, kid, visitor, guest, someone, somebody, father, mother, dad, mum,
          mom, sister, brother, friend, postman, daniel, daniele, marco, john, mark, martina,
          michael, vittorio]

# Keyword style: leading words dropped from a slot value (they stay in the phrase, tagged O),
# longest first, repeatedly, never the value's last word ("to me" -> "me", "her" stays "her").
strip_leading: [the, a, an, some, my, your, his, her, their, our, its, this, that, these, those,
                to, into, in, on, onto, at, from, for, of, with, near, by, inside, towards, toward,
                off, out, under, over, behind, beside, along, through, across, around, via, up, down,
                next to, close to, in front of, on top of, out of, away from, near to, over to]

# Words of the request said just before a command's lexical unit ("could you please bring")
# or just after its last element ("... please"): part of its phrase, as the generator's $ask.
phrase_before: [can, could, would, will, may, you, please, kindly, i, need, want, really, to, do,
                "n't", think, why, should, must, go]
phrase_after: [please, now]

# Unannotated text holding a verb ("i lost my ring in the living room", "and clean the mirror")
# is an `other` phrase, less these words at its edges; its noun groups may be mentions: a
# `thing` (or a person, by `person`), a `place` after a preposition.
glue: [and, then, robot, hey, listen, sorry, please, thank, thanks, you, okay, ok, so, well, um, uh]
context_mentions: {thing: object, place: destination}
