"""``make_scene`` checks generator keywords and values (:mod:`scenes.params`)."""

from __future__ import annotations

import pytest

from planner.exceptions import InvalidInput
from scenes import make_scene
from scenes.params import ParameterNotFound


@pytest.mark.parametrize(
    ("name", "params", "error", "words"),
    [
        ("step_ladder", {"bogus": 1}, ParameterNotFound, ("'bogus'", "base_distance")),
        ("step_ladder", {"base_distance": "nan"}, InvalidInput, ("step_ladder.base_distance",)),
        ("step_ladder", {"base_distance": float("nan")}, InvalidInput, ("finite",)),
        ("step_ladder", {"climb_steps": 2.5}, InvalidInput, ("integer",)),
        ("step_ladder", {"climb_steps": True}, InvalidInput, ("integer",)),
        ("step_ladder", {"rises": []}, InvalidInput, ("step_ladder.rises",)),
        ("step_ladder", {"rises": [0.2, float("inf")]}, InvalidInput, ("rises[1]", "finite")),
        ("rock_wall", {"size_range": [0.1]}, InvalidInput, ("2 entries",)),
        ("rock_wall", {"size_range": "0.1,0.2"}, InvalidInput, ("sequence",)),
        ("car_entry", {"mu": None}, InvalidInput, ("car_entry.mu", "None")),
    ],
)
def test_bad_generator_parameters_are_named(name, params, error, words):
    """``make_scene`` rejects a wrong keyword or value before the generator runs, naming the
    parameter (and listing the valid keywords for an unknown one)."""
    with pytest.raises(error) as info:
        make_scene(name, **params)
    for w in words:
        assert w in str(info.value)


def test_generator_parameter_kinds_accepted():
    """Values of the defaults' kinds pass: an int where a float is expected, a list for a tuple,
    ``None`` for the rock wall's seed (a fresh one, recorded in the scene's params)."""
    s = make_scene("step_ladder", base_distance=1, rises=[0.2, 0.2, 0.2])
    assert s.params["base_distance"] == 1 and len(s.params["rises"]) == 3
    assert isinstance(make_scene("rock_wall", seed=None).params["seed"], int)


@pytest.mark.parametrize(
    ("item", "words"),
    [("bogus=1", ("unknown parameter 'bogus'", "foot_y")), ("base_distance=.nan", ("finite",))],
)
def test_plan_command_names_a_bad_scene_param(tmp_path, capsys, item, words):
    """``brlv-plan --scene-param`` with a typo or a NaN exits 2 with one line naming the
    parameter (no traceback) and writes nothing."""
    from planner.cli import plan_main

    out = tmp_path / "out"
    argv = ["--scene", "step_ladder", "--scene-param", item, "--no-pictures", "--out", str(out)]
    assert plan_main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("brlv-plan: error:") and "Traceback" not in err
    for w in words:
        assert w in err
    assert not out.exists() or not any(out.iterdir())


def test_parse_params_reads_json_then_yaml_scalars():
    """Command-line ``KEY=VALUE`` items: JSON where it parses (``1e-3`` a float), else a YAML
    scalar (``.nan``, a bare word a string); an item without ``=`` is named."""
    from scenes.params import parse_params

    got = parse_params(["a=1e-3", "b=[0.2, 0.2]", "c=.nan", "d=wall", "e=true"])
    assert got["a"] == 1e-3 and got["b"] == [0.2, 0.2] and got["d"] == "wall" and got["e"] is True
    assert got["c"] != got["c"]  # NaN, for check_params to refuse
    with pytest.raises(InvalidInput, match="--scene-param"):
        parse_params(["foot_y"])
