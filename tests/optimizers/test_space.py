import json
import math
from pathlib import Path

import numpy as np
import pytest

from hyperplan.errors import UserError
from hyperplan.optimizers.space import Bool, Categorical, Float, Int, SearchSpace, load

ROOT = Path(__file__).resolve().parents[2]
SPEED = ROOT / "configs" / "spaces" / "speed.yaml"
CONVERGENCE = ROOT / "configs" / "spaces" / "convergence.yaml"


def nested_space() -> SearchSpace:
    return SearchSpace([
        Categorical("planner", ["A", "B", "C"], "A"),
        Float("x", 1, 500, 10, log=True, active_when={"planner": ["A", "B"]}),
        Bool("flag", False, active_when={"planner": ["A"]}),
        Int("n", 1, 10000, 100, log=True, active_when={"flag": [True]}),
        Int("k", 0, 3, 0, active_when={"planner": ["C"]}),
    ])


# --- encoding -------------------------------------------------------------

@pytest.mark.parametrize("path", [SPEED, CONVERGENCE])
def test_encode_decode_round_trip_on_paper_spaces(path):
    space = load(path)
    rng = np.random.default_rng(0)
    for _ in range(300):
        config = space.sample(rng)
        assert space.validate(config) == config
        v = space.encode(config)
        back = space.decode(v)
        assert back.keys() == config.keys()
        for k, x in config.items():
            if isinstance(x, float):
                assert math.isclose(back[k], x, rel_tol=1e-12)
            else:
                assert back[k] == x and type(back[k]) is type(x)
        np.testing.assert_allclose(space.encode(back), v, rtol=1e-12, equal_nan=True)
        inactive = [i for i, n in enumerate(space.names) if n not in config]
        assert np.all(np.isnan(v[inactive]))
        assert np.all(np.isfinite(np.delete(v, inactive)))


def test_float_encoding_linear_and_log():
    lin = Float("g", 0, 1, 0.05)
    assert lin.to_unit(0.25) == 0.25 and lin.from_unit(0.25) == 0.25
    log = Float("r", 1, 500, 2.0, log=True)
    assert log.to_unit(1.0) == 0.0 and math.isclose(log.to_unit(500.0), 1.0)
    assert math.isclose(log.from_unit(0.5), math.sqrt(500.0))
    assert log.from_unit(-0.1) == 1.0 and log.from_unit(1.5) == 500.0


def test_int_encoding_gives_each_integer_an_equal_cell_and_rounds_back():
    p = Int("m", 1, 20, 10)
    # 20 integers, each owns 1/20 of [0, 1]
    for k in range(1, 21):
        assert p.from_unit(p.to_unit(k)) == k
        assert math.isclose(p.to_unit(k), (k - 0.5) / 20)
        assert p.from_unit((k - 1) / 20 + 1e-9) == k and p.from_unit(k / 20 - 1e-9) == k
    assert p.from_unit(0.0) == 1 and p.from_unit(1.0) == 20
    space = SearchSpace([p])
    counts = np.bincount([space.sample(np.random.default_rng(s))["m"] for s in range(2000)], minlength=21)
    assert counts[0] == 0 and counts[1:].min() > 60  # ~100 each


def test_log_int_encoding_rounds_back_and_is_log_uniform():
    p = Int("samples_per_batch", 1, 10000, 100, log=True)
    for k in (1, 2, 3, 99, 100, 1347, 9999, 10000):
        assert p.from_unit(p.to_unit(k)) == k
    space = SearchSpace([p])
    rng = np.random.default_rng(1)
    xs = np.array([space.sample(rng)["samples_per_batch"] for _ in range(4000)])
    # on a log axis from 0.5 to 10000.5 each decade gets about a quarter
    frac_small = np.mean(xs <= 10)
    assert 0.2 < frac_small < 0.32


def test_categorical_and_bool_encode_as_index():
    space = nested_space()
    v = space.encode({"planner": "B", "x": 10.0})
    assert v[0] == 1.0 and np.isnan(v[2]) and np.isnan(v[3])
    v = space.encode({"planner": "A", "x": 10.0, "flag": True, "n": 5})
    assert v[2] == 1.0
    assert space.decode([0, 0.5, 0.0, 0.3, np.nan]) == {"planner": "A", "x": space["x"].from_unit(0.5),
                                                           "flag": False}


