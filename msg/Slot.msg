string name
string value
# what a pronoun or "there" points at; empty if nothing
string referent
# the arena entity the value (or its referent) names, as KIND:NAME ("placement:kitchen table",
# "category:drink", "name:mary"); empty where nothing matches or the server has no arena
string grounded
# how sure the grounding is: 1 exact, lower for lemma, modifier and fuzzy matches
float32 grounded_score
