# What gpsr_executive's Clarify state asks when a command cannot run as it is, and how it
# reads the answer (executive/clarifying.py). {object}, {person}, {destination}, {source}:
# the command's values (a pronoun's referent where it has one); {value}: the value asked about.
questions:
  object: {default: "What should I {verb}?", take: "What should I bring?", grasp: "What should I pick up?",
           place: "What should I put down?", find: "What should I look for?", tell: "What do you mean?"}
  destination: {default: "Where should I go?", take: "Where should I take the {object}?",
                place: "Where should I put the {object}?", guide: "Where should I take {person}?",
                follow: "Where should I follow {person} to?", find: "Where should I look?",
                meet: "Where should I meet {person}?"}
  source: {default: "Where should I get the {object}?"}
  person: {default: "Who do you mean?", meet: "Whom should I meet?", take: "Whom should I give the {object} to?",
           guide: "Whom should I guide?", follow: "Whom should I follow?", find: "Whom should I look for?",
           answer: "Whose question should I answer?", tell: "Whom should I tell?"}
  what_to_tell: {default: "What should I tell?"}
# Said before the question when the value was said but is not in the arena.
unknown: "I do not know the {value}."
# With close entities of the arena for the value: a question with options.
options: "Which one do you mean, {options}?"
option: "Do you mean the {option}?"
# A command the other-check was unsure of (confidence below `unsure`): confirmed before it runs.
unsure: 0.6
confirm: "Do you want me to {phrase}?"
# The whole instruction said back before anything runs (gpsr_executive ~confirm, off by default).
plan: "I will {plan}. Shall I?"
again: "Sorry, I did not get that."
# Slots whose value must be a place of the arena for the skill to go there.
ask_ungrounded: [destination, source]
max_failed_answers: 2
# Questions one instruction may take in all, before it is given up (clarify).
max_questions: 4
