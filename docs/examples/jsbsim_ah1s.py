"""The monitor in JSBSim's loop (docs/jsbsim.md): JSBSim's AH-1S flown through steady
descents, a steep approach to hover and an entry into the vortex ring state recovered by
forward speed, the monitor called every frame (120 Hz); each descent also flown with the VRS
envelope protection. Writes every frame's log (CSV, host-sim replay reads it), the track and
level plots and the figures page.

    pip install ./ffi/python 'jsbsim>=1.3,<1.4' matplotlib
    python3 docs/examples/jsbsim_ah1s.py [--out target/jsbsim] [--logs DIR]

docs/jsbsim/ is this command's output with --out docs/jsbsim --logs target/jsbsim/logs.
"""

import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import vrs_monitor as vm
from vrs_monitor import jsbsim as vj

#: Steady descents: (descent rate, ground speed), m/s.
RATES_M_S = (4.0, 6.0, 8.0, 10.0)
SPEEDS_M_S = (0.0, 5.0, 10.0)
DESCENT_S = 45.0
#: The approach: start speed m/s, descent rate m/s, deceleration time s, level-off end s.
APPROACH = (20.0, 6.0, 30.0, 36.0)
#: The recovery: descent rate m/s, hold after Warning s, buffer above the exit speed m/s.
RECOVERY = (8.0, 2.0, 1.0)
#: The protection, with its defaults.
PROTECTION = vj.EnvelopeProtection()


def scenarios():
    """(name, profile, duration s, start ground speed m/s, flown protected too)."""
    for speed in SPEEDS_M_S:
        for rate in RATES_M_S:
            yield f"descent {rate:g} m/s at {speed:g} m/s", vj.steady_descent(rate, speed), DESCENT_S, speed, True
    yield "steep approach to hover", vj.steep_approach(*APPROACH), 60.0, APPROACH[0], True
    yield "entry and recovery by forward speed", vj.entry_and_recovery(*RECOVERY), 50.0, 0.0, False


def outline(region):
    mu = np.concatenate([region["mu_bar"], region["mu_bar"][::-1]])
    eta = np.concatenate([region["eta_entry"], region["eta_exit"][::-1]])
    return mu, eta


