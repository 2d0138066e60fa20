"""The Whipple bicycle benchmark from Python against Table 2 of Meijaard et al. (2007), as
transcribed in ../shared/reference/whipple/ (14 significant digits)."""

import csv

import numpy as np
import pytest

import wobble
from conftest import REFERENCE, VEHICLES

TABLE2 = REFERENCE / "whipple" / "whipple_benchmark_table2_published.csv"
EIGS = REFERENCE / "whipple" / "whipple_benchmark_eigs.csv"


def table2():
    with open(TABLE2, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


@pytest.fixture(scope="module")
def bike():
    return wobble.load(VEHICLES / "whipple-benchmark.toml")


# speed 0 is not a forward speed (wobble refuses it, as the command line does)
@pytest.mark.parametrize("row", [r for r in table2() if r["speed"] > 0], ids=lambda r: f"v={r['speed']:g}")
def test_table2_to_1e_12(bike, row):
    modes = bike.modes(row["speed"])
    assert bike.dof == 3 and bike.kind == "bicycle"

    def one(name):
        rows = np.flatnonzero(modes.mode == name)
        assert len(rows) == 1, f"{name} at {row['speed']} m/s: {list(modes.mode)}"
        return modes.real[rows[0]], modes.imag[rows[0]]

    weave_re, weave_im = one("weave")
    assert abs(weave_re - row["weave_re"]) < 1e-12
    assert abs(weave_im - row["weave_im"]) < 1e-12
    capsize_re, capsize_im = one("capsize")
    assert capsize_im == 0 and abs(capsize_re - row["capsize"]) < 1e-12
    castor_re, castor_im = one("castor")
    assert castor_im == 0 and abs(castor_re - row["castor"]) < 1e-12


def test_sweep_matches_the_benchmark_eigenvalues(bike):
    """Every eigenvalue (conjugates included) at 0.5 … 10 m/s against the eigenvalues of the
    published matrices, to 1e-12."""
    with open(EIGS, newline="") as f:
        reference = [[float(x) for x in row.values()] for row in csv.DictReader(f)]
    reference = [r for r in reference if r[0] > 0]
    sweep = bike.sweep([r[0] for r in reference])
    for r in reference:
        expected = [complex(r[1 + 2 * k], r[2 + 2 * k]) for k in range(4)]
        at = sweep.speed == r[0]
        roots = sweep.eigenvalues[at]
        got = list(roots) + [z.conjugate() for z in roots if z.imag > 0]
        got.sort(key=lambda z: (z.real, z.imag))
        expected.sort(key=lambda z: (z.real, z.imag))
        assert len(got) == 4
        for g, e in zip(got, expected):
            assert abs(g - e) < 1e-12, (r[0], got, expected)


def test_weave_and_capsize_speeds(bike):
    """The critical speeds of the sweep: weave 4.29238253634111, capsize 6.02426201538837 m/s
    (shared/reference/README.md), found by root bracketing between the sweep's speeds."""
    sweep = bike.sweep(wobble.speeds("3:8:0.5"))
    critical = {c["mode"]: c for c in sweep.critical_speeds}
    assert abs(critical["weave"]["speed"] - 4.29238253634111) < 1e-9
    assert not critical["weave"]["unstable_above"]
    assert abs(critical["capsize"]["speed"] - 6.02426201538837) < 1e-9
    assert critical["capsize"]["unstable_above"]
