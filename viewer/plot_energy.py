#!/usr/bin/python3
"""Energy plot of a springbok trajectory: every term of the energy ledger
against time, and the ledger's drift, which is the check that the books
balance (E + dissipated - actuation stays constant up to integrator error).

    /usr/bin/python3 viewer/plot_energy.py TRAJ.h5 --out energy.png [--size 1200x800]

Uses Debian's python3-matplotlib and python3-h5py.
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 100
# (dataset, label, colour); the colours match nothing in the 3D viewer on purpose
TERMS = [
    ("kinetic", "kinetic", "#1f77b4"),
    ("gravity", "gravitational", "#8c564b"),
    ("spring", "spring", "#2ca02c"),
    ("ground", "ground", "#9467bd"),
    ("dissipated", "dissipated", "#ff7f0e"),
    ("actuation", "actuation", "#e377c2"),
]


def parse_size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WxH, got {text!r}")
    if w < 200 or h < 150:
        raise argparse.ArgumentTypeError("the plot needs at least 200x150 pixels")
    return w, h


def read(path):
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        sys.exit(f"springbok plot: {path}: cannot read it as HDF5 ({e})")
    with f:
        if "energy" not in f or "time" not in f:
            sys.exit(f"springbok plot: {path}: no /time or /energy group (not a springbok trajectory?)")
        time = f["time"][:]
        energy = {name: f["energy"][name][:] for name, _, _ in TERMS if name in f["energy"]}
        attrs = {k: f.attrs[k] for k in ("integrator", "dt", "scene_source") if k in f.attrs}
    return time, energy, attrs


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def plot(path, out, size):
    time, energy, attrs = read(path)
    zero = np.zeros_like(time)
    mechanical = sum(energy.get(k, zero) for k in ("kinetic", "gravity", "spring", "ground"))
    ledger = mechanical + energy.get("dissipated", zero) - energy.get("actuation", zero)

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(size[0] / DPI, size[1] / DPI), dpi=DPI,
                                      gridspec_kw={"height_ratios": [3, 1]})
    for name, label, colour in TERMS:
        if name in energy:
            top.plot(time, energy[name], label=label, color=colour, linewidth=1.3)
    top.plot(time, mechanical, label="E = kinetic + grav. + spring + ground", color="#444444",
             linewidth=1.0, linestyle="--")
    top.plot(time, ledger, label="ledger E + dissipated − actuation", color="black", linewidth=2.0)
    top.set_ylabel("energy [J]")
    top.grid(True, alpha=0.3)
    top.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9, frameon=False)

    # drift relative to the initial ledger, the quantity the validation looks at
    scale = abs(ledger[0]) if ledger[0] != 0 else 1.0
    bottom.plot(time, (ledger - ledger[0]) / scale, color="black", linewidth=1.3)
    bottom.axhline(0.0, color="#999999", linewidth=0.8)
    bottom.set_ylabel("ledger drift\n(relative)")
    bottom.set_xlabel("time [s]")
    bottom.grid(True, alpha=0.3)
    bottom.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))

    title = os.path.basename(text(attrs.get("scene_source", ""))) or os.path.basename(path)
    detail = ", ".join(s for s in (text(attrs.get("integrator", "")),
                                   f"dt = {float(attrs['dt']):g} s" if "dt" in attrs else "") if s)
    fig.suptitle(f"{title}" + (f"  ({detail})" if detail else ""), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 1))
    fig.savefig(out, dpi=DPI)  # no bbox_inches: the file keeps the requested size
    plt.close(fig)
    print(f"springbok plot: wrote {out} ({size[0]}x{size[1]}, {len(time)} frames, "
          f"ledger drift {abs(ledger[-1] - ledger[0]) / scale:.3g} relative)")


def main():
    p = argparse.ArgumentParser(prog="springbok plot", description=__doc__.split("\n\n")[0])
    p.add_argument("trajectory", help="HDF5 trajectory from springbok simulate --out")
    p.add_argument("--out", required=True, help="image to write (.png, .pdf or .svg)")
    p.add_argument("--size", type=parse_size, default=(1200, 800), help="WxH in pixels (default 1200x800)")
    a = p.parse_args()
    plot(a.trajectory, a.out, a.size)


if __name__ == "__main__":
    main()
