string phrase
string action
float32 confidence
Slot[] slots
