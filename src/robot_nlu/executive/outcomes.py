"""How an instruction ends, as the executive publishes it on ``~result``."""
from __future__ import annotations

from enum import Enum


class Outcome(str, Enum):
    """A str, so it goes into JSON and compares with the plain strings clients read."""
    SUCCEEDED = "succeeded"            # every command done
    FAILED = "failed"                  # a skill said it could not
    CLARIFY = "clarify"                # something was not clear enough to do (said on ~say)
    NOT_UNDERSTOOD = "not_understood"  # no commands came out (bad input, or the NLU is down)
    PREEMPTED = "preempted"            # cancelled
    DROPPED = "dropped"                # never started: the queue was full

    @property
    def state(self) -> str:
        """The name of its terminal state in the SMACH machine (smach_viewer shows it); the
        clarify outcome's is Unclear, since Clarify is the state that asks."""
        if self is Outcome.CLARIFY:
            return "Unclear"
        return "".join(part.capitalize() for part in self.value.split("_"))

