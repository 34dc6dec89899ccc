"""The last message heard from each neighbour: a newer stamp replaces an older one, so
messages that arrive out of order never roll a neighbour back
(`crates/intervade-node/src/inbox.rs`)."""

from __future__ import annotations

from typing import Dict, List, Tuple

from intervade import Message


class Inbox:
    """Latest message per sender."""

    def __init__(self) -> None:
        self._latest: Dict[int, Tuple[float, Message]] = {}

    def hear(self, m: Message) -> None:
        """Keeps `m` if it is newer than what was heard from its sender."""
        stamp = m.state.time
        held = self._latest.get(m.id)
        if held is None or held[0] < stamp:
            self._latest[m.id] = (stamp, m)

    def __len__(self) -> int:
        """Senders heard from."""
        return len(self._latest)

    def messages(self) -> List[Message]:
        """The latest messages, by sender id."""
        return [self._latest[k][1] for k in sorted(self._latest)]
