"""The monitor in JSBSim's loop: the AH-1S flown by JSBSim, the monitor called every frame.

JSBSim (``pip install jsbsim``, 1.3) flies the helicopter with its own rotor model (FGRotor:
Glauert momentum inflow with a first-order lag, no VRS physics); the monitor, configured from
the same aircraft files (``vrs_monitor.rotor(aircraft_path())``: JSBSim's FGRotor mapped as
docs/jsbsim.md states), predicts. Each frame the monitor receives what a flight computer
would: the rotor hub's airspeed through the firmware's own frame conversion
(:func:`vrs_monitor.rotor_airspeed`: the NED velocity of the hub, the wind, the attitude
quaternion), JSBSim's rotor thrust as the measured thrust, the air density and the rotor speed.

- :class:`Flight` runs one flight: the rotor spun up on the ground, the aircraft placed at a
  height with ``run_ic()`` (the rotor keeps turning), held by JSBSim's AFCS attitude channels
  with the outer loops of :class:`Autopilot`, following a :class:`Command` profile.
- :class:`EnvelopeProtection` limits the commanded descent rate from the monitor's outputs
  (its control law is in its docstring and in docs/jsbsim.md).
- :class:`FlightLog` holds every frame: the monitor's inputs (replay's columns), its outputs
  (the schema's names), JSBSim's rotor state and the commands; it writes a CSV that
  ``host-sim replay --ignore-columns ...`` reads back (:meth:`FlightLog.replay_args`).
- :func:`steady_descent`, :func:`steep_approach` and :func:`entry_and_recovery` are the
  scenarios of docs/jsbsim.md.

Units are SI; JSBSim's properties (ft, lbf, slug) are converted once, here.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

from . import OUTPUT_FIELDS, Monitor, _native

#: Metres per foot.
M_PER_FT = 0.3048
#: Newtons per pound-force.
N_PER_LBF = 4.4482216152605
#: kg/m³ per slug/ft³.
KG_M3_PER_SLUG_FT3 = 14.593902937206364 / M_PER_FT**3
#: JSBSim's frame time step, s (120 Hz; JSBSim's own AH-1S test script flies at 133 Hz).
FRAME_DT_S = 1.0 / 120.0

#: The monitor's inputs as logged (host-sim replay's columns, the schema's names).
INPUT_COLUMNS = ["time_s", "vx_m_s", "vz_m_s", "thrust_n", "density_kg_m3", "rotor_speed_rad_s"]
#: JSBSim's state, the commands and the frame-conversion check, logged beside.
STATE_COLUMNS = [
    "h_agl_m",
    "v_north_m_s",
    "v_east_m_s",
    "v_down_m_s",
    "ground_speed_m_s",
    "theta_rad",
    "phi_rad",
    "psi_rad",
    "vx_body_m_s",
    "vz_body_m_s",
    "jsbsim_thrust_n",
    "jsbsim_ct",
    "jsbsim_inflow_ratio",
    "jsbsim_induced_inflow_ratio",
    "jsbsim_advance_ratio",
    "collective_cmd_norm",
    "command_descent_rate_m_s",
    "command_forward_speed_m_s",
    "flown_descent_rate_m_s",
    "flown_forward_speed_m_s",
    "protection_active",
]
OUTPUT_COLUMNS = [f["name"] for f in OUTPUT_FIELDS]


def _jsbsim():
    try:
        import jsbsim  # noqa: PLC0415 (an optional dependency)
    except ImportError as e:  # pragma: no cover - exercised without jsbsim
        raise ImportError("vrs_monitor.jsbsim needs JSBSim: pip install 'jsbsim>=1.3,<1.4'") from e
    return jsbsim


def root_dir() -> str:
    """JSBSim's data directory (aircraft, engines, systems) of the installed package."""
    return _jsbsim().get_default_root_dir()


def aircraft_path(name: str = "ah1s", root: Optional[str] = None) -> str:
    """The aircraft file ``ROOT/aircraft/NAME/NAME.xml`` (a rotor spec the monitor accepts)."""
    return os.path.join(root or root_dir(), "aircraft", name, f"{name}.xml")


@dataclass(frozen=True)
class Command:
    """What the crew or autopilot asks for: a vertical descent rate (m/s, positive down) and
    a ground speed along the heading (m/s)."""

    descent_rate_m_s: float
    forward_speed_m_s: float


