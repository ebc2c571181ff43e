# What gpsr_executive says on ~say (and through sound_play where a team routes it there): reword
# freely, or pass a file of your own with ~voice_file. {object}, {person}, {destination},
# {source}, {what_to_tell}: the command's values (a pronoun's referent where it has one, "me"
# said back as "you"). Of an action's lines the first whose values the command has is said.
will:
  motion: ["I will go to the {destination}.", "I will go there."]
  meet: ["I will meet {person} at the {destination}.", "I will meet {person}."]
  grasp: ["I will pick up the {object} from the {source}.", "I will pick up the {object}."]
  place: ["I will put the {object} on the {destination}.", "I will put it on the {destination}.",
          "I will put the {object} down.", "I will put it down."]
  take: ["I will bring the {object} to {person}.", "I will take the {object} to the {destination}.",
         "I will bring the {object} from the {source}.", "I will bring the {object}."]
  tell: ["I will tell {person} {what_to_tell}.", "I will tell you {what_to_tell}.", "I will tell {person}."]
  answer: ["I will answer {person}'s question.", "I will answer the question."]
  find: ["I will look for the {object} in the {destination}.", "I will look for the {object}.",
         "I will look for {person} in the {destination}.", "I will look for {person}.", "I will look around."]
  guide: ["I will guide {person} to the {destination}.", "I will guide {person}."]
  follow: ["I will follow {person} to the {destination}.", "I will follow {person}."]
could_not:
  motion: ["I could not go to the {destination}.", "I could not get there."]
  meet: ["I could not meet {person}."]
  grasp: ["I could not pick up the {object}."]
  place: ["I could not put the {object} down.", "I could not put it down."]
  take: ["I could not bring the {object} to {person}.", "I could not bring the {object}."]
  tell: ["I could not tell {person}.", "I could not tell you that."]
  answer: ["I could not answer {person}'s question.", "I could not answer the question."]
  find: ["I could not find the {object}.", "I could not find {person}.", "I could not find it."]
  guide: ["I could not guide {person}."]
  follow: ["I could not follow {person}."]
# Said after what could not be done, where the reason is known.
timed_out: "It took too long."
unavailable: "That skill is not available."
skill_busy: "It is still busy with what I asked it before."
went_wrong: "Sorry, something went wrong."
not_understood: "Sorry, I did not understand that."
nlu_down: "Sorry, I did not understand: my language understanding is not answering. Please say it again."
# Something the robot could not do as it was said; {reason} says what (a question came first
# where there is a dialogue).
unclear: "{reason}."
stopped: "Stopped."
done: "Done."
# While it is busy: said at most once a second, however many instructions come.
busy: "I am busy, I will do that next."
queue_full: "My queue is full, please tell me again when I am done."
