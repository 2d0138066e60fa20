"""The Python package against the command line: the same runs give the same numbers, bit for
bit, and the same CSV bytes."""

import csv
import io
import json

import numpy as np
import pytest

import wobble
from conftest import ROOT, VEHICLES

LIGHT = VEHICLES / "light-motorcycle.toml"
MEASURED = ROOT / "studies" / "hidden-frame-twist" / "measured.csv"


def read_csv(text: str):
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


def cli_csv(run, tmp_path, *args: str) -> str:
    out = tmp_path / "cli.csv"
    done = run(*args, "--csv", out)
    assert done.returncode == 0, done.stderr
    return out.read_text(encoding="utf-8")


def test_sweep_is_the_cli_csv_byte_for_byte(run, tmp_path):
    text = cli_csv(run, tmp_path, "sweep", LIGHT, "--speeds", "7:21:0.5")
    sweep = wobble.load(LIGHT).sweep(wobble.speeds("7:21:0.5"))
    assert sweep.to_csv() == text
    header, rows = read_csv(text)
    df = sweep.to_pandas()
    assert list(df.columns) == header
    assert len(df) == len(rows) > 300
    # every number as read back from the CLI's text: the same float, not merely close
    for k, name in enumerate(header):
        column = [row[k] for row in rows]
        if name == "mode":
            assert list(df[name]) == column
        elif name == "branch":
            assert list(df[name]) == [int(v) for v in column]
        else:
            assert np.array_equal(df[name].to_numpy(), np.array([float(v) for v in column]))


def test_sweep_in_a_turn_has_the_turn_column(run, tmp_path):
    text = cli_csv(run, tmp_path, "sweep", LIGHT, "--speeds", "8:14:1", "--radius", "50")
    sweep = wobble.load(LIGHT).sweep(wobble.speeds(8, 14, 1), radius=50)
    assert sweep.to_csv() == text
    header, _ = read_csv(text)
    assert header[0] == "turn"
    assert list(sweep.to_pandas().columns) == header
    assert set(sweep.to_pandas()["turn"]) == {"R = 50 m"}


def test_overrides_as_a_dict_are_the_cli_set(run, tmp_path):
    text = cli_csv(
        run,
        tmp_path,
        "sweep",
        LIGHT,
        "--speeds",
        "10,20,30",
        "--set",
        "bodies.rider.mass=90",
        "--set",
        "effects.steer-damper.damping=8",
    )
    bike = wobble.load(LIGHT, set={"bodies.rider.mass": 90})
    heavier = bike.with_set({"effects.steer-damper.damping": 8.0})
    assert heavier.overrides == ["bodies.rider.mass=90", "effects.steer-damper.damping=8.0"]
    assert heavier.sweep([10, 20, 30]).to_csv() == text
    # and the overrides change the answer
    assert wobble.load(LIGHT).sweep([10, 20, 30]).to_csv() != text


def test_whipple_sweep_is_the_cli_csv(run, tmp_path):
    path = VEHICLES / "whipple-benchmark.toml"
    text = cli_csv(run, tmp_path, "sweep", path, "--speeds", "0.5:10:0.5")
    assert wobble.load(path).sweep(wobble.speeds("0.5:10:0.5")).to_csv() == text


def test_modes_are_the_cli_json(run):
    done = run("modes", LIGHT, "--speed", "15", "--json")
    assert done.returncode == 0, done.stderr
    # the CLI lists both roots of a conjugate pair; the rows here are one per pair (imag >= 0)
    expected = [e for e in json.loads(done.stdout)["eigenvalues"] if e["imag"] >= 0]
    modes = wobble.load(LIGHT).modes(15)
    assert list(modes.mode) == [e["mode"] for e in expected]
    assert list(modes.real) == [e["real"] for e in expected]
    assert list(modes.imag) == [e["imag"] for e in expected]
    assert list(modes.damping_ratio) == [e["damping_ratio"] for e in expected]
    assert modes.shapes.shape == (len(expected), len(modes.coordinates))
    assert modes.shapes.dtype == np.complex128


