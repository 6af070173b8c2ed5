"""The Python package against closed forms and against host-sim itself (the same crate and the
same file rules underneath, so the comparisons are bit for bit, not within a tolerance).

host-sim is run as a program: the binary named by $HOST_SIM, or the repository's
target/debug/host-sim (what `cargo test --workspace` builds) or target/release/host-sim.
"""

import csv
import json
import math
import pathlib
import re
import subprocess

import numpy as np
import pytest

import vrs_monitor as vm

REPO = pathlib.Path(__file__).resolve().parents[3]


def run(host_sim, *args):
    p = subprocess.run([host_sim, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def f32_bits(a):
    """f32 bits, every NaN as one NaN."""
    a = np.asarray(a, dtype=np.float32).copy()
    a[np.isnan(a)] = np.float32("nan")
    return a.view(np.uint32)


# --- inflow and heave stability ---------------------------------------------------------------


def test_momentum_theory_is_its_closed_form():
    """(P1) in climb and hover: ν = −η/2 + sqrt(η²/4 + 1). f32 evaluation of a square root and
    a few operations: a few ulps, so 1e-6 relative."""
    eta = np.linspace(0.0, 3.0, 31)
    nu = vm.inflow(eta, 0.0, 0.006, model="mt")["nu"]
    exact = -eta / 2 + np.sqrt(eta**2 / 4 + 1)
    assert nu.dtype == np.float32 and nu.shape == eta.shape
    np.testing.assert_allclose(nu, exact, rtol=1e-6)


def test_inputs_broadcast_like_numpy():
    r = vm.inflow(np.linspace(-2, 0, 5)[:, None], np.array([0.0, 0.5, 1.0]), 0.006)
    assert r["nu"].shape == (5, 3) and r["status"].shape == (5, 3)
    # One column is the 1-D call at that μ̄.
    one = vm.inflow(np.linspace(-2, 0, 5), 0.5, 0.006)
    assert np.array_equal(f32_bits(r["nu"][:, 1]), f32_bits(one["nu"]))


@pytest.mark.parametrize("eta,mu_bar,ct", [(-1.2, 0.3, 0.006), (-0.6, 0.0, 0.004), (-1.8, 0.8, 0.009)])
def test_rvm_inflow_is_host_sims(host_sim, eta, mu_bar, ct):
    code, out, err = run(host_sim, "inflow", "--eta", str(eta), "--mu-bar", str(mu_bar), "--ct", str(ct), "--json")
    assert code == 0, err
    want = json.loads(out)
    got = vm.inflow(eta, mu_bar, ct, model="rvm")
    for k in ["nu", "nu0", "eta_plus_nu", "nu_eta", "nu_mu"]:
        assert f32_bits(got[k]) == f32_bits(want[k]), k


def test_a_preset_names_the_rvms_constants(tmp_path):
    """`preset=` is the model name's preset: paper, calibrated, or a file (here the shipped
    calibrated preset copied, which must give the calibrated model's values to the bit)."""
    eta = np.linspace(-2.0, 0.5, 26)
    paper = vm.inflow(eta, 0.2, 0.006, model="rvm", preset="paper")["nu"]
    assert np.array_equal(f32_bits(paper), f32_bits(vm.inflow(eta, 0.2, 0.006, model="rvm-paper")["nu"]))
    copy = tmp_path / "mine.toml"
    copy.write_text((REPO / "host-sim/presets/calibrated.toml").read_text())
    mine = vm.inflow(eta, 0.2, 0.006, model="rvm", preset=str(copy))["nu"]
    assert np.array_equal(f32_bits(mine), f32_bits(vm.inflow(eta, 0.2, 0.006)["nu"]))
    assert not np.array_equal(f32_bits(paper), f32_bits(mine))
    with pytest.raises(vm.VrsError, match="applies to the RVM only"):
        vm.inflow(eta, model="mt", preset="paper")


def test_heave_stability_sign_is_the_flow_slope():
    """(M7): Z_w has the sign of −(1 + ν_η) (D > 0), hover stable, the VRS core unstable."""
    h = vm.heave_stability(np.array([0.0, -1.0]), 0.0)
    assert h["z_w_per_s"][0] < 0 and h["one_plus_nu_eta"][0] > 0
    assert np.all(np.sign(h["z_w_per_s"]) == -np.sign(h["one_plus_nu_eta"]))
    assert np.all(h["d"] > 0)


# --- presets, boundaries, ground tables -------------------------------------------------------


def test_presets_are_host_sims():
    d = vm.rotor("dauphin")
    assert (d["blades"], d["mass_kg"]) == (4, 3500.0)
    assert math.isclose(d["radius_m"], 5.6, rel_tol=1e-7)
    c = vm.preset("calibrated")
    text = (REPO / "host-sim/presets/calibrated.toml").read_text()
    core = float(re.search(r"^core_radius = (\S+)", text, re.M).group(1))
    assert np.float32(c["core_radius"]) == np.float32(core)


def test_boundary_closes_where_the_tables_say(host_sim):
    """The calibrated Dauphin: Warning ⊆ Caution, both closed before V_x/V_h = 1, Johnson's
    region closing at 0.95 (FIGURES.md has the same tables' figures)."""
    b = vm.boundary()
    w, c, j = b["warning"], b["caution"], b["johnson_2005"]
    assert w["closes"] and c["closes"] and w["mu_bar_max"] < c["mu_bar_max"] < 1.0
    # At the Warning table's nodes short of its closing point, inside the Caution interval
    # (interpolated linearly between the Caution table's nodes, as the monitor does).
    mu = w["mu_bar"][:-1]
    assert np.all(w["eta_entry"][:-1] <= np.interp(mu, c["mu_bar"], c["eta_entry"]) + 1e-6)
    assert np.all(w["eta_exit"][:-1] >= np.interp(mu, c["mu_bar"], c["eta_exit"]) - 1e-6)
    assert math.isclose(j["mu_bar_max"], 0.95, rel_tol=1e-7) and j["eta_entry"][0] == pytest.approx(-0.45, abs=1.3e-4)
    figures = (REPO / "host-sim/figures/FIGURES.md").read_text()
    row = re.search(r"\| Warning \(N = 2\) \| (\S+) \| (\S+) \| (\S+) \|", figures)
    assert f"{w['mu_bar_max']:.3f}" == row.group(3)


def test_emitted_tables_are_the_firmwares():
    """The ground tables emitted from Python hold the words of the C firmware's file
    (ffi/tests/dauphin_tables.c, written by host-sim boundary --emit c)."""
    t = vm.GroundTables("dauphin", "calibrated")
    c_file = (REPO / "ffi/tests/dauphin_tables.c").read_text()
    words = [int(w, 16) for w in re.findall(r"0x([0-9a-f]{8})u", c_file)]
    assert list(t.words) == words
    assert t.crc32 == words[-1]
    text = t.emit("c")
    body = lambda s: s[s.index("#include") :]
    assert body(text) == body(c_file)
    assert "host-sim boundary --rotor dauphin --preset calibrated --emit c" in text
    assert len(t.ct_nodes) == vm.CT_NODES


# --- the monitor --------------------------------------------------------------------------------


def descent(host_sim, tmp_path, *extra):
    p = tmp_path / "descent.csv"
    code, _, err = run(host_sim, "profile", *extra, "-o", str(p), "constant-vx", "--vx-over-vh", "0.23")
    assert code == 0, err
    return p


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def floats(column):
    """A CSV column of singles as their bits (no value is NaN; one NaN, a CSV has no payload)."""
    a = np.array([float(v) for v in column], dtype=np.float64).astype(np.float32)
    return f32_bits(np.where(np.isnan(a), np.float32("nan"), a))


def test_replay_is_host_sims_bit_for_bit(host_sim, tmp_path):
    """Every output of host-sim replay (the monitor's schema, column by column), over the canned
    descent (`host-sim profile constant-vx --vx-over-vh 0.23`: 5 s hold, then the descent-rate
    ramp)."""
    p = descent(host_sim, tmp_path)
    out = tmp_path / "out.csv"
    code, _, err = run(host_sim, "replay", str(p), "-o", str(out))
    assert code == 0, err
    inp = read_columns(p)
    kw = {k: np.array(inp[k], dtype=np.float32) for k in inp if k not in ("time_s", "vx_m_s", "vz_m_s")}
    r = vm.replay(np.array(inp["time_s"], dtype=np.float64), np.array(inp["vx_m_s"]), np.array(inp["vz_m_s"]), **kw)
    want = read_columns(out)
    assert len(r["index"]) == len(want["line"]) > 100 and r["rejected"] == [] and r["unusable"] == []
    for f in vm.OUTPUT_FIELDS:
        name = f["name"]
        if f["kind"] == "real":
            assert np.array_equal(f32_bits(r[name]), floats(want[name])), name
        else:
            assert [int(x) for x in r[name]] == [int(x) for x in want[name]], name
    assert {"warning", "caution"} <= set(vm.level_names(r["level"]))


def test_bad_rows_are_listed_and_every_sample_processed(host_sim, tmp_path):
    """A NaN and an implausible density go to the monitor as firmware would receive them:
    processed, flagged, listed as unusable with their index and a reason naming the field and its
    range; a time going back is rejected (not processed); every output as host-sim replays the
    same rows from a file."""
    t = np.arange(0.0, 20.0, 0.05)
    vz = -0.4 * t
    vx = np.full_like(t, 2.0)
    rho = np.full_like(t, 1.225)
    vz[10] = np.nan
    rho[20] = 3.0
    t[30] = t[29] - 0.01
    r = vm.replay(t, vx, vz, density_kg_m3=rho)
    unusable = {e["index"]: e for e in r["unusable"]}
    assert sorted(unusable) == [10, 20]
    assert "vz_m_s = NaN is not finite" in unusable[10]["reason"] and unusable[10]["flags"] == ["vz_not_finite"]
    assert "density_kg_m3 = 3 kg/m3 is outside 0.3 to 1.5" in unusable[20]["reason"]
    assert [e["index"] for e in r["rejected"]] == [30] and r["rejected"][0]["kind"] == "time"
    assert "time_s" in r["rejected"][0]["reason"]
    assert len(r["index"]) == len(t) - 1 and 30 not in r["index"] and 10 in r["index"]
    flags = vm.InputFlags(int(r["input_flags"][list(r["index"]).index(20)]))
    assert vm.InputFlags.DENSITY_OUT_OF_RANGE in flags and vm.InputFlags.DENSITY_NOT_FINITE not in flags
    f = tmp_path / "bad.csv"
    with open(f, "w") as out:
        out.write("time_s,vx_m_s,vz_m_s,density_kg_m3\n")
        for i in range(len(t)):
            row = [float(t[i])] + [float(np.float32(a[i])) for a in (vx, vz, rho)]
            out.write(",".join(repr(v) for v in row) + "\n")
    o = tmp_path / "bad_out.csv"
    code, _, err = run(host_sim, "replay", str(f), "-o", str(o))
    assert code == 3, err
    want = read_columns(o)
    assert [int(x) - 2 for x in want["line"]] == list(r["index"])
    assert np.array_equal(f32_bits(r["nu_warning"]), floats(want["nu_warning"]))
    assert [int(x) for x in want["input_flags"]] == [int(x) for x in r["input_flags"]]


def test_one_sample_at_a_time_is_the_replay():
    t = np.arange(0.0, 30.0, 0.05)
    vz = np.minimum(0.0, -0.3 * (t - 2.0)).astype(np.float32)
    r = vm.replay(t, np.zeros_like(t), vz)
    m = vm.Monitor()
    prev = None
    levels, margins = [], []
    for ti, v in zip(t, vz):
        o = m.update(0.0 if prev is None else np.float32(ti - prev), 0.0, float(v))
        prev = ti
        levels.append(o["level"])
        margins.append(o["descent_margin_warning_m_s"])
    assert levels == list(r["level"])
    assert np.array_equal(f32_bits(margins), f32_bits(r["descent_margin_warning_m_s"]))
    assert m.level == levels[-1]


# --- errors ---------------------------------------------------------------------------------------


def test_errors_name_the_field_and_its_range(tmp_path):
    with pytest.raises(vm.VrsError, match="dauphin, castles-gray"):
        vm.rotor("no-such-rotor.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text((REPO / "host-sim/presets/calibrated.toml").read_text().replace("core_radius = ", "core_radius = 7.0 #"))
    with pytest.raises(vm.VrsError, match=r"core_radius.*\[0\.05, 1\]"):
        vm.preset(str(bad))
    with pytest.raises(vm.VrsError, match="vz_m_s has 2 values, time_s has 3"):
        vm.replay([0.0, 0.1, 0.2], [0.0, 0.0, 0.0], [0.0, 0.0])
    with pytest.raises(vm.VrsError, match="unknown model `nope`"):
        vm.inflow(-1.0, model="nope")
    with pytest.raises(vm.VrsError, match="thrust_n and mass_kg"):
        vm.Monitor().update(0.02, 0.0, -1.0, thrust_n=30000.0, mass_kg=3000.0)
    with pytest.raises(vm.VrsError, match="velocity_filter_s = 9 is outside the accepted range \\[0, 5\\]"):
        vm.Monitor(velocity_filter_s=9.0)
    with pytest.raises(vm.VrsError, match="language"):
        vm.GroundTables().emit("fortran")
    with pytest.raises(vm.VrsError, match="name"):
        vm.GroundTables().emit("c", "not an identifier")
    with pytest.raises(ValueError):  # VrsError is a ValueError
        vm.rotor("")


@pytest.mark.parametrize("ct", [float("nan"), -1.0, float("inf"), -0.006, 0.0, 0.06])
def test_a_bad_ct_is_refused_by_name(ct):
    """A C_T outside the model's range (NaN, infinite, zero or negative included) raises,
    naming it and the accepted range, in every ground function that takes one."""
    lo, hi = vm.CT_RANGE
    assert (np.float32(lo), np.float32(hi)) == (np.float32(1e-4), np.float32(0.05))
    msg = re.escape("[0.0001, 0.05]")
    with pytest.raises(vm.VrsError, match=r"ct = .* is outside the accepted range " + msg):
        vm.boundary("dauphin", ct=ct)
    with pytest.raises(vm.VrsError, match=r"ct = .*" + msg):
        vm.inflow(-1.0, 0.0, ct)
    with pytest.raises(vm.VrsError, match=r"ct = .*" + msg):
        vm.heave_stability(-1.0, 0.0, ct)
    with pytest.raises(vm.VrsError, match=r"ct = .*element 1"):
        vm.inflow(-1.0, 0.0, [0.006, ct])


def test_level_names_refuse_a_bad_code():
    assert list(vm.level_names([0, 1, 2, 3])) == ["clear", "caution", "warning", "invalid"]
    with pytest.raises(vm.VrsError, match="level code 5 is not one of 0"):
        vm.level_names([5])
    with pytest.raises(vm.VrsError, match="level code -1"):
        vm.level_names(np.array([0, -1]))


def test_array_messages_speak_of_elements_not_of_files():
    """Python's errors name the element and the field, never a file's line or a CLI flag."""
    t = np.array([0.0, 0.1, 0.05, np.nan, 0.2])
    r = vm.replay(t, np.zeros(5), np.zeros(5))
    for e in r["rejected"] + r["unusable"]:
        assert "line" not in e["reason"] and "--" not in e["reason"] and "header" not in e["reason"], e
    assert sorted(e["index"] for e in r["rejected"]) == [2, 3]
    for bad in (lambda: vm.Monitor(envelope={"mass": (1, 2)}), lambda: vm.GroundTables(envelope={"mass_kg": (5000, 2000)})):
        with pytest.raises(vm.VrsError) as e:
            bad()
        assert "--" not in str(e.value), str(e.value)