def quaternion_from_euler(phi: float, theta: float, psi: float) -> Tuple[float, float, float, float]:
    """The body-to-NED quaternion ``[w, x, y, z]`` of 3-2-1 Euler angles (rad), as an AHRS
    gives it."""
    cr, sr = math.cos(phi / 2), math.sin(phi / 2)
    cp, sp = math.cos(theta / 2), math.sin(theta / 2)
    cy, sy = math.cos(psi / 2), math.sin(psi / 2)
    return (
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )


def _dcm(q) -> np.ndarray:
    """Body-to-NED direction-cosine matrix of a unit quaternion."""
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


class _PI:
    """A PI loop with output limits and conditional integration (no wind-up)."""

    def __init__(self, kp: float, ki: float, lo: float, hi: float, start: float):
        self.kp, self.ki, self.lo, self.hi, self.i = kp, ki, lo, hi, start

    def __call__(self, error: float, dt: float) -> float:
        u = self.kp * error + self.i
        if self.lo < u < self.hi or (u >= self.hi and error < 0) or (u <= self.lo and error > 0):
            self.i += self.ki * error * dt
        return min(max(u, self.lo), self.hi)


class Autopilot:
    """The loops that fly JSBSim's AH-1S (its trimmer does not converge in flight): JSBSim's
    AFCS attitude and heading channels, with outer loops written here —

    - collective (``fcs/collective-cmd-norm``): PI on the vertical-speed error, 0.03 and 0.02
      per m/s (and per m) from the hover collective 0.615;
    - pitch (``ap/afcs/manual/theta-trim-rad``): PI on the ground-speed error along the
      heading, 0.04 rad per m/s and 0.002 rad per m, limited to ±0.25 rad;
    - roll (``ap/afcs/manual/phi-trim-rad``): the same on the lateral ground speed (held at 0).

    Gains chosen by flying: they hold a commanded descent rate to 0.1 m/s and the ground speed
    to 0.3 m/s in steady flight; a 10 m/s ground-speed step overshoots by about 10 %.
    """

    def __init__(self):
        self.collective = _PI(0.03, 0.02, 0.0, 1.0, 0.615)
        self.pitch = _PI(0.04, 0.002, -0.25, 0.25, -0.0064)
        self.roll = _PI(0.04, 0.002, -0.25, 0.25, -0.049)

    def __call__(self, fdm, command: Command, v_down: float, ground: float, lateral: float, dt: float) -> None:
        fdm["fcs/collective-cmd-norm"] = self.collective(v_down - command.descent_rate_m_s, dt)
        fdm["ap/afcs/manual/theta-trim-rad"] = self.pitch(ground - command.forward_speed_m_s, dt)
        fdm["ap/afcs/manual/phi-trim-rad"] = self.roll(-lateral, dt)


class EnvelopeProtection:
    """A VRS descent-rate limiter driven by the monitor's outputs.

    With d the rotor's axial descent rate (−V_z), m_C the Caution descent margin
    (``descent_margin_caution_m_s``: the descent-rate increase, at the current V_x, until the
    Caution region is entered; 0 inside), t_W the predicted time to Warning and x_C the
    forward-speed increase that leaves the Caution region, each frame:

    1. **Limit**: the descent-rate command is at most d + m_C − b, the Caution boundary at the
       current forward speed less a buffer b (``buffer_m_s``). No margin (no region at this V_x,
       or the rotor beyond it) sets no limit.
    2. **Anticipation**: while t_W < ``lead_s``, the command is at most d (no further increase).
    3. **Escape**: inside the Caution region (or with Caution shown) the command is at most
       d − b (the descent is reduced) and the forward-speed command at least the ground speed
       plus x_C plus ``exit_buffer_m_s``.

    The limits apply to the vertical-speed and ground-speed commands the autopilot follows;
    the margins are measured on the rotor axis (the two differ by the attitude, a few degrees).
    """

    def __init__(self, buffer_m_s: float = 1.0, lead_s: float = 3.0, exit_buffer_m_s: float = 1.0):
        self.buffer_m_s, self.lead_s, self.exit_buffer_m_s = buffer_m_s, lead_s, exit_buffer_m_s

    def __call__(self, command: Command, outputs: Dict, ground_speed_m_s: float) -> Tuple[Command, bool]:
        d = -outputs["vz_filtered_m_s"]
        limit = math.inf
        margin = outputs["descent_margin_caution_m_s"]
        if not math.isnan(margin):
            limit = d + margin - self.buffer_m_s
        if outputs["time_to_warning_s"] < self.lead_s:
            limit = min(limit, d)
        forward = command.forward_speed_m_s
        inside = bool(outputs["inside_caution"]) or outputs["level"] in (1, 2)
        if inside:
            limit = min(limit, d - self.buffer_m_s)
            exit_speed = outputs["forward_speed_to_exit_caution_m_s"]
            if not math.isnan(exit_speed):
                forward = max(forward, ground_speed_m_s + exit_speed + self.exit_buffer_m_s)
        descent = min(command.descent_rate_m_s, limit)
        active = descent < command.descent_rate_m_s or forward > command.forward_speed_m_s
        return Command(descent, forward), active


