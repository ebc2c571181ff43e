"""Referents as the parser fills them. The resolution is data.references, below the parser,
because the gold readers fill referents the same way; the modules that take it from here
still can."""
from robot_nlu.data.references import GENERIC_PERSON, resolve, unresolved  # noqa: F401