def fmt(x, digits=2):
    """x rounded (no negative zero), or "never" for NaN."""
    if isinstance(x, float) and math.isnan(x):
        return "never"
    text = f"{x:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default="target/jsbsim", help="figures and the figures page (JSBSIM.md)")
    ap.add_argument("--logs", default=None, help="the flights' CSV logs (default OUT/logs)")
    args = ap.parse_args()
    logs_dir = args.logs or os.path.join(args.out, "logs")
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(logs_dir, exist_ok=True)

    flight = vj.Flight("ah1s")
    rotor = vm.rotor(flight.rotor)
    tables = vm.GroundTables(flight.rotor)
    flown = []
    for name, profile, duration, speed, protect in scenarios():
        pair = [flight.fly(name, profile, duration, start_speed_m_s=speed)]
        if protect:
            pair.append(flight.fly(name, profile, duration, start_speed_m_s=speed, protection=PROTECTION))
        for log, kind in zip(pair, ("unprotected", "protected")):
            slug = name.replace(" ", "_").replace("/", "").replace(".", "p")
            log.write_csv(os.path.join(logs_dir, f"{slug}_{kind}.csv"))
        flown.append((name, pair))
        print(f"flown: {name}")

    # The tracks over the regions, at the C_T of the flights (their median): the 8 m/s
    # descents, the approach and the recovery.
    ct = float(np.nanmedian(np.concatenate([p[0]["ct"] for _, p in flown])))
    at = tables.at(ct)
    tracked = [f for f in flown if f[0].startswith("descent 8 ") or not f[0].startswith("descent")]
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for region, colour in [("caution", "tab:orange"), ("warning", "tab:red")]:
        ax.fill(*outline(at[region]), color=colour, alpha=0.25, label=f"{region.capitalize()} region, C_T {ct:.4f}")
    for i, (name, pair) in enumerate(tracked):
        c = plt.cm.tab10(i)
        for log, style, kind in zip(pair, ("-", "--"), ("", ", protected")):
            s = log["time_s"] >= log.settle_s
            ax.plot(log["mu_bar"][s], log["eta"][s], style, color=c, lw=1.2, label=f"{name}{kind}")
    ax.set_xlabel("V_x / V_h (filtered)")
    ax.set_ylabel("V_z / V_h (filtered, climb positive)")
    ax.set_xlim(0, 2.0)
    ax.set_ylim(-1.2, 0.3)
    ax.set_title("JSBSim AH-1S, the monitor in the loop: tracks over the regions")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "track.png"), dpi=110)

    # Levels and descent rates against time for the 8 m/s vertical descent, the approach and
    # the recovery.
    shown = [f for f in flown if f[0] in ("descent 8 m/s at 0 m/s", "steep approach to hover", "entry and recovery by forward speed")]
    fig, axes = plt.subplots(len(shown), 1, figsize=(8, 2.5 * len(shown)), sharex=True)
    for ax, (name, pair) in zip(axes, shown):
        rate = ax.twinx()
        for log, colour, kind in zip(pair, ("tab:blue", "tab:green"), ("unprotected", "protected")):
            t = log["time_s"] - log.settle_s
            ax.step(t, log["level"], where="post", color=colour, lw=1.5, label=f"level, {kind}")
            rate.plot(t, -log["vz_m_s"], ":", color=colour, lw=1, label=f"axial descent rate, {kind}")
        ax.set_yticks([0, 1, 2])
        ax.set_yticklabels(["clear", "caution", "warning"])
        ax.set_ylim(-0.2, 2.6)
        rate.set_ylabel("descent rate, m/s", fontsize=8)
        rate.set_ylim(-1, 12)
        ax.set_title(name, fontsize=9)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = rate.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, fontsize=6, loc="upper left")
    axes[-1].set_xlabel("time since the scenario's start, s")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "levels.png"), dpi=110)

    # The figures page.
    import jsbsim  # noqa: PLC0415

    lines = [
        "# JSBSim AH-1S with the monitor in the loop: figures",
        "",
        "Generated by `python3 docs/examples/jsbsim_ah1s.py --out docs/jsbsim --logs target/jsbsim/logs`",
        f"(JSBSim {jsbsim.__version__}; do not edit: CI runs the command and checks this page). Read",
        "with docs/jsbsim.md. Times in s from the scenario's start (after 10 s of settling),",
        "speeds in m/s, heights and distances in m.",
        "",
        "## Scenarios and settings",
        "",
        f"JSBSim frames of {vj.FRAME_DT_S * 1000:.3f} ms ({1 / vj.FRAME_DT_S:.0f} Hz), the monitor every frame; "
        f"10 s of settling at the start speed before each scenario.",
        "",
        f"- Steady descents: rates {', '.join(f'{r:g}' for r in RATES_M_S)} m/s (ramped at 0.5 m/s2) at ground speeds "
        f"{', '.join(f'{v:g}' for v in SPEEDS_M_S)} m/s, {DESCENT_S:g} s each.",
        f"- Steep approach to hover: from {APPROACH[0]:g} m/s to hover in {APPROACH[2]:g} s, descending at "
        f"{APPROACH[1]:g} m/s, levelled off by {APPROACH[3]:g} s.",
        f"- Entry and recovery: a vertical descent at {RECOVERY[0]:g} m/s; {RECOVERY[1]:g} s after Warning shows, the "
        f"ground speed that leaves the Caution region plus {RECOVERY[2]:g} m/s.",
        f"- Protection: `EnvelopeProtection()`, buffer {PROTECTION.buffer_m_s:g} m/s, lead {PROTECTION.lead_s:g} s, "
        f"exit buffer {PROTECTION.exit_buffer_m_s:g} m/s.",
        "",
        "## The rotor, as the monitor maps JSBSim's files",
        "",
        "| radius m | blades | solidity | lift slope /rad | twist rad | rotor speed rad/s | mass kg | nominal C_T | V_h m/s |",
        "|---|---|---|---|---|---|---|---|---|",
        "| {:.4f} | {} | {:.5f} | {:.2f} | {:.4f} | {:.3f} | {:.1f} | {:.5f} | {:.2f} |".format(
            rotor["radius_m"], rotor["blades"], rotor["solidity"], rotor["lift_slope_per_rad"], rotor["twist_rad"],
            rotor["rotor_speed_rad_s"], rotor["mass_kg"], rotor["ct"], rotor["v_h_m_s"]),
        "",
        f"Regions at C_T {ct:.5f} (the flights' median): Warning from V_z/V_h {at['warning']['eta_entry'][0]:.3f} "
        f"to {at['warning']['eta_exit'][0]:.3f} in axial descent, closed at V_x/V_h {at['warning']['mu_bar_max']:.3f}; "
        f"Caution from {at['caution']['eta_entry'][0]:.3f} to {at['caution']['eta_exit'][0]:.3f}, closed at "
        f"{at['caution']['mu_bar_max']:.3f}.",
        "",
        "## Flights",
        "",
        "| scenario | run | first Caution | first Warning | in Warning | lowest Warning margin | lowest Caution margin | largest descent | height lost | distance |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, pair in flown:
        for log, kind in zip(pair, ("unprotected", "protected")):
            s = vj.summary(log)
            lines.append(
                f"| {name} | {kind} | {fmt(s['first_caution_s'])} | {fmt(s['first_warning_s'])} | {s['time_in_warning_s']:.2f} "
                f"| {fmt(s['lowest_warning_margin_m_s'])} | {fmt(s['lowest_caution_margin_m_s'])} | {s['max_descent_m_s']:.2f} "
                f"| {s['height_lost_m']:.1f} | {s['distance_m']:.1f} |"
            )
    lines += [
        "",
        "## What the protection costs",
        "",
        "Against the unprotected run of the same command: the height kept at the end, the extra",
        "distance, and the extra time to lose 95 % of the unprotected run's height loss (* continued",
        "at the protected run's last 5 s descent rate, where it had not lost that height by the end).",
        "",
        "| scenario | Warning entered, unprotected | Warning entered, protected | height kept | extra distance | extra time |",
        "|---|---|---|---|---|---|",
    ]
    for name, pair in flown:
        if len(pair) == 2:
            c = vj.protection_cost(*pair)
            u, p = vj.summary(pair[0]), vj.summary(pair[1])
            lines.append(
                f"| {name} | {'yes' if u['time_in_warning_s'] > 0 else 'no'} | {'yes' if p['time_in_warning_s'] > 0 else 'no'} "
                f"| {fmt(c['height_kept_m'], 1)} | {fmt(c['extra_distance_m'], 1)} | {fmt(c['extra_time_s'], 1)}{'*' if c['extrapolated'] else ''} |"
            )
    lines += [
        "",
        "## The monitor against the ground tables",
        "",
        "When the unfiltered state first lies inside each region of the ground tables (at each",
        "frame's C_T), and when the monitor shows the level: the delay is the velocity filter's lag",
        "(0.5 s on a descent ramp) and the persistence (1 s), docs/monitor.md.",
        "",
        "| scenario | Caution: state inside | shown | delay | Warning: state inside | shown | delay |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, pair in flown:
        log = pair[0]
        e = vj.state_entry_times(log, tables)
        fc, fw = log.first_caution_s, log.first_warning_s
        d = lambda a, b: fmt(b - a) if not (math.isnan(a) or math.isnan(b)) else "-"  # noqa: E731
        lines.append(
            f"| {name} | {fmt(e['caution'] - log.settle_s)} | {fmt(fc - log.settle_s)} | {d(e['caution'], fc)} "
            f"| {fmt(e['warning'] - log.settle_s)} | {fmt(fw - log.settle_s)} | {d(e['warning'], fw)} |"
        )
    lines += ["", "Plots: [track.png](track.png), [levels.png](levels.png).", ""]
    with open(os.path.join(args.out, "JSBSIM.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    print(f"wrote {args.out}/JSBSIM.md, track.png, levels.png; logs in {logs_dir}")


if __name__ == "__main__":
    main()
