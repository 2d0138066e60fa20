"""How the package behaves as a Python library: the GIL is released during long runs, results
do not depend on the number of threads, results are arrays, the example script runs."""

import os
import subprocess
import sys
import threading

import numpy as np

import wobble
from conftest import ROOT, VEHICLES

LIGHT = VEHICLES / "light-motorcycle.toml"


def test_the_gil_is_released_during_a_sweep():
    bike = wobble.load(LIGHT)
    speeds = wobble.speeds("5:60:0.05")  # about 1100 speeds: tenths of a second
    done = threading.Event()
    result = {}

    def work():
        result["sweep"] = bike.sweep(speeds, threads=1)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    ticks = 0
    while not done.is_set():
        ticks += 1  # Python bytecode: runs only while the sweep does not hold the GIL
    worker.join()
    assert len(result["sweep"]) > 10_000
    # with the GIL held for the whole sweep this loop would get a few switch intervals' worth
    assert ticks > 100_000, ticks


def test_threads_do_not_change_the_result():
    bike = wobble.load(LIGHT)
    speeds = wobble.speeds("6:30:0.25")
    one = bike.sweep(speeds, threads=1).to_csv()
    assert bike.sweep(speeds, threads=2).to_csv() == one
    assert bike.sweep(speeds, threads=8).to_csv() == one


def test_results_are_numpy_arrays():
    sweep = wobble.load(LIGHT).sweep([10, 20])
    for name in ("speed", "real", "imag", "frequency_hz", "damping_ratio"):
        assert getattr(sweep, name).dtype == np.float64
    assert sweep.branch.dtype == np.int64
    assert sweep.eigenvalues.dtype == np.complex128
    weave = sweep.of("weave")
    assert list(weave["speed"]) == [10, 20]
    assert np.all(weave["imag"] > 0)
    # frequency is Im λ / 2π and damping ratio −Re λ / |λ| on every row
    assert np.allclose(sweep.frequency_hz, sweep.imag / (2 * np.pi), rtol=1e-15, atol=0)
    oscillating = sweep.imag > 0
    assert np.allclose(
        sweep.damping_ratio[oscillating],
        -sweep.real[oscillating] / np.abs(sweep.eigenvalues[oscillating]),
        rtol=1e-14,
    )


def test_the_example_script_runs(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "notebook.py"), "--out", str(tmp_path)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    for name in ("weave-wobble.png", "sweep.csv", "compare.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert "frame-twist" in done.stdout


def test_the_readme_example_runs():
    """The Python block of the README's "Python" section, as a user would paste it."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Python") :]
    block = section[section.index("```python") + len("```python") : section.index("```\n", section.index("```python") + 3)]
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        scope: dict = {}
        exec(compile(block, "README.md", "exec"), scope)
    finally:
        os.chdir(cwd)
    assert list(scope["df"].columns) == [
        "speed", "mode", "real", "imag", "frequency_hz", "damping_ratio", "branch",
    ]
    assert set(scope["weave"]["speed"]) <= set(scope["df"]["speed"])
