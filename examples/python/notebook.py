"""wobble from Python, notebook style: sweep the light motorcycle, plot weave and wobble,
compare the model with a measurement file, diagnose what it lacks, add it, and see the
error fall.

    pip install .[examples]          # from the repository root (builds the Rust library)
    python examples/python/notebook.py --out plots/python

The measurement file is studies/hidden-frame-twist/measured.csv: weave and wobble of the light
motorcycle with a frame twist of 34.1 kN m/rad the shipped model does not have, with noise
(its first line says how it was made). Each cell below is one step of a notebook.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files, not windows (a notebook shows them inline)
import matplotlib.pyplot as plt
import numpy as np

import wobble

ROOT = Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=Path, default=ROOT / "plots" / "python")
args = parser.parse_args()
args.out.mkdir(parents=True, exist_ok=True)

# %% 1. Load the light motorcycle of seed 003 and sweep 5-60 m/s
bike = wobble.load(ROOT / "vehicles" / "light-motorcycle.toml")
print(bike)
sweep = bike.sweep(wobble.speeds("5:60:0.5"))
df = sweep.to_pandas()  # speed, mode, real, imag, frequency_hz, damping_ratio, branch
df.to_csv(args.out / "sweep.csv", index=False)
print(df[df["mode"].isin(["weave", "wobble"])].groupby("mode").agg(
    speeds=("speed", "size"), max_real=("real", "max"), min_hz=("frequency_hz", "min"),
    max_hz=("frequency_hz", "max")))
for c in sweep.critical_speeds:
    side = "unstable above" if c["unstable_above"] else "stable above"
    print(f"critical speed: {c['mode']} at {c['speed']:.3f} m/s ({side}, {c['frequency_hz']:.2f} Hz)")

# %% 2. Plot weave and wobble: real part and frequency over speed (the rows carrying each
# name; below 14 m/s the name "wobble" is on the 13 Hz front-wobble root, above it on the
# 7 Hz one: the step is the name moving, each root's curve is smooth, see `sweep.branch`)
fig, (ax_re, ax_f) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
for mode, colour in (("weave", "tab:blue"), ("wobble", "tab:red")):
    m = sweep.of(mode)
    ax_re.plot(m["speed"], m["real"], color=colour, label=mode)
    ax_f.plot(m["speed"], m["frequency_hz"], color=colour, label=mode)
ax_re.axhline(0, color="black", linewidth=0.8)
ax_re.set_ylabel("real part (1/s)")
ax_f.set_ylabel("frequency (Hz)")
ax_f.set_xlabel("speed (m/s)")
ax_re.legend()
ax_re.set_title(f"{bike.name}: weave and wobble")
fig.tight_layout()
fig.savefig(args.out / "weave-wobble.png", dpi=120)

# mode shape of the wobble at 30 m/s: which coordinates move, and their phase
modes = bike.modes(30)
row = int(np.flatnonzero(modes.mode == "wobble")[0])
shape = modes.shapes[row]
steer = shape[modes.coordinates.index("steer")]
print("wobble at 30 m/s, shape relative to steer:")
for name, z in sorted(zip(modes.coordinates, shape / steer), key=lambda t: -abs(t[1]))[:4]:
    print(f"  {name:<24} {abs(z):8.4f} at {np.degrees(np.angle(z)):7.1f} deg")

# %% 3. Compare with the measurements
measured = ROOT / "studies" / "hidden-frame-twist" / "measured.csv"
comparison = bike.compare(measured)
print(f"as shipped: chi2 = {comparison['chi2']:.1f} over n = {comparison['n']} quantities")
for verdict in comparison["verdicts"]:
    print("  " + verdict)

# %% 4. Diagnose: which missing effect explains the measurements best?
diagnosis = bike.diagnose(measured)
print("candidates, best first:")
for c in diagnosis["candidates"][:5]:
    values = ", ".join(f"{k} = {v:.4g}" for k, v in c["parameters"].items())
    print(f"  {c['effect']:<16} chi2 {c['chi2']:10.1f}  ({values})  significant: {c['significant']}")
best = diagnosis["candidates"][0]

# %% 5. Add it and see the error fall
fitted = bike.with_set({f"effects.{best['effect']}.{k}": v for k, v in best["parameters"].items()})
after = fitted.compare(measured)
print(
    f"with {best['effect']}: chi2 {comparison['chi2']:.1f} -> {after['chi2']:.1f} "
    f"({100 * (1 - after['chi2'] / comparison['chi2']):.2f} % less)"
)

fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
points = comparison["points"]
for ax, mode in zip(axes, ("weave", "wobble")):
    real = [p for p in points if p["mode"] == mode and p["quantity"] == "real"]
    v = np.array([p["speed"] for p in real])
    ax.errorbar(v, [p["measured"] for p in real], yerr=[2 * p["sigma"] for p in real],
                fmt="o", color="black", label="measured (±2σ)")
    for model, label, style in ((sweep, "as shipped", "--"), (fitted.sweep(wobble.speeds("14:46:0.5")), f"with {best['effect']}", "-")):
        m = model.of(mode)
        ax.plot(m["speed"], m["real"], style, label=label)
    ax.set_xlim(v.min() - 2, v.max() + 2)
    ax.set_title(f"{mode}: real part")
    ax.set_xlabel("speed (m/s)")
    ax.set_ylabel("real part (1/s)")
    ax.legend()
fig.tight_layout()
fig.savefig(args.out / "compare.png", dpi=120)
print(f"wrote {args.out / 'weave-wobble.png'}, {args.out / 'compare.png'}, {args.out / 'sweep.csv'}")
