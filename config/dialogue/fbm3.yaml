# The Clarify state's questions for FBM3 commands (see gpsr.yaml beside it).
questions:
  theme: {default: "What should I {verb}?", BRINGING: "What should I bring?", TAKING: "What should I take?",
          PLACING: "What should I put down?", SEARCHING: "What should I look for?"}
  goal: {default: "Where should I go?", BRINGING: "Where should I bring the {theme}?",
         PLACING: "Where should I put the {theme}?"}
  source: {default: "Where should I get the {theme}?"}
  ground: {default: "Where should I look?"}
  beneficiary: {default: "Whom is it for?"}
  path: {default: "Which way should I go?"}
unknown: "I do not know {value}."
options: "Which one do you mean, {options}?"
option: "Do you mean the {option}?"
unsure: 0.6
confirm: "Do you want me to {phrase}?"
plan: "I will {plan}. Shall I?"
again: "Sorry, I did not get that."
# FBM3 commands are scored as said (the benchmark has no map): no place is asked about.
ask_ungrounded: []
max_failed_answers: 2
# Questions one instruction may take in all, before it is given up (clarify).
max_questions: 4
