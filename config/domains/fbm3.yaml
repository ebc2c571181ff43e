# RoCKIn / ERL functional benchmark 3 (speech understanding), frame-style arguments.
name: fbm3
# span: slot values are whole spans with articles, adjectives and prepositions.
span_style: span
other_action: OTHER
slots: [goal, path, theme, ground, source, beneficiary]
actions:
  MOTION: [goal, path]
  SEARCHING: [theme, ground]
  TAKING: [theme, source]
  PLACING: [theme, goal]
  BRINGING: [theme, goal, source, beneficiary]
antecedents:
  object: [theme]
  person: [beneficiary]
  place: [goal, ground, source]
