"""Scenario texts shared by the tests: the crowded antipodal circle of planar unicycles (the
Python twin of crates/intervade-sim/tests/common/)."""


def planar_circle(count: int, radius: float) -> str:
    """`[agents]` and `[layout]` of an antipodal circle of `count` planar unicycles (radius
    0.5 m, 2 m/s, 2 m/s², 2 rad/s) on a circle of `radius` m."""
    return (
        "[agents]\nradius = 0.5\nspeed_max = 2.0\naccel_max = 2.0\nyaw_rate_max = 2.0\nplanar = true\n"
        f'[layout]\nkind = "circle"\ncount = {count}\nradius = {radius!r}\n'
    )
