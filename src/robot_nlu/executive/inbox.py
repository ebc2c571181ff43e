"""The executive's queue of instructions waiting to be run: bounded, and never silent.

A robot that hears a referee repeat a command must not run it twice, and one that is busy
must not pile up instructions without end; whatever is dropped is handed back so the caller
can say so.
"""
from __future__ import annotations

import collections
import threading
from typing import Callable, Deque, List, Optional


class Inbox:
    def __init__(self, limit: int = 5):
        if limit < 1:
            raise ValueError(f"the instruction queue must hold at least one instruction, got {limit}")
        self.limit = limit
        self._items: Deque[str] = collections.deque()
        self._ready = threading.Condition()

    def put(self, text: str) -> Optional[str]:
        """Queues ``text``; returns it back when the queue is full (it is not queued)."""
        with self._ready:
            if len(self._items) >= self.limit:
                return text
            self._items.append(text)
            self._ready.notify()
            return None

    def get(self, timeout: float, on_take: Callable[[], None] = lambda: None) -> Optional[str]:
        """The oldest instruction, or None when none came within ``timeout`` seconds.
        ``on_take`` runs with the instruction taken and the queue still locked, so that nothing
        (a cancel, say) happens between the two."""
        with self._ready:
            if not self._items:
                self._ready.wait(timeout)
            if not self._items:
                return None
            text = self._items.popleft()
            on_take()
            return text

    def take_newer(self, mark: int, timeout: float) -> Optional[str]:
        """The oldest text that came after the first ``mark`` waiting ones (they stay queued),
        or None within ``timeout`` seconds: an answer to a question, not an instruction said
        before it was asked."""
        with self._ready:
            if len(self._items) <= mark:
                self._ready.wait(timeout)
            if len(self._items) <= mark:
                return None
            text = self._items[mark]
            del self._items[mark]
            return text

    def clear(self, on_clear: Callable[[], None] = lambda: None) -> List[str]:
        """Empties the queue and runs ``on_clear`` before anyone can take from it again; returns
        what was waiting, oldest first."""
        with self._ready:
            items = list(self._items)
            self._items.clear()
            on_clear()
            return items

    def __len__(self) -> int:
        with self._ready:
            return len(self._items)
