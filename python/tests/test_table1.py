"""The seed report's Table 1 (twin of crates/intervade/tests/table1.rs): the geometric
inclusion test gives each case's result, "1", "[0,1]" or "0". Vectors read from
crates/intervade/tests/data/table1.json."""

from __future__ import annotations

import json
import math

import pytest

import intervade as iv
from conftest import ROOT

TABLE1 = json.loads((ROOT / "crates" / "intervade" / "tests" / "data" / "table1.json").read_text())


def sector(origin, spec) -> iv.Sector:
    yaw = (math.radians(spec["yaw_deg"][0]), math.radians(spec["yaw_deg"][1]))
    return iv.Sector(origin, tuple(spec["range"]), yaw, 0.0)


def test_the_table_has_the_reports_three_results() -> None:
    assert [c["result"] for c in TABLE1["cases"]] == ["1", "[0,1]", "0"]


@pytest.mark.parametrize("case", TABLE1["cases"], ids=["disjoint", "partial", "contained"])
def test_table1_results_match_the_report(case) -> None:
    primary = sector((0.0, 0.0, 0.0), case["primary"])
    secondary = sector(case["secondary_origin"], case["secondary"])
    got = iv.test_sector_sector(primary, secondary)
    assert str(got) == case["result"]
    assert got == iv.Inclusion.parse(case["result"])


def test_inclusion_enum() -> None:
    assert (str(iv.Inclusion.FREE), str(iv.Inclusion.UNDECIDED), str(iv.Inclusion.COLLIDING)) == ("1", "[0,1]", "0")
    assert repr(iv.Inclusion.FREE) == "Inclusion.FREE"
    assert iv.Inclusion.FREE.is_free and not iv.Inclusion.UNDECIDED.is_free
    assert iv.Inclusion.FREE != iv.Inclusion.COLLIDING
    assert len({iv.Inclusion.FREE, iv.Inclusion.FREE, iv.Inclusion.COLLIDING}) == 2
    assert iv.Inclusion.FREE.and_(iv.Inclusion.UNDECIDED) == iv.Inclusion.UNDECIDED
    assert iv.Inclusion.UNDECIDED.and_(iv.Inclusion.COLLIDING) == iv.Inclusion.COLLIDING
    with pytest.raises(ValueError, match="inclusion"):
        iv.Inclusion.parse("2")


def test_non_coplanar_sectors_are_rejected_by_the_geometric_test() -> None:
    a = iv.Sector((0, 0, 0), (0.5, 1.0), (0.0, 1.0), (0.1, 0.2))
    b = iv.Sector((2, 0, 0), (0.5, 1.0), (0.0, 1.0))
    with pytest.raises(iv.IntervadeError) as e:
        iv.test_sector_sector(a, b)
    assert e.value.field == "sector.pitch"


def test_sector_of_commands_is_range_speed_times_dt() -> None:
    b = iv.CommandBox((1.0, 2.0), (0.0, 0.5))
    s = iv.Sector.of_commands((1.0, 2.0, 3.0), b, 0.5)
    assert s.range.lo <= 0.5 and s.range.hi >= 1.0
    assert (s.range.lo, s.range.hi) == pytest.approx((0.5, 1.0))
    assert s.origin == (1.0, 2.0, 3.0)
