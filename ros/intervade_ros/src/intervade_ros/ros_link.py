"""The ROS transport of a node's messages: std_msgs/String carrying the message's JSON (the
Rust codec's, `intervade.node.codec`) on one topic that every robot publishes and
subscribes to (its own messages come back and are dropped by the node)."""

from __future__ import annotations

import collections
import threading
from typing import Deque, List

import rospy
from std_msgs.msg import String


class RosLink:
    """Publisher and subscriber on `topic`; what arrives waits in a queue until `receive`."""

    def __init__(self, topic: str) -> None:
        self._lock = threading.Lock()
        self._queue: Deque[bytes] = collections.deque()
        self._publisher = rospy.Publisher(topic, String, queue_size=100)
        self._subscriber = rospy.Subscriber(topic, String, self._heard, queue_size=1000, tcp_nodelay=True)

    def _heard(self, msg: String) -> None:
        with self._lock:
            self._queue.append(msg.data.encode())

    def send(self, payload: bytes) -> None:
        self._publisher.publish(String(data=payload.decode()))

    def receive(self, now: float) -> List[bytes]:
        with self._lock:
            out = list(self._queue)
            self._queue.clear()
        return out
