"""The monitor in JSBSim's loop (vrs_monitor.jsbsim, docs/jsbsim.md): one short descent of the
AH-1S into the vortex ring state (55 s of simulated time with its settling, about 2 s of wall
time), flown without and with the envelope protection, against the ground tables and against
host-sim replay of its own log.

JSBSim is an optional dependency: without it these tests are skipped, unless
VRS_REQUIRE_JSBSIM=1 (CI) makes its absence a failure.
"""

import csv
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import vrs_monitor as vm

if os.environ.get("VRS_REQUIRE_JSBSIM") == "1":
    import jsbsim  # noqa: F401 (CI: JSBSim must be there)
else:
    pytest.importorskip("jsbsim")

from vrs_monitor import jsbsim as vj  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[3]
#: The monitor's persistence and velocity filter (MonitorConfig::DAUPHIN, the ground library's
#: monitors: docs/monitor.md).
ENTRY_S, FILTER_S = 1.0, 0.5
#: The boundary follows C_T with a lag of up to ten samples (docs/monitor.md), one frame each.
TRACKING_S = 10 * vj.FRAME_DT_S


@pytest.fixture(scope="module")
def flights():
    flight = vj.Flight("ah1s")
    profile = vj.steady_descent(8.0, 0.0)
    unprotected = flight.fly("descent 8 m/s", profile, 45.0)
    protected = flight.fly("descent 8 m/s", profile, 45.0, protection=vj.EnvelopeProtection())
    return unprotected, protected


def test_the_jsbsim_files_map_as_the_repository_fixture():
    """The installed JSBSim's AH-1S maps to the rotor host-sim's tests use (their fixture,
    host-sim/data/jsbsim, copies the elements the monitor reads): equal field by field."""
    installed = vm.rotor(vj.aircraft_path("ah1s"))
    fixture = vm.rotor(str(REPO / "host-sim/data/jsbsim/ah1s/ah1s.xml"))
    assert installed == fixture
    a = vm.jsbsim_aircraft(vj.aircraft_path("ah1s"))
    assert a["rotor_file"].endswith(os.path.join("Engines", "ah1s_rotor.xml"))


def test_the_frame_conversion_agrees_with_jsbsims_body_airspeed(flights):
    """V_x, V_z through the firmware's frame conversion (NED hub velocity, wind, quaternion)
    against JSBSim's own body airspeed and rates at the hub: the same to f32 rounding (at up to
    10 m/s an f32 ulp is 1e-6 m/s; the conversion's nine products and sums: 1e-5)."""
    log, _ = flights
    assert np.max(np.abs(log["vx_m_s"] - log["vx_body_m_s"])) <= 1e-5
    assert np.max(np.abs(log["vz_m_s"] - log["vz_body_m_s"])) <= 1e-5
    # JSBSim's own C_T has the monitor's definition T / (rho pi R^2 (Omega R)^2): equal within
    # 1e-3 (JSBSim evaluates it inside its rotor step; a different definition would differ by a
    # factor such as sigma or 2).
    assert np.max(np.abs(log["jsbsim_ct"] / log["ct"] - 1.0)) <= 1e-3


def test_first_caution_and_warning_where_the_ground_tables_put_them(flights):
    """The unprotected descent enters both regions; each level shows after the unfiltered
    state enters its region of the ground tables (at the frame's C_T) by at least the
    persistence and at most the persistence, the velocity filter's lag on a descent ramp, the
    tables' tracking lag and one frame."""
    log, _ = flights
    entered = vj.state_entry_times(log)
    shown = {"caution": log.first_caution_s, "warning": log.first_warning_s}
    for level in ("caution", "warning"):
        assert not math.isnan(entered[level]), f"the descent never entered the {level} region"
        delay = shown[level] - entered[level]
        assert ENTRY_S - 1e-9 <= delay <= ENTRY_S + FILTER_S + TRACKING_S + vj.FRAME_DT_S, (level, delay)


def test_the_protected_descent_never_enters_warning(flights):
    """The same command flown with the protection: never Warning (nor Caution), its lowest
    Warning descent margin above the limiter's 1 m/s buffer less the collective loop's
    overshoot (0.5 m/s), while the unprotected run spends most of the descent in Warning."""
    unprotected, protected = flights
    u, p = vj.summary(unprotected), vj.summary(protected)
    assert u["time_in_warning_s"] > 20.0, u
    assert p["time_in_warning_s"] == 0.0 and p["time_in_caution_s"] == 0.0, p
    assert p["lowest_warning_margin_m_s"] > 0.5, p
    cost = vj.protection_cost(unprotected, protected)
    assert cost["height_kept_m"] > 0.0


def test_host_sim_replay_of_the_log_gives_the_same_outputs_bit_for_bit(flights, host_sim, tmp_path):
    """The logged frames (the inputs the monitor got, written exactly) replayed by host-sim
    give every output of the schema, levels included, bit for bit (NaN as NaN)."""
    for log in flights:
        path = tmp_path / "log.csv"
        log.write_csv(str(path))
        out = tmp_path / "replayed.csv"
        p = subprocess.run([host_sim, *log.replay_args(str(path)), "-o", str(out)], capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        with open(out, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        assert len(rows) == len(log["time_s"])
        for name in vj.OUTPUT_COLUMNS:
            a = np.array([float(r[name]) for r in rows], dtype=np.float32)
            b = np.asarray(log[name], dtype=np.float32)
            same = (a.view(np.uint32) == b.view(np.uint32)) | (np.isnan(a) & np.isnan(b))
            assert same.all(), (name, np.flatnonzero(~same)[:5])
