"""The executive's queue of instructions waiting to be run: bounded, and never silent.

A robot that hears a referee repeat a command must not run it twice, and one that is busy
must not pile up instructions without end; whatever is dropped is handed back so the caller
can say so.
"""
from __future__ import annotations

import collections
import threading
from typing import Deque, List, Optional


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

    def get(self, timeout: float) -> Optional[str]:
        """The oldest instruction, or None when none came within ``timeout`` seconds."""
        with self._ready:
            if not self._items:
                self._ready.wait(timeout)
            return self._items.popleft() if self._items else None

    def clear(self) -> List[str]:
        """Empties the queue; returns what was waiting, oldest first."""
        with self._ready:
            items = list(self._items)
            self._items.clear()
            return items

    def __len__(self) -> int:
        with self._ready:
            return len(self._items)
