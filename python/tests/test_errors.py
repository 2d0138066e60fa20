"""Bad input raises InputError and a failed analysis AnalysisError, each with the message the
command line prints (file, line, problem); nothing crashes the interpreter."""

import pytest

import wobble
from conftest import ROOT, VEHICLES

LIGHT = VEHICLES / "light-motorcycle.toml"
WHIPPLE = VEHICLES / "whipple-benchmark.toml"


def test_the_exception_classes():
    assert issubclass(wobble.InputError, wobble.WobbleError)
    assert issubclass(wobble.AnalysisError, wobble.WobbleError)
    assert issubclass(wobble.WobbleError, Exception)
    assert not issubclass(wobble.InputError, wobble.AnalysisError)
    assert wobble.InputError.__module__ == "wobble"


def test_a_missing_file_names_it(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(wobble.InputError, match="nope.toml"):
        wobble.load(missing)


def test_a_negative_mass_names_the_file_and_line(tmp_path, run):
    text = LIGHT.read_text(encoding="utf-8").replace("mass = 8.10 ", "mass = -8.10 ", 1)
    bad = tmp_path / "negative-mass.toml"
    bad.write_text(text, encoding="utf-8")
    # the vehicle's tyre paths are relative to its directory
    (tmp_path / "tyres").symlink_to(ROOT / "tyres")
    (tmp_path / "vehicles").mkdir()
    moved = tmp_path / "vehicles" / "negative-mass.toml"
    bad.rename(moved)
    line = 1 + text[: text.index("mass = -8.10")].count("\n")
    with pytest.raises(wobble.InputError) as raised:
        wobble.load(moved)
    message = str(raised.value)
    assert "negative-mass.toml" in message and f":{line}" in message and "mass" in message
    # the very message of the command line
    done = run("trim", moved, "--speed", "10")
    assert done.returncode == 2
    assert message in done.stderr


def test_a_malformed_tir_is_an_input_error(tmp_path):
    tyres = tmp_path / "tyres"
    tyres.mkdir()
    (tmp_path / "vehicles").mkdir()
    for tir in (ROOT / "tyres").glob("*.tir"):
        (tyres / tir.name).write_text(tir.read_text(encoding="utf-8"), encoding="utf-8")
    victim = next(iter(sorted(tyres.glob("seed003-*.tir"))))
    text = victim.read_text(encoding="utf-8")
    victim.write_text(text[: len(text) // 3], encoding="utf-8")  # a truncated file
    vehicle = tmp_path / "vehicles" / "light.toml"
    vehicle.write_text(LIGHT.read_text(encoding="utf-8"), encoding="utf-8")
    with pytest.raises(wobble.InputError, match=victim.name):
        wobble.load(vehicle)


def test_an_unknown_override_key():
    with pytest.raises(wobble.InputError, match="bodies.rider.mas"):
        wobble.load(LIGHT, set={"bodies.rider.mas": 90})


def test_an_override_that_is_not_a_value():
    with pytest.raises(wobble.InputError, match="expected"):
        wobble.load(LIGHT, set={"bodies.rider.mass": object()})
    with pytest.raises(wobble.InputError):
        wobble.load(LIGHT, set="bodies.rider.mass=90")


def test_no_speed_analysed_is_an_analysis_error():
    # far beyond the tyre's grip in a 10 m turn at 40 m/s: no steady turn at any speed
    with pytest.raises(wobble.AnalysisError, match="no speed could be analysed"):
        wobble.load(LIGHT).sweep([40, 45], radius=10)


def test_a_sweep_keeps_the_speeds_it_could_analyse():
    sweep = wobble.load(LIGHT).sweep([8, 10, 40], radius=20)
    assert sorted(set(sweep.speed)) == [8, 10]
    assert [v for v, _ in sweep.failures] == [40]
    assert "no steady turn" in sweep.failures[0][1]


def test_bad_speeds_are_input_errors():
    bike = wobble.load(LIGHT)
    for speeds in ([], [0.0], [-5.0], [float("nan")], [float("inf")]):
        with pytest.raises(wobble.InputError):
            bike.sweep(speeds)
    with pytest.raises(wobble.InputError):
        bike.trim(-1)
    with pytest.raises(wobble.InputError, match="START:STOP:STEP"):
        wobble.speeds("7:21")


def test_a_turn_of_the_benchmark_bicycle_is_refused():
    with pytest.raises(wobble.InputError, match="steady turns need a motorcycle"):
        wobble.load(WHIPPLE).sweep([5], radius=50)
    with pytest.raises(wobble.InputError, match="needs a motorcycle file"):
        wobble.load(WHIPPLE).trim(5)


def test_radius_and_lean_together_are_refused():
    with pytest.raises(wobble.InputError, match="not both"):
        wobble.load(LIGHT).modes(10, radius=50, lean_deg=20)
    with pytest.raises(wobble.InputError, match="radius of 0"):
        wobble.load(LIGHT).modes(10, radius=0)
    with pytest.raises(wobble.InputError, match="85"):
        wobble.load(LIGHT).modes(10, lean_deg=90)


def test_bad_simulation_settings():
    bike = wobble.load(LIGHT)
    with pytest.raises(wobble.InputError, match="unknown field `duraton`"):
        bike.simulate("circle", 12, radius=50, duraton=2)
    with pytest.raises(wobble.InputError, match="radius"):
        bike.simulate("circle", 12)
    with pytest.raises(wobble.InputError, match="rate"):
        bike.simulate("straight", 12, duration=1e6, rate=1e6)


def test_a_measurement_file_with_a_missing_column(tmp_path):
    bad = tmp_path / "measured.csv"
    bad.write_text("speed,mode,real\n10,weave,-1.0\n", encoding="utf-8")
    with pytest.raises(wobble.InputError, match="measured.csv"):
        wobble.load(LIGHT).compare(bad)


def test_an_unknown_effect_in_a_diagnosis():
    measured = ROOT / "studies" / "hidden-frame-twist" / "measured.csv"
    with pytest.raises(wobble.InputError, match="frame-twit"):
        wobble.load(LIGHT).diagnose(measured, effects=["frame-twit"])


def test_a_speed_that_is_not_forward_at_one_speed():
    bike = wobble.load(LIGHT)
    for call in (lambda: bike.modes(0), lambda: bike.steady_turn(-3, radius=50), lambda: bike.modes(float("nan"))):
        with pytest.raises(wobble.InputError, match="speed"):
            call()