def test_decode_ignores_inactive_dims_and_rejects_nan_in_active_ones():
    space = nested_space()
    assert space.decode([2, 0.3, 1, 0.9, 1 / 8]) == {"planner": "C", "k": 0}
    with pytest.raises(ValueError, match="'x' is active but its value is NaN"):
        space.decode([0, np.nan, 0, 0, 0])
    with pytest.raises(ValueError, match="length 5"):
        space.decode([0, 0])


def test_sampling_is_reproducible_from_the_seed():
    space = load(SPEED)
    a = [space.sample(np.random.default_rng(7)) for _ in range(3)]
    b = [space.sample(np.random.default_rng(7)) for _ in range(3)]
    assert a == b
    r1, r2 = np.random.default_rng(3), np.random.default_rng(3)
    assert [space.sample(r1) for _ in range(50)] == [space.sample(r2) for _ in range(50)]


# --- conditions -------------------------------------------------------------

def test_active_and_inactive_and_nested_conditions():
    space = nested_space()
    assert space.active_names({"planner": "A", "flag": True}) == ["planner", "x", "flag", "n"]
    assert space.active_names({"planner": "A", "flag": False}) == ["planner", "x", "flag"]
    # n's parent flag is inactive under B, so n is inactive whatever flag says
    assert space.active_names({"planner": "B", "flag": True}) == ["planner", "x"]
    assert space.active_names({"planner": "C"}) == ["planner", "k"]
    assert space.default_config() == {"planner": "A", "x": 10.0, "flag": False}
    rng = np.random.default_rng(0)
    seen = set()
    for _ in range(400):
        c = space.sample(rng)
        seen.add(tuple(c))
        if "n" in c:
            assert c["planner"] == "A" and c["flag"] is True
    assert seen == {("planner", "x", "flag"), ("planner", "x", "flag", "n"), ("planner", "x"),
                    ("planner", "k")}


def test_active_names_needs_the_deciding_parents():
    space = nested_space()
    with pytest.raises(UserError, match="missing value for parameter 'planner', which decides whether 'x' is active"):
        space.active_names({})
    assert space.is_active("k", {"planner": "C"}) and not space.is_active("k", {"planner": "A", "flag": False})


def test_conditions_declared_in_any_order_and_on_several_parents():
    space = SearchSpace([
        Int("n", 1, 5, 1, active_when={"flag": [True], "planner": ["A"]}),
        Bool("flag", True),
        Categorical("planner", ["A", "B"], "A"),
    ])
    assert space.names == ("n", "flag", "planner")
    assert space.default_config() == {"n": 1, "flag": True, "planner": "A"}
    assert space.active_names({"flag": True, "planner": "B"}) == ["flag", "planner"]
    assert space.active_names({"flag": False, "planner": "A"}) == ["flag", "planner"]


def test_integer_choices_and_bool_choices_are_kept_apart():
    space = SearchSpace([Categorical("v", [0, 1, 2, 3], 0), Bool("b", True)])
    assert space.validate({"v": 1, "b": True}) == {"v": 1, "b": True}
    with pytest.raises(UserError, match=r"v: true is not one of \[0, 1, 2, 3\]"):
        space.validate({"v": True, "b": True})
    with pytest.raises(UserError, match="b: expected true or false, got 1"):
        space.validate({"v": 1, "b": 1})


# --- validate ---------------------------------------------------------------

def test_validate_reports_unknown_missing_and_inactive_parameters():
    space = nested_space()
    with pytest.raises(UserError, match="unknown parameter 'y'; known parameters: planner, x, flag, n, k"):
        space.validate({"planner": "C", "k": 1, "y": 2})
    with pytest.raises(UserError, match=r"missing value for parameter 'x' \(float in \[1.0, 500.0\] \(log\)\)"):
        space.validate({"planner": "B"})
    with pytest.raises(UserError, match=r"parameter 'k' is set but inactive; it is used only when "
                                        r"planner in \[C\]"):
        space.validate({"planner": "B", "x": 3.0, "k": 1})
    with pytest.raises(UserError, match=r"x: 600 is outside \[1.0, 500.0\]"):
        space.validate({"planner": "B", "x": 600})
    with pytest.raises(UserError, match=r"k: expected an integer in \[0, 3\], got 1.5"):
        space.validate({"planner": "C", "k": 1.5})
    with pytest.raises(UserError, match=r"planner: D is not one of \[A, B, C\]"):
        space.validate({"planner": "D"})
    err = pytest.raises(UserError, space.validate, {"planner": "B"}, file="best.yaml").value
    assert str(err).startswith("best.yaml: x: missing value")


