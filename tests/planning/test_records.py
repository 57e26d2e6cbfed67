import json

import pytest

from hyperplan.errors import UserError
from hyperplan.planning.records import FIELD_NAMES, STATUSES, RunRecord


def rec_dict(**over):
    d = {
        "problem": "p1", "run": 0, "status": "exact", "time": 0.25, "length": 3.5,
        "simplified_length": 2.0, "duration": 1.5, "goal_distance": 0.0,
        "cost_over_time": [[0.1, 4.0], [0.2, 3.5]], "checks": 120,
    }
    d.update(over)
    return d


def test_fields_are_the_design_record():
    assert FIELD_NAMES == ("problem", "run", "status", "time", "length", "simplified_length",
                           "duration", "goal_distance", "cost_over_time", "checks")
    assert STATUSES == ("exact", "approximate", "timeout", "crash", "invalid_start", "invalid_goal",
                        "invalid_path")


def test_invalidated_run_is_unsolved_with_unknown_distance():
    r = RunRecord.from_dict(rec_dict()).invalidated()
    assert r.status == "invalid_path" and not r.solved and r.goal_distance is None
    assert r.length == 3.5 and r.time == 0.25
    assert RunRecord.from_dict(r.to_dict()) == r
    with pytest.raises(ValueError):
        r.invalidated()


def test_round_trip_through_json():
    r = RunRecord.from_dict(rec_dict())
    assert r.solved
    back = RunRecord.from_dict(json.loads(json.dumps(r.to_dict())))
    assert back == r
    assert r.to_dict() == rec_dict()


def test_no_path_record():
    r = RunRecord.from_dict(rec_dict(status="crash", length=None, simplified_length=None,
                                     duration=None, goal_distance=None, cost_over_time=[]))
    assert not r.solved and r.goal_distance is None and r.cost_over_time == ()


def test_missing_field_named():
    d = rec_dict()
    del d["goal_distance"]
    with pytest.raises(UserError) as e:
        RunRecord.from_dict(d, file="out/job.json", prefix="records[2].")
    assert e.value.field == "records[2].goal_distance"
    assert str(e.value).startswith("out/job.json: records[2].goal_distance: missing")


def test_unknown_field_named():
    with pytest.raises(UserError) as e:
        RunRecord.from_dict(rec_dict(speed=3))
    assert e.value.field == "speed"


def test_unknown_status_named():
    with pytest.raises(UserError) as e:
        RunRecord.from_dict(rec_dict(status="solved"))
    assert e.value.field == "status" and "'solved'" in str(e.value)


@pytest.mark.parametrize("over, field", [
    ({"goal_distance": 0.5}, "goal_distance"),          # exact must have d = 0
    ({"time": -1.0}, "time"),
    ({"time": float("nan")}, "time"),
    ({"time": None}, "time"),
    ({"time": "1"}, "time"),
    ({"status": "approximate", "goal_distance": float("inf")}, "goal_distance"),
    ({"run": 1.5}, "run"),
    ({"checks": True}, "checks"),
    ({"problem": ""}, "problem"),
    ({"cost_over_time": [[0.2, 1.0], [0.1, 0.5]]}, "cost_over_time[1]"),
    ({"cost_over_time": [[0.2]]}, "cost_over_time[0]"),
    ({"cost_over_time": None}, "cost_over_time"),
])
def test_bad_values_named(over, field):
    with pytest.raises(UserError) as e:
        RunRecord.from_dict(rec_dict(**over))
    assert e.value.field == field


def test_not_a_mapping():
    with pytest.raises(UserError):
        RunRecord.from_dict([1, 2])
