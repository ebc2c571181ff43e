"""What Whisper is told before it hears a command: a few example commands in the arena's
words. Whisper reads its prompt as text said before, so a list of words ("kitchen, coke,
mary, ...") makes it expect a list, while sentences shaped like commands make it expect a
command and spell the arena's names and objects as the parser knows them.
"""
from __future__ import annotations

from itertools import cycle, islice
from typing import Sequence

TEMPLATES = (
    "Go to the {room}, find the {object} and bring it to {name}.",
    "Take the {object} from the {placement} and put it on the {placement2}.",
    "Meet {name} in the {room2} and guide them to the {location}.",
    "Look for {name2} at the {placement3} and tell them what time it is.",
)


def _take(items: Sequence[str], start: int, n: int) -> list[str]:
    return list(islice(cycle(items), start, start + n)) if items else ["thing"] * n


def command_prompt(arena, sentences: int = 3) -> str:
    """``sentences`` example commands that between them name different rooms, places, people
    and objects of ``arena`` (the first ones of each list, which a team puts first)."""
    out = []
    for i, template in enumerate(islice(cycle(TEMPLATES), sentences)):
        rooms, places = _take(arena.rooms, 2 * i, 2), _take(arena.placements, 3 * i, 3)
        names, objects = _take(arena.names, 2 * i, 2), _take(arena.objects, i, 1)
        locations = list(arena.locations) or list(arena.placements) or ["door"]
        out.append(template.format(room=rooms[0], room2=rooms[1], placement=places[0], placement2=places[1],
                                   placement3=places[2], name=names[0].capitalize(),
                                   name2=names[1].capitalize(), object=objects[0],
                                   location=locations[i % len(locations)]))
    return " ".join(out)