# --- declaration errors -----------------------------------------------------

@pytest.mark.parametrize("make, message", [
    (lambda: Float("r", 500, 1, 2), "r: low must be less than high, got low = 500, high = 1"),
    (lambda: Float("r", 1, 1, 1), "r: low must be less than high, got low = 1, high = 1"),
    (lambda: Float("r", 0, 5, 1, log=True), "r: log scale needs low > 0, got low = 0"),
    (lambda: Int("n", -1, 5, 1, log=True), "n: log scale needs low > 0, got low = -1"),
    (lambda: Float("r", 1, 500, 600), r"r: default 600 is outside \[1, 500\]"),
    (lambda: Int("n", 1, 20, 0), r"n: default 0 is outside \[1, 20\]"),
    (lambda: Int("n", 1.5, 20, 2), "n: low must be an integer, got 1.5"),
    (lambda: Int("n", 1, 20, 2.0), "n: default must be an integer, got 2.0"),
    (lambda: Float("r", 1, "x", 2), "r: high must be a number, got 'x'"),
    (lambda: Categorical("p", [], "A"), "p: choices is empty; expected at least one value"),
    (lambda: Categorical("p", ["A", "B", "A"], "A"), "p: choice A is listed twice"),
    (lambda: Categorical("p", ["A", "B"], "C"), r"p: default C is not one of the choices \[A, B\]"),
    (lambda: Bool("b", "yes"), "b: default must be true or false, got 'yes'"),
    (lambda: Float("", 0, 1, 0), "a parameter name must be a non-empty string"),
    (lambda: Float("x", 0, 1, 0, active_when={"p": []}), "x: active_when: p: the list of values is empty"),
    (lambda: SearchSpace([Bool("b", True), Bool("b", False)]), "b: parameter 'b' is declared twice"),
    (lambda: SearchSpace([]), "parameters is empty"),
    (lambda: SearchSpace([Float("x", 0, 1, 0, active_when={"planner": ["A"]})]),
     "x: active_when: unknown parent 'planner'; known parameters: x"),
    (lambda: SearchSpace([Float("y", 0, 1, 0), Float("x", 0, 1, 0, active_when={"y": [0.5]})]),
     "x: active_when: parent 'y' is a float parameter; conditions need a categorical or bool parent"),
    (lambda: SearchSpace([Categorical("p", ["A", "B"], "A"),
                          Float("x", 0, 1, 0, active_when={"p": ["A", "Z"]})]),
     r"x: active_when: p cannot be Z; it is one of \[A, B\]"),
    (lambda: SearchSpace([Bool("b", True), Float("x", 0, 1, 0, active_when={"b": ["yes"]})]),
     "x: active_when: b cannot be yes; it is true or false"),
    (lambda: SearchSpace([Bool("a", True, active_when={"a": [True]})]),
     "a: active_when: a: a parameter cannot depend on itself"),
    (lambda: SearchSpace([Bool("a", True, active_when={"c": [True]}), Bool("b", True, active_when={"a": [True]}),
                          Bool("c", True, active_when={"b": [True]})]),
     "active_when: the conditions form a cycle: a -> c -> b -> a"),
])
def test_bad_declarations_say_what_is_wrong(make, message):
    with pytest.raises(UserError, match=message):
        make()


def write(tmp_path, text):
    p = tmp_path / "space.yaml"
    p.write_text(text)
    return p


