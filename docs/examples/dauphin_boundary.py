"""The Dauphin's VRS boundary from Python (docs/python-and-fmu.md): the Warning (N = 2) and
Caution (N = 3) regions of the calibrated RVM at three weights, Johnson 2005's zero-damping
region, and a recorded descent replayed through the monitor, coloured by the level shown.

    pip install ./ffi/python matplotlib
    python3 docs/examples/dauphin_boundary.py [--out dauphin_boundary.png]
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import vrs_monitor as vm


def outline(region):
    """The region's closed outline: the entry edge out to the closing point, the exit edge back."""
    mu = np.concatenate([region["mu_bar"], region["mu_bar"][::-1]])
    eta = np.concatenate([region["eta_entry"], region["eta_exit"][::-1]])
    return mu, eta


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="dauphin_boundary.png")
    args = ap.parse_args()

    dauphin = vm.rotor("dauphin")
    tables = vm.GroundTables("dauphin", "calibrated")
    fig, ax = plt.subplots(figsize=(7, 5))
    for mass, style in [(2500.0, ":"), (dauphin["mass_kg"], "-"), (5000.0, "--")]:
        # C_T of this weight at sea level and nominal rotor speed.
        ct = dauphin["ct"] * mass / dauphin["mass_kg"]
        b = tables.at(ct)
        for name, colour in [("warning", "tab:red"), ("caution", "tab:orange")]:
            if not b[name]["empty"]:
                ax.plot(*outline(b[name]), style, color=colour, label=f"{name.capitalize()}, {mass:.0f} kg")
    ax.plot(*outline(tables.at(dauphin["ct"])["johnson_2005"]), "k-.", label="Johnson 2005 zero damping")

    # A descent at V_x = 3 m/s, the descent rate growing by 0.3 m/s per second after 5 s.
    t = np.arange(0.0, 40.0, 0.05)
    vz = -np.maximum(0.0, 0.3 * (t - 5.0))
    r = vm.replay(t, np.full_like(t, 3.0), vz)
    colours = np.array(["tab:green", "tab:orange", "tab:red", "tab:gray"])
    ax.scatter(r["mu_bar"], r["eta"], s=4, c=colours[r["level"]], label="replayed descent (level shown)")
    first = r["time_s"][r["level"] == 2]
    if first.size:
        print(f"first Warning at t = {first[0]:.2f} s, V_z = {vz[r['index'][r['level'] == 2][0]]:.2f} m/s")

    ax.set_xlabel("V_x / V_h")
    ax.set_ylabel("V_z / V_h (climb positive)")
    ax.set_xlim(0, 1.3)
    ax.set_ylim(-2.2, 0.3)
    ax.set_title("Dauphin, calibrated RVM")
    ax.legend(fontsize=7, loc="lower right")
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
