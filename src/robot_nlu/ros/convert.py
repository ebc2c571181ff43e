"""Library values <-> robot_nlu messages, and the never-failing Parse handler."""
from __future__ import annotations

import traceback
from typing import Callable, Sequence

import rospy

from robot_nlu.data.records import Command, Slot
from robot_nlu.msg import Command as CommandMsg
from robot_nlu.msg import Slot as SlotMsg
from robot_nlu.nlu.limits import MAX_REQUEST_BYTES, STOPPING, check_text, preview
from robot_nlu.srv import ParseResponse


def bounded(service_class, max_bytes: int = MAX_REQUEST_BYTES):
    """``service_class`` whose requests bigger than ``max_bytes`` are not unpacked: they arrive
    empty with ``oversized`` set to their size, so the handler can refuse them with a message
    (rospy has no limit of its own, and unpacks a request before any handler sees it)."""
    Request = bounded_message(service_class._request_class, max_bytes)
    return type(service_class.__name__, (), {"_type": service_class._type, "_md5sum": service_class._md5sum,
                                              "_request_class": Request,
                                              "_response_class": service_class._response_class})


def bounded_message(message_class, max_bytes: int = MAX_REQUEST_BYTES):
    """``message_class`` (for a Subscriber) whose messages bigger than ``max_bytes`` are not
    unpacked: they arrive empty with ``oversized`` set to their size, as ``bounded`` does for
    service requests (a 100 MB std_msgs/String would otherwise become a 100 MB str)."""
    class Bounded(message_class):
        __slots__ = ("oversized",)

        def __init__(self, *args, **kwds):
            super().__init__(*args, **kwds)
            self.oversized = 0

        def deserialize(self, buff):
            if len(buff) > max_bytes:
                self.oversized = len(buff)
                return self
            return super().deserialize(buff)

    Bounded.__name__ = Bounded.__qualname__ = message_class.__name__
    Bounded.max_bytes = max_bytes
    return Bounded


def too_big(request) -> str:
    """The refusal for an oversized request ("" for one within the limit)."""
    size = getattr(request, "oversized", 0)
    return f"request too large: {size} bytes (limit {getattr(request, 'max_bytes', MAX_REQUEST_BYTES)})" if size else ""


def command_to_msg(command: Command) -> CommandMsg:
    return CommandMsg(phrase=command.phrase, action=command.action,
                      confidence=float(command.confidence), closest=command.closest,
                      slots=[SlotMsg(name=s.name, value=s.value, referent=s.referent, grounded=s.grounded,
                                     grounded_score=float(s.grounded_score)) for s in command.slots])


def msg_to_command(msg: CommandMsg) -> Command:
    return Command(action=msg.action, phrase=msg.phrase, confidence=msg.confidence, closest=msg.closest,
                   slots=[Slot(s.name, s.value, s.referent, s.grounded, float(s.grounded_score)) for s in msg.slots])


def safe_parse(parse: Callable[[str, str], Sequence[Command]], text: str, domain: str = ""
               ) -> tuple[list[Command], bool, str]:
    """``(commands, ok, error)`` for any input; never raises.

    A ValueError is the parser's way of saying the request is bad (empty, too long, unknown
    domain): ``ok`` is false with its message. Anything else is a bug, logged with its
    traceback, and still answered, so the node never dies on a request.
    """
    refused = check_text(text)
    if refused:
        return [], False, refused
    try:
        return list(parse(text, domain)), True, ""
    except ValueError as exc:
        return [], False, str(exc)
    except STOPPING:
        raise
    # A bug, or native code's BaseException (a Rust panic in the tokenizer): still answered.
    except BaseException as exc:  # noqa: B036 - every request gets an answer
        rospy.logerr("parse failed on %r:\n%s", preview(text), traceback.format_exc())
        return [], False, f"internal error: {type(exc).__name__}: {preview(str(exc))}"


def parse_handler(parse: Callable[[str, str], Sequence[Command]]):
    """A robot_nlu/Parse service handler over ``parse(text, domain)``."""
    def handle(req):
        if too_big(req):
            return ParseResponse(commands=[], ok=False, error=too_big(req))
        commands, ok, error = safe_parse(parse, req.text, req.domain)
        return ParseResponse(commands=[command_to_msg(c) for c in commands], ok=ok, error=error)
    return handle
