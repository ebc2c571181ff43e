# HuRIC 2.1 FrameNet frames -> RoCKIn / ERL FBM3 commands (robot_nlu.data.huric.load_mapping).
# Values are the spans exactly as annotated (with articles and prepositions). This mapping
# reproduces data/fbm3_huric_rockin1.jsonl from data/huric/rockin1_dev.jsonl.
# Every frame not listed (Being_located, Releasing, Inspecting, ...) becomes an OTHER phrase.
# Releasing ("drop the vase") stays OTHER as in the benchmark's gold; Arriving ("enter the
# kitchen") and Manipulation ("grasp the book", train.jsonl only) are MOTION and TAKING.
domain: fbm3
frames:
  Motion:
    action: MOTION
    # Source ("away from the oven"), Area, Direction and the mover are not FBM3 arguments.
    elements: {Goal: goal, Path: path}
  Locating:
    action: SEARCHING
    elements: {Sought_entity: theme, Theme: theme, Ground: ground}
  Taking:
    action: TAKING
    elements: {Theme: theme, Source: source}
  Placing:
    action: PLACING
    elements: {Theme: theme, Goal: goal}
  Arriving:
    action: MOTION
    elements: {Goal: goal, Path: path}
  Manipulation:
    action: TAKING
    elements: {Entity: theme}
  Bringing:
    action: BRINGING
    elements: {Theme: theme, Goal: goal, Source: source, Beneficiary: beneficiary, Recipient: beneficiary}
  Giving:
    action: BRINGING
    elements: {Theme: theme, Goal: goal, Source: source, Beneficiary: beneficiary, Recipient: beneficiary}

# Elements of OTHER frames kept as mentions when a later pronoun points back at them.
mentions:
  Being_located: {Theme: theme, Location: ground, Place: ground}
  Being_in_category: {Item: theme}
  Inspecting: {Ground: theme}
  Change_operational_state: {Device: theme}
  Closure: {Containing_object: theme, Container_portal: theme}
  Attaching: {Item: theme, Goal: goal}
  Releasing: {Theme: theme, Goal: goal}
  Perception_active: {Phenomenon: theme}

phrase_before: [can, could, would, will, may, you, please, kindly, i, need, want, really, to, do,
                "n't", think, why, should, must, go]
phrase_after: [please, now]

# Unannotated text holding a verb is an OTHER phrase, less these words at its edges; its noun
# groups may be mentions: a `thing`, a `place` after a preposition.
glue: [and, then, robot, hey, listen, sorry, please, thank, thanks, you, okay, ok, so, well, um, uh]
context_mentions: {thing: theme, place: ground}
