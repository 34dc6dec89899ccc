"""The asynchronous protocol's premise, tried on random senders (twin of
crates/intervade-swarm/tests/asynchronous.rs, the same generator and cases): what
`sender_state` makes of a message holds the sender's true state at the receiver's `now`,
and the random mover from that state holds its true path over the horizon, whatever it did
after its command, for any true age and any clock offsets within the bound. The senders
are driven by their own steps, at their own phase, with extreme changes (full rate) as
often as random ones.

5 000 cases here against the Rust test's 100 000: each costs ~0.3 ms through the bindings
(the Rust test's share of its run is ~10 µs). The horizon check uses `Secondary.bounds(τ)`,
the box over [0, τ] (Python has no per-instant reach; τ = 0 is the check of `now` above), so it is weaker by
that hull."""

from __future__ import annotations

import math
from typing import List, Tuple

import intervade as iv
from intervade.node.rng import XorShift

Vec = Tuple[float, float, float]


def limits(n: XorShift) -> iv.Limits:
    """A sender's limits, drawn wide: slow to fast, gentle to holonomic."""
    u = lambda: 0.5 * (n.signed() + 1.0)  # noqa: E731
    speed_max = 0.5 + 2.5 * u()
    speed_min = 0.2 * speed_max * u() if u() < 0.3 else 0.0
    return iv.Limits(
        speed_min=speed_min,
        speed_max=speed_max,
        accel_max=0.2 + 6.0 * u(),
        yaw_rate_max=0.2 + 5.0 * u(),
        pitch_rate_max=0.2 + 3.0 * u(),
        pitch_max=0.1 + 1.4 * u(),
    )


def next_command(c: iv.Command, l: iv.Limits, dt: float, n: XorShift) -> iv.Command:
    """The next command from `c` within one step of `l`'s rates (an extreme one half the time)."""

    def change() -> float:
        if n.signed() > 0.0:
            return math.copysign(1.0, n.signed())
        return n.signed()

    speed = min(max(c.speed + change() * l.accel_max * dt, l.speed_min), l.speed_max)
    yaw = c.yaw + change() * l.yaw_rate_max * dt
    pitch = min(max(c.pitch + change() * l.pitch_rate_max * dt, -l.pitch_max), l.pitch_max)
    return iv.Command(speed, yaw, pitch)


def within(i: iv.Interval, x: float) -> bool:
    return i.lo <= x <= i.hi


def in_box(b: Tuple[iv.Interval, iv.Interval, iv.Interval], p: Vec) -> bool:
    return all(within(i, x) for i, x in zip(b, p))


def yaw_within(i: iv.Interval, y: float) -> bool:
    """A yaw interval holds `y` up to whole turns."""
    return i.hi - i.lo >= math.tau or any(within(i, y + k * math.tau) for k in range(-4, 5))


def state_at(start: Vec, commands: List[iv.Command], dt: float, t: float) -> Tuple[Vec, iv.Command]:
    """The sender's true position and command at `t`: `commands[k]` from `k·dt` for `dt`."""
    k = min(int(math.floor(t / dt)), len(commands) - 1)
    p = start
    for c in commands[:k]:
        v = c.velocity()
        p = (p[0] + v[0] * dt, p[1] + v[1] * dt, p[2] + v[2] * dt)
    c = commands[k]
    v = c.velocity()
    s = t - k * dt
    return (p[0] + v[0] * s, p[1] + v[1] * s, p[2] + v[2] * s), c


def message(l: iv.Limits, stamp: float, box: List[Tuple[float, float]], before: iv.Command, command) -> iv.Message:
    interval = lambda lo, hi: {"lo": lo, "hi": hi}  # noqa: E731
    return iv.Message.from_dict(
        {
            "id": 1,
            "priority": 0,
            "radius": 0.5,
            "limits": {k: getattr(l, k) for k in ("speed_min", "speed_max", "accel_max", "yaw_rate_max", "pitch_rate_max", "pitch_max")},
            "state": {
                "time": stamp,
                "state": {
                    "position": {a: interval(*b) for a, b in zip("xyz", box)},
                    "speed": interval(before.speed, before.speed),
                    "yaw": interval(before.yaw, before.yaw),
                    "pitch": interval(before.pitch, before.pitch),
                },
            },
            "command": None if command is None else {"speed": command.speed, "yaw": command.yaw, "pitch": command.pitch},
            "continuation": "hold",
        }
    )


def test_a_message_holds_its_sender_now_and_over_the_horizon() -> None:
    n = XorShift(12)
    committed = stale = 0
    cases = 5000
    for case in range(cases):
        l = limits(n)
        dt = 0.05 + 0.45 * 0.5 * (n.signed() + 1.0)
        clock_offset = 0.0 if case % 4 == 0 else 0.4 * dt * 0.5 * (n.signed() + 1.0)
        sender_off, receiver_off = 0.5 * clock_offset * n.signed(), 0.5 * clock_offset * n.signed()
        start = (20.0 * n.signed(), 20.0 * n.signed(), 20.0 * n.signed())
        before = iv.Command(l.speed_min + (l.speed_max - l.speed_min) * 0.5 * (n.signed() + 1.0), 3.0 * n.signed(), 0.0)
        commands = [next_command(before, l, dt, n)]
        for _ in range(12):
            commands.append(next_command(commands[-1], l, dt, n))
        # Stamp: the sender's clock at true time 0 (when it took commands[0]); its state then
        # measured within ±b.
        stamp = 100.0 + sender_off
        b = 0.05 * 0.5 * (n.signed() + 1.0)
        off = (b * n.signed(), b * n.signed(), b * n.signed())
        box = [(x + o - b - 1e-9, x + o + b + 1e-9) for x, o in zip(start, off)]
        m = message(l, stamp, box, before, None if case % 7 == 0 else commands[0])
        # The receiver hears it at true time `age` (>= 0: nothing arrives before it is sent).
        age = 4.0 * dt * 0.5 * (n.signed() + 1.0)
        now = 100.0 + age + receiver_off
        seen, model = iv.sender_state(m, now, dt, clock_offset)
        assert model in ("committed", "stale"), f"case {case}: model {model}"
        committed += model == "committed"
        stale += model == "stale"
        # With or without the command in the message, the sender took commands[0] at true time 0.
        p, c = state_at(start, commands, dt, age)
        assert in_box(seen.position, p), f"case {case} {model}: position {p} not in {seen.position}"
        assert within(seen.speed, c.speed), f"case {case} {model}: speed {c.speed} not in {seen.speed}"
        assert yaw_within(seen.yaw, c.yaw), f"case {case} {model}: yaw {c.yaw} not in {seen.yaw}"
        assert within(seen.pitch, c.pitch), f"case {case} {model}: pitch {c.pitch} not in {seen.pitch}"
        # From now on a random mover from that state holds its path over the horizon.
        mover = iv.Secondary.random(seen, l, dt, 0.0)
        horizon = 3.0 * dt
        for k in range(1, 13):
            tau = horizon * k / 12.0
            bounds = mover.bounds(tau)
            q, _ = state_at(start, commands, dt, age + tau)
            assert in_box(bounds, q), f"case {case} {model}: at +{tau} position {q} not in {bounds}"
    print(f"{committed} committed, {stale} stale")
    assert committed > cases // 2 and stale > cases // 10, f"{committed} committed, {stale} stale"