def test_mode_shapes_are_normalized_and_named():
    modes = wobble.load(LIGHT).modes(15)
    weave = np.flatnonzero(modes.mode == "weave")[0]
    shape = modes.shapes[weave]
    coordinates = modes.coordinates
    assert coordinates[:3] == ["roll", "yaw", "steer"]
    # a weave is a lateral motion: roll, yaw, steer dominate the in-plane coordinates
    lateral = np.abs(shape[[coordinates.index(c) for c in ("roll", "yaw", "steer")]]).max()
    in_plane = np.abs(shape[coordinates.index("pitch")])
    assert lateral > 10 * in_plane


def test_trim_is_the_cli_json(run):
    done = run("trim", LIGHT, "--speed", "20", "--json")
    assert done.returncode == 0, done.stderr
    assert wobble.load(LIGHT).trim(20) == json.loads(done.stdout)


def test_steady_turn_is_the_cli_json(run):
    done = run("trim", LIGHT, "--speed", "12", "--radius", "-40", "--json")
    assert done.returncode == 0, done.stderr
    assert wobble.load(LIGHT).steady_turn(12, radius=-40) == json.loads(done.stdout)


def test_corner_is_the_cli_csv(run, tmp_path):
    text = cli_csv(run, tmp_path, "corner", LIGHT, "--speeds", "8:14:2", "--radius", "30,50")
    corner = wobble.load(LIGHT).corner(wobble.speeds(8, 14, 2), radius=[30, 50])
    assert corner.to_csv() == text
    header, rows = read_csv(text)
    assert list(corner.to_pandas().columns) == header
    assert np.array_equal(corner["steer_torque"], [float(r[header.index("steer_torque")]) for r in rows])


def test_simulation_is_the_cli_history(run, tmp_path):
    out = tmp_path / "run.csv"
    done = run(
        "simulate", LIGHT, "--maneuver", "circle", "--speed", "12", "--radius", "50",
        "--duration", "2", "--out", out,
    )
    assert done.returncode == 0, done.stderr
    sim = wobble.load(LIGHT).simulate("circle", 12, radius=50, duration=2)
    assert sim.to_csv() == out.read_text(encoding="utf-8")
    assert len(sim) == 401
    assert sim["time"][-1] == 2.0
    assert sim.units["steer_torque"] == "N m"


def test_compare_is_the_cli_json(run):
    done = run("compare", LIGHT, MEASURED, "--json")
    assert done.returncode == 0, done.stderr
    expected = json.loads(done.stdout)
    got = wobble.load(LIGHT).compare(MEASURED)
    for key in ("vehicle", "measured"):
        expected.pop(key)
    assert got == expected


def test_diagnose_is_the_cli_json(run):
    args = ["diagnose", LIGHT, MEASURED, "--effects", "frame-twist,steer-damper", "--json"]
    done = run(*args)
    assert done.returncode == 0, done.stderr
    got = wobble.load(LIGHT).diagnose(MEASURED, effects=["frame-twist", "steer-damper"])
    assert got == json.loads(done.stdout)
    assert got["candidates"][0]["effect"] == "frame-twist"


def test_loads_are_the_cli_json(run):
    done = run("trim", LIGHT, "--speed", "12", "--radius", "50", "--json", "--loads")
    assert done.returncode == 0, done.stderr
    assert wobble.load(LIGHT).loads(12, radius=50) == json.loads(done.stdout)["loads"]
    done = run(
        "simulate", LIGHT, "--maneuver", "circle", "--speed", "12", "--radius", "50",
        "--duration", "2", "--loads", "--json",
    )
    assert done.returncode == 0, done.stderr
    sim = wobble.load(LIGHT).simulate("circle", 12, radius=50, duration=2, loads=True)
    assert sim.load_peaks == json.loads(done.stdout)["loads_peak"]
    assert len(sim.loads) == len(sim)
