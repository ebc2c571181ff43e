string phrase
string action
float32 confidence
# where the other-check was unsure: the in-domain action to confirm before acting or refusing
string closest
Slot[] slots