@dataclass
class FlightLog:
    """Every frame of a flight, by column (numpy arrays), and how it was flown."""

    name: str
    rotor: str
    columns: Dict[str, np.ndarray]
    #: Frames before the scenario's time 0 (the settling after ``run_ic``), logged too.
    settle_s: float

    def __getitem__(self, key: str) -> np.ndarray:
        return self.columns[key]

    def first_time(self, mask: np.ndarray) -> float:
        """The first time_s where ``mask`` holds (NaN: never)."""
        i = np.flatnonzero(mask)
        return float(self["time_s"][i[0]]) if len(i) else math.nan

    @property
    def first_caution_s(self) -> float:
        return self.first_time(_alert(self["level"]))

    @property
    def first_warning_s(self) -> float:
        return self.first_time(self["level"] == 2)

    def write_csv(self, path: str) -> None:
        """The log as CSV: the monitor's inputs first (host-sim replay's columns), its outputs,
        then JSBSim's state. Floats are written exactly (the f32 values the monitor got are
        exact in decimal), NaN as ``NaN``."""
        names = INPUT_COLUMNS + OUTPUT_COLUMNS + STATE_COLUMNS
        cols = [self.columns[n] for n in names]
        with open(path, "w", encoding="utf-8") as f:
            f.write(f"# JSBSim flight {self.name}, rotor {self.rotor}: vrs_monitor.jsbsim\n")
            f.write(",".join(names) + "\n")
            for i in range(len(cols[0])):
                f.write(",".join(_cell(c[i]) for c in cols) + "\n")

    def replay_args(self, csv_path: str) -> List[str]:
        """``host-sim replay`` arguments that replay this log's CSV with the monitor it ran."""
        return ["replay", csv_path, "--rotor", self.rotor, "--ignore-columns", ",".join(OUTPUT_COLUMNS + STATE_COLUMNS)]


def _inside(region: Dict, mu_bar: float, eta: float) -> bool:
    """Inside a region of :meth:`vrs_monitor.GroundTables.at` (its nodes joined by straight
    lines, as the monitor reads them)."""
    if region["empty"] or not mu_bar <= region["mu_bar_max"]:
        return False
    exit_ = np.interp(mu_bar, region["mu_bar"], region["eta_exit"])
    entry = np.interp(mu_bar, region["mu_bar"], region["eta_entry"])
    return bool(exit_ < eta < entry)


def _alert(level: np.ndarray) -> np.ndarray:
    """Frames showing Caution or Warning (codes 1, 2; Invalid, 3, is not an alert)."""
    return (level == 1) | (level == 2)


def state_entry_times(log: FlightLog, tables=None) -> Dict[str, float]:
    """When the rotor's unfiltered state first lies inside each region: V_x/V_h and V_z/V_h of
    each frame (the logged inputs over the monitor's V_h) against the ground tables' regions
    at that frame's C_T (``tables``: a :class:`vrs_monitor.GroundTables`; default the log's
    rotor's). Time as logged (NaN: never). The monitor shows each level later, by its velocity
    filter's lag and its persistence (docs/monitor.md)."""
    from . import GroundTables  # noqa: PLC0415

    tables = tables or GroundTables(log.rotor)
    out = {}
    t, vh, ct = log["time_s"], log["v_h_m_s"], log["ct"]
    for name in ("caution", "warning"):
        out[name] = math.nan
        for i in range(len(t)):
            if t[i] < log.settle_s or math.isnan(ct[i]):
                continue
            mu_bar, eta = log["vx_m_s"][i] / vh[i], log["vz_m_s"][i] / vh[i]
            if eta < 0 and _inside(tables.at(float(ct[i]))[name], mu_bar, eta):
                out[name] = float(t[i])
                break
    return out


