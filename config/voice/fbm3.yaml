# What gpsr_executive says on ~say for FBM3 (see gpsr.yaml beside this file). FBM3 values are
# the spans as said, with their articles and prepositions: {goal} is "to the kitchen".
will:
  MOTION: ["I will go {goal}.", "I will go there."]
  SEARCHING: ["I will look for {theme} {ground}.", "I will look for {theme}.", "I will look around."]
  TAKING: ["I will take {theme} {source}.", "I will take {theme}."]
  PLACING: ["I will put {theme} {goal}.", "I will put {theme} down."]
  BRINGING: ["I will bring {theme} {goal}.", "I will bring {theme} to {beneficiary}.", "I will bring {theme}."]
could_not:
  MOTION: ["I could not go {goal}.", "I could not get there."]
  SEARCHING: ["I could not find {theme}.", "I could not find it."]
  TAKING: ["I could not take {theme}.", "I could not take it."]
  PLACING: ["I could not put {theme} {goal}.", "I could not put it down."]
  BRINGING: ["I could not bring {theme}.", "I could not bring it."]
timed_out: "It took too long."
unavailable: "That skill is not available."
skill_busy: "It is still busy with what I asked it before."
went_wrong: "Sorry, something went wrong."
not_understood: "Sorry, I did not understand that."
nlu_down: "Sorry, I did not understand: my language understanding is not answering. Please say it again."
unclear: "{reason}."
stopped: "Stopped."
done: "Done."
busy: "I am busy, I will do that next."
queue_full: "My queue is full, please tell me again when I am done."
