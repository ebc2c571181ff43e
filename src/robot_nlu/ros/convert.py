"""Library values <-> robot_nlu messages, and the never-failing Parse handler."""
from __future__ import annotations

import traceback
from typing import Callable, Sequence

import rospy

from robot_nlu.msg import Command as CommandMsg
from robot_nlu.msg import Slot as SlotMsg
from robot_nlu.srv import ParseResponse

from ..types import Command, Slot


def command_to_msg(command: Command) -> CommandMsg:
    return CommandMsg(phrase=command.phrase, action=command.action,
                      confidence=float(command.confidence),
                      slots=[SlotMsg(name=s.name, value=s.value, referent=s.referent)
                             for s in command.slots])


def msg_to_command(msg: CommandMsg) -> Command:
    return Command(action=msg.action, phrase=msg.phrase, confidence=msg.confidence,
                   slots=[Slot(s.name, s.value, s.referent) for s in msg.slots])


def parse_handler(parse: Callable[[str, str], Sequence[Command]]):
    """Wraps ``parse(text, domain)`` so that every request gets a response.

    A ValueError is the parser's way of saying the request is bad (empty, too long, unknown
    domain): it becomes ``ok: false`` with its message. Anything else is a bug, logged with
    its traceback, and still answered, so the service never dies on a request.
    """
    def handle(req):
        try:
            commands = parse(req.text, req.domain)
            return ParseResponse(commands=[command_to_msg(c) for c in commands], ok=True, error="")
        except ValueError as exc:
            return ParseResponse(commands=[], ok=False, error=str(exc))
        except Exception as exc:  # noqa: BLE001 - the service must answer every request
            rospy.logerr("parse failed on %r:\n%s", req.text[:200], traceback.format_exc())
            return ParseResponse(commands=[], ok=False, error=f"internal error: {exc}")
    return handle