def summary(log: FlightLog) -> Dict[str, float]:
    """A flight's figures over the scenario (after the settling): first Caution and Warning
    (s from the scenario's start; NaN never), time in Warning and in Caution or above (s),
    the lowest descent margins (m/s; 0 once inside), height lost and distance flown (m), the
    largest axial descent rate (m/s), the scenario's duration (s)."""
    s = log["time_s"] >= log.settle_s
    t = log["time_s"][s] - log.settle_s
    dt = np.diff(t, prepend=t[0])
    level = log["level"][s]

    def first(mask):
        i = np.flatnonzero(mask)
        return float(t[i[0]]) if len(i) else math.nan

    def lowest(name):
        m = log[name][s]
        return float(np.nanmin(m)) if np.any(~np.isnan(m)) else math.nan

    return {
        "first_caution_s": first(_alert(level)),
        "first_warning_s": first(level == 2),
        "time_in_warning_s": float(np.sum(dt[level == 2])),
        "time_in_caution_s": float(np.sum(dt[_alert(level)])),
        "lowest_warning_margin_m_s": lowest("descent_margin_warning_m_s"),
        "lowest_caution_margin_m_s": lowest("descent_margin_caution_m_s"),
        "height_lost_m": float(log["h_agl_m"][s][0] - log["h_agl_m"][s][-1]),
        "distance_m": float(np.sum(log["ground_speed_m_s"][s] * dt)),
        "max_descent_m_s": float(-np.min(log["vz_m_s"][s])),
        "duration_s": float(t[-1]),
    }


def protection_cost(unprotected: FlightLog, protected: FlightLog) -> Dict[str, float]:
    """What the protection costs against the unprotected run of the same command: the height
    it kept (m, protected minus unprotected at the end), the extra distance (m), and the extra
    time to lose 95 % of the unprotected run's height loss (s; 95 %: a flight that levels off
    nears its final height slowly; when the protected run did not lose it within the scenario,
    continued at its last 5 s mean descent rate: ``extrapolated``)."""
    u, p = summary(unprotected), summary(protected)
    target = 0.95 * u["height_lost_m"]
    s = protected["time_s"] >= protected.settle_s
    t = protected["time_s"][s] - protected.settle_s
    lost = protected["h_agl_m"][s][0] - protected["h_agl_m"][s]
    reached = np.flatnonzero(lost >= target)
    extrapolated = len(reached) == 0
    if not extrapolated:
        t_p = float(t[reached[0]])
    else:
        last = t >= t[-1] - 5.0
        rate = (lost[last][-1] - lost[last][0]) / (t[last][-1] - t[last][0])
        t_p = float(t[-1] + (target - lost[-1]) / rate) if rate > 0 else math.inf
    su = unprotected["time_s"] >= unprotected.settle_s
    tu = unprotected["time_s"][su] - unprotected.settle_s
    lost_u = unprotected["h_agl_m"][su][0] - unprotected["h_agl_m"][su]
    t_u = float(tu[np.flatnonzero(lost_u >= target)[0]])
    return {
        "height_kept_m": u["height_lost_m"] - p["height_lost_m"],
        "extra_distance_m": p["distance_m"] - u["distance_m"],
        "extra_time_s": t_p - t_u,
        "extrapolated": extrapolated,
    }


def _cell(v) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    x = float(v)
    return "NaN" if math.isnan(x) else repr(x)