@pytest.mark.parametrize("text, message", [
    ("parameters:\n  r: {type: float, low: 5, high: 1, default: 2}\n",
     "space.yaml: parameters.r: low must be less than high, got low = 5, high = 1"),
    ("parameters:\n  r: {type: real, low: 5, high: 1, default: 2}\n",
     "space.yaml: parameters.r.type: type must be one of float, int, bool, categorical, got 'real'"),
    ("parameters:\n  r: {type: float, low: 1, high: 5, default: 2, lgo: true}\n",
     "space.yaml: parameters.r: unknown key 'lgo' for a float parameter; expected type, low, high, log, "
     "default, active_when"),
    ("parameters:\n  r: {type: float, low: 1, high: 5}\n", "space.yaml: parameters.r: missing key 'default'"),
    ("parameters:\n  b: {type: bool, default: true}\n  b: {type: bool, default: false}\n",
     "space.yaml: line 3: duplicate key 'b'; each key may appear only once"),
    ("parameters:\n  r: {type: float, low: 0.1, high: 5, default: 1, active_when: {planner: [A]}}\n",
     "space.yaml: parameters.r: active_when: unknown parent 'planner'; known parameters: r"),
    ("parameters:\n  p: {type: categorical, choices: [A], default: A}\n"
     "  r: {type: float, low: 0.1, high: 5, default: 1, active_when: {p: A}}\n",
     "space.yaml: parameters.r.active_when.p: expected a list of values, got 'A'"),
    ("parameter:\n  r: {type: bool, default: true}\n",
     "space.yaml: parameter: unknown key 'parameter'; expected name, description, parameters"),
    ("- 1\n", "space.yaml: expected a mapping with key 'parameters', got list"),
    ("parameters: {r: [\n", "space.yaml: line 2: invalid YAML"),
])
def test_bad_yaml_says_file_field_and_what_is_wrong(tmp_path, text, message):
    path = write(tmp_path, text)
    with pytest.raises(UserError) as info:
        load(path)
    assert str(info.value).startswith(str(path.parent) + "/" + message), str(info.value)
    assert "\n" not in str(info.value)


def test_missing_file_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="no such file; expected a search space YAML file"):
        load(tmp_path / "nope.yaml")


def test_yaml_accepts_exponent_floats(tmp_path):
    space = load(write(tmp_path, "parameters:\n  r: {type: float, low: 1e-2, high: 5, log: true, default: 1e-1}\n"))
    assert space["r"].low == 0.01 and space["r"].default == 0.1


# --- serialization ----------------------------------------------------------

@pytest.mark.parametrize("path", [SPEED, CONVERGENCE])
def test_dict_json_and_yaml_round_trip(path, tmp_path):
    space = load(path)
    assert SearchSpace.from_dict(space.to_dict()) == space
    assert SearchSpace.from_dict(json.loads(json.dumps(space.to_dict()))) == space
    out = tmp_path / "copy.yaml"
    out.write_text(space.to_yaml())
    assert load(out) == space
    assert load(out).names == space.names


# --- the paper's spaces -----------------------------------------------------

def test_speed_space_matches_the_paper():
    space = load(SPEED)
    assert space.names == ("planner", "max_nearest_neighbors", "range", "intermediate_states", "goal_bias",
                           "projection")
    planners = ["PRM", "LazyPRM", "RRT", "RRTConnect", "EST", "BiEST", "KPIECE1", "BKPIECE1", "LBKPIECE1",
                "SBL", "STRIDE"]
    assert list(space["planner"].choices) == planners
    assert space["planner"].default == "RRTConnect"
    r = space["range"]
    assert (r.low, r.high, r.log) == (1.0, 500.0, True)
    assert set(r.active_when["planner"]) == set(planners) - {"PRM"}
    m = space["max_nearest_neighbors"]
    assert (m.kind, m.low, m.high) == ("int", 1, 20) and m.active_when == {"planner": ("PRM", "LazyPRM")}
    assert space["intermediate_states"].active_when == {"planner": ("RRT", "RRTConnect")}
    assert space["goal_bias"].active_when == {"planner": ("RRT", "EST", "KPIECE1", "STRIDE")}
    assert space["projection"].choices == ("shoulder", "end_effector")
    assert space["projection"].active_when == {"planner": ("KPIECE1", "BKPIECE1", "LBKPIECE1", "SBL", "STRIDE")}
    assert space.active_names({"planner": "PRM"}) == ["planner", "max_nearest_neighbors"]
    assert space.active_names({"planner": "STRIDE"}) == ["planner", "range", "goal_bias", "projection"]
    assert space.default_config() == {"planner": "RRTConnect", "range": 2.0, "intermediate_states": False}