class Flight:
    """One JSBSim flight of an aircraft with the monitor in the loop.

    ``aircraft`` is a JSBSim model name in JSBSim's data (``ah1s``); ``rotor`` the monitor's
    rotor spec (default: that aircraft's file, as ``vrs_monitor.rotor`` maps it). The monitor
    runs every ``monitor_every`` frames of ``FRAME_DT_S`` (1: every frame, 120 Hz).
    """

    def __init__(
        self,
        aircraft: str = "ah1s",
        rotor: Optional[str] = None,
        monitor_every: int = 1,
        root: Optional[str] = None,
    ):
        jsbsim = _jsbsim()
        jsbsim.FGJSBBase().debug_lvl = 0  # no start-up banner
        self.root = root or root_dir()
        self.rotor = rotor or aircraft_path(aircraft, self.root)
        self.aircraft = aircraft
        if not isinstance(monitor_every, int) or monitor_every < 1:
            raise ValueError(f"monitor_every = {monitor_every!r}: a whole number of frames, at least 1")
        self.monitor_every = monitor_every
        self.fdm = jsbsim.FGFDMExec(self.root)
        self.fdm.set_debug_level(0)
        if not self.fdm.load_model(aircraft):
            raise ValueError(f"JSBSim cannot load aircraft {aircraft!r} from {self.root}")
        self.fdm.set_dt(FRAME_DT_S)

    def _spin_up(self) -> None:
        """The rotor spun up on the ground by the rpm governor (20 s), collective down."""
        f = self.fdm
        f["ic/terrain-elevation-ft"] = 0.0
        f["ic/h-agl-ft"] = 6.3
        f["ic/psi-true-deg"] = 0.0
        f.run_ic()
        for prop, value in [
            ("propulsion/tank[0]/contents-lbs", 0.0),
            ("propulsion/tank[1]/contents-lbs", 0.0),
            ("fcs/adj/collective-profile", 0.0),
            ("fcs/adj/center-sensitivity", 1.0),
            ("fcs/collective-cmd-norm", 0.0),
            ("fcs/rpm-governor-active-norm", 1.0),
        ]:
            f[prop] = value
        while f.get_sim_time() < 20.0:
            f.run()

    def _place(self, height_m: float, forward_speed_m_s: float) -> None:
        """Raised to ``height_m`` above ground at the given speed by ``run_ic()`` (which keeps
        the rotor turning), hover trims, AFCS attitude and heading channels engaged, one
        second flown."""
        f = self.fdm
        f["ic/h-agl-ft"] = height_m / M_PER_FT
        f["ic/u-fps"], f["ic/v-fps"], f["ic/w-fps"] = forward_speed_m_s / M_PER_FT, 0.0, 0.0
        f["ic/theta-deg"], f["ic/phi-deg"], f["ic/psi-true-deg"] = 0.0, -2.8, 0.0
        f.run_ic()
        f["fcs/elevator-cmd-norm"], f["fcs/aileron-cmd-norm"], f["fcs/rudder-cmd-norm"] = -0.1558, 0.19, 0.39
        for channel in ("pitch", "roll", "yaw"):
            f[f"ap/afcs/{channel}-channel-active-norm"] = 1.0
        f["ap/afcs/psi-trim-rad"] = 0.0
        f["fcs/collective-cmd-norm"] = 0.615
        # JSBSim's rotor builds its thrust anew after run_ic (0 to the weight in about 0.5 s):
        # one second at the hover collective before the monitor's first frame.
        t = f.get_sim_time()
        while f.get_sim_time() < t + 1.0:
            f.run()

    def fly(
        self,
        name: str,
        profile: Callable[[float, Optional[Dict]], Command],
        duration_s: float,
        height_m: float = 900.0,
        start_speed_m_s: float = 0.0,
        settle_s: float = 10.0,
        protection: Optional[EnvelopeProtection] = None,
    ) -> FlightLog:
        """Flies ``profile`` (time since the scenario's start and the monitor's last outputs →
        :class:`Command`) for ``duration_s`` after ``settle_s`` of settling at the start speed,
        from ``height_m``; every frame logged (time_s from the start of settling)."""
        for field, value, lo, hi in [
            ("duration_s", duration_s, FRAME_DT_S, 3600.0),
            ("height_m", height_m, 50.0, 5000.0),
            ("start_speed_m_s", start_speed_m_s, 0.0, 60.0),
            ("settle_s", settle_s, 0.0, 600.0),
        ]:
            if not (isinstance(value, (int, float)) and lo <= value <= hi):
                raise ValueError(f"{field} = {value!r} is outside the accepted range [{lo}, {hi}]")
        self._spin_up()
        self._place(height_m, start_speed_m_s)
        f = self.fdm
        monitor = Monitor(rotor=self.rotor)
        autopilot = Autopilot()
        hover = Command(0.0, start_speed_m_s)
        log: Dict[str, List] = {n: [] for n in INPUT_COLUMNS + OUTPUT_COLUMNS + STATE_COLUMNS}
        t0 = f.get_sim_time()
        t_prev: Optional[float] = None
        outputs: Optional[Dict] = None
        frame = 0
        end = settle_s + duration_s
        while True:
            t = f.get_sim_time() - t0
            if t > end + 1e-9:
                break
            s = self._state()
            if frame % self.monitor_every == 0:
                # The monitor's inputs, rounded to f32 once: what it gets is what is logged.
                x = {k: float(np.float32(s[k])) for k in INPUT_COLUMNS[1:]}
                dt = 0.0 if t_prev is None else t - t_prev
                t_prev = t
                o = monitor.update(dt, x["vx_m_s"], x["vz_m_s"], thrust_n=x["thrust_n"],
                                   density_kg_m3=x["density_kg_m3"], rotor_speed_rad_s=x["rotor_speed_rad_s"])
                outputs = dict(o)
                outputs["vz_filtered_m_s"] = o["eta"] * o["v_h_m_s"]
                outputs["ground_speed_m_s"] = s["ground_speed_m_s"]
                row = {"time_s": t, **x, **{k: o[k] for k in OUTPUT_COLUMNS}}
            else:
                row = None
            command = hover if t < settle_s else profile(t - settle_s, outputs)
            flown, active = command, False
            if protection is not None and outputs is not None and t >= settle_s:
                flown, active = protection(command, outputs, s["ground_speed_m_s"])
            autopilot(f, flown, s["v_down_m_s"], s["ground_speed_m_s"], s["lateral_speed_m_s"], FRAME_DT_S)
            if row is not None:
                row.update({k: s[k] for k in STATE_COLUMNS if k in s})
                row["collective_cmd_norm"] = f["fcs/collective-cmd-norm"]
                row["command_descent_rate_m_s"] = command.descent_rate_m_s
                row["command_forward_speed_m_s"] = command.forward_speed_m_s
                row["flown_descent_rate_m_s"] = flown.descent_rate_m_s
                row["flown_forward_speed_m_s"] = flown.forward_speed_m_s
                row["protection_active"] = active
                for k in log:
                    log[k].append(row[k])
            f.run()
            frame += 1
        columns = {k: np.asarray(v) for k, v in log.items()}
        return FlightLog(name=name, rotor=self.rotor, columns=columns, settle_s=settle_s)

    def _state(self) -> Dict[str, float]:
        """JSBSim's state in SI, and the monitor's inputs from it."""
        f = self.fdm
        phi, theta, psi = f["attitude/phi-rad"], f["attitude/theta-rad"], f["attitude/psi-rad"]
        q = quaternion_from_euler(phi, theta, psi)
        v_ned = np.array([f["velocities/v-north-fps"], f["velocities/v-east-fps"], f["velocities/v-down-fps"]]) * M_PER_FT
        wind = np.array(
            [f["atmosphere/total-wind-north-fps"], f["atmosphere/total-wind-east-fps"], f["atmosphere/total-wind-down-fps"]]
        ) * M_PER_FT
        # The hub relative to the CG, body axes (JSBSim's structural frame: x aft, y right, z up).
        hub = np.array([f["propulsion/engine/x-position"], f["propulsion/engine/y-position"], f["propulsion/engine/z-position"]])
        cg = np.array([f["inertia/cg-x-in"], f["inertia/cg-y-in"], f["inertia/cg-z-in"]])
        d = (hub - cg) * 0.0254
        r_body = np.array([-d[0], d[1], -d[2]])
        omega = np.array([f["velocities/p-rad_sec"], f["velocities/q-rad_sec"], f["velocities/r-rad_sec"]])
        v_hub_ned = v_ned + _dcm(q) @ np.cross(omega, r_body)
        vx, vz = _native.rotor_airspeed(v_hub_ned.tolist(), wind.tolist(), list(q))
        # The same from JSBSim's body airspeed and aero rates (a check of the conversion).
        uvw = np.array([f["velocities/u-aero-fps"], f["velocities/v-aero-fps"], f["velocities/w-aero-fps"]]) * M_PER_FT
        pqr = np.array([f["velocities/p-aero-rad_sec"], f["velocities/q-aero-rad_sec"], f["velocities/r-aero-rad_sec"]])
        body = uvw + np.cross(pqr, r_body)
        ground = v_ned[0] * math.cos(psi) + v_ned[1] * math.sin(psi)
        lateral = -v_ned[0] * math.sin(psi) + v_ned[1] * math.cos(psi)
        thrust = f["propulsion/engine/thrust-lbs"] * N_PER_LBF
        return {
            "vx_m_s": vx,
            "vz_m_s": vz,
            "thrust_n": thrust,
            "density_kg_m3": f["atmosphere/rho-slugs_ft3"] * KG_M3_PER_SLUG_FT3,
            "rotor_speed_rad_s": f["propulsion/engine/rotor-rpm"] * math.pi / 30.0,
            "h_agl_m": f["position/h-agl-ft"] * M_PER_FT,
            "v_north_m_s": v_ned[0],
            "v_east_m_s": v_ned[1],
            "v_down_m_s": v_ned[2],
            "ground_speed_m_s": ground,
            "lateral_speed_m_s": lateral,
            "theta_rad": theta,
            "phi_rad": phi,
            "psi_rad": psi,
            "vx_body_m_s": math.hypot(body[0], body[1]),
            "vz_body_m_s": -body[2],
            "jsbsim_thrust_n": thrust,
            "jsbsim_ct": f["propulsion/engine/thrust-coefficient"],
            "jsbsim_inflow_ratio": f["propulsion/engine/inflow-ratio"],
            "jsbsim_induced_inflow_ratio": f["propulsion/engine/induced-inflow-ratio"],
            "jsbsim_advance_ratio": f["propulsion/engine/advance-ratio"],
        }