def test_convergence_space_matches_the_paper():
    space = load(CONVERGENCE)
    assert list(space["planner"].choices) == ["RRTstar", "RRTXstatic", "BITstar", "AITstar", "LBTRRT", "SST"]
    s = space["samples_per_batch"]
    assert (s.kind, s.low, s.high, s.log) == ("int", 1, 10000, True)
    assert space["rejection_variant"].choices == (0, 1, 2, 3)
    assert space.active_names({"planner": "SST"}) == ["planner", "range", "goal_bias", "selection_radius",
                                                      "pruning_radius"]
    assert space.active_names({"planner": "AITstar"}) == ["planner", "use_k_nearest", "samples_per_batch"]
    assert space.active_names({"planner": "RRTstar"}) == ["planner", "range", "goal_bias", "use_k_nearest",
                                                          "delay_collision_checking"]
    assert space.active_names({"planner": "RRTXstatic"}) == ["planner", "range", "goal_bias", "use_k_nearest",
                                                             "rejection_variant"]
    for name in ("selection_radius", "pruning_radius"):
        assert (space[name].low, space[name].high) == (0.01, 5.0)


# --- restrict ---------------------------------------------------------------

def test_restrict_speed_space_to_available_planners():
    space = load(SPEED)
    available = ["RRTConnect", "PRM", "KPIECE1", "FMT"]  # FMT is not in the space: ignored
    new, removed = space.restrict("planner", available)
    assert removed == ["LazyPRM", "RRT", "EST", "BiEST", "BKPIECE1", "LBKPIECE1", "SBL", "STRIDE"]
    assert new["planner"].choices == ("PRM", "RRTConnect", "KPIECE1")
    assert new["planner"].default == "RRTConnect"
    assert new.names == space.names
    assert new["max_nearest_neighbors"].active_when == {"planner": ("PRM",)}
    assert new["range"].active_when == {"planner": ("RRTConnect", "KPIECE1")}
    assert new["intermediate_states"].active_when == {"planner": ("RRTConnect",)}
    assert new["goal_bias"].active_when == {"planner": ("KPIECE1",)}
    rng = np.random.default_rng(0)
    assert {new.sample(rng)["planner"] for _ in range(100)} == {"PRM", "RRTConnect", "KPIECE1"}
    # the original is unchanged
    assert len(space["planner"].choices) == 11


def test_restrict_drops_parameters_that_can_no_longer_be_active():
    space = load(CONVERGENCE)
    new, removed = space.restrict("planner", ["RRTstar", "BITstar"])
    assert removed == ["RRTXstatic", "AITstar", "LBTRRT", "SST"]
    assert new.names == ("planner", "range", "goal_bias", "use_k_nearest", "samples_per_batch",
                         "delay_collision_checking")
    assert new["range"].active_when == {"planner": ("RRTstar",)}
    new2, removed2 = load(SPEED).restrict("planner", ["PRM", "LazyPRM"])
    assert new2.names == ("planner", "max_nearest_neighbors", "range")
    assert new2["planner"].default == "PRM"  # RRTConnect was removed: first kept choice
    assert removed2[0] == "RRT"


def test_restrict_removes_descendants_and_rejects_bad_requests():
    space = nested_space()
    new, removed = space.restrict("planner", ["B", "C"])
    assert removed == ["A"]
    assert new.names == ("planner", "x", "k")  # flag needed A; n needed flag
    with pytest.raises(UserError, match=r"planner: none of the choices \[A, B, C\] is available; available: \[D\]"):
        space.restrict("planner", ["D"])
    with pytest.raises(UserError, match="cannot restrict unknown parameter 'algo'"):
        space.restrict("algo", ["A"])
    with pytest.raises(UserError, match="cannot restrict bool parameter 'flag'; only categorical"):
        space.restrict("flag", [True])