def steady_descent(rate_m_s: float, speed_m_s: float, ramp_m_s2: float = 0.5) -> Callable:
    """A steady descent at ``rate_m_s`` and ground speed ``speed_m_s``, the rate ramped at
    ``ramp_m_s2`` from level flight."""

    def profile(t: float, _outputs) -> Command:
        return Command(min(rate_m_s, ramp_m_s2 * t), speed_m_s)

    return profile


def steep_approach(start_speed_m_s: float = 20.0, rate_m_s: float = 5.0, decel_s: float = 30.0, descent_s: float = 36.0) -> Callable:
    """A steep approach to hover: descending at ``rate_m_s`` while the ground speed falls
    linearly from ``start_speed_m_s`` to 0 over ``decel_s``, then a level-off to hover after
    ``descent_s`` (the rate ramped at 0.5 m/s² in and out)."""

    def profile(t: float, _outputs) -> Command:
        speed = max(0.0, start_speed_m_s * (1.0 - t / decel_s))
        rate = min(rate_m_s, 0.5 * t, max(0.0, 0.5 * (descent_s - t)))
        return Command(rate, speed)

    return profile


def entry_and_recovery(rate_m_s: float = 8.0, hold_s: float = 2.0, exit_buffer_m_s: float = 1.0) -> Callable:
    """A vertical descent at ``rate_m_s`` into the region; ``hold_s`` after Warning shows, the
    recovery by forward speed: the ground-speed command becomes the speed the monitor gives to
    leave the Caution region (which contains Warning's) at that moment — the ground speed plus
    ``forward_speed_to_exit_caution_m_s`` plus ``exit_buffer_m_s`` — the descent-rate command
    unchanged."""
    state = {"warning_at": None, "target": None}

    def profile(t: float, outputs) -> Command:
        if outputs is not None and state["warning_at"] is None and outputs["level"] == 2:
            state["warning_at"] = t
        if state["warning_at"] is not None and t >= state["warning_at"] + hold_s:
            if state["target"] is None:
                x = outputs["forward_speed_to_exit_caution_m_s"]
                state["target"] = outputs["ground_speed_m_s"] + (0.0 if math.isnan(x) else x) + exit_buffer_m_s
            return Command(rate_m_s, state["target"])
        return Command(min(rate_m_s, 0.5 * t), 0.0)

    return profile
