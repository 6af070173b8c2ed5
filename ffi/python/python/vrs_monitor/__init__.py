"""vrs-monitor from Python: the vortex-ring-state (VRS) monitor of a helicopter rotor.

The ring vortex model (RVM) of Chen & Prasad, its heave-stability boundary and the onboard
monitor, computed by the same no_std Rust crate the firmware links (single precision, the
firmware's arithmetic), with the ground library's rules for presets, rotor files, tables and
replays (the library host-sim and the FMU use). Conventions and equations: MODEL.md in the
repository (η = V_z / V_h positive in climb, μ̄ = V_x / V_h, ν = V_i / V_h; SI units everywhere
else, named in the keys: ``_m_s``, ``_kg``, ``_per_s``). The monitor's outputs are its one
schema (:data:`OUTPUT_FIELDS`: the names of the C header's fields flattened, the FMU's variables
and host-sim replay's columns), its flags :class:`InputFlags` and :class:`Status`.

- :func:`inflow` and :func:`heave_stability`: ν, ν_η, ν_μ and (M7) at arrays of (η, μ̄, C_T)
  for any model (``"rvm"``, ``"rvm-paper"``, ``"rvm:FILE.toml"``, ``"mt"``, ``"augmented"``,
  ``"johnson2005"``, ``"leishman"``, ``"young"``, ``"johnson1980"``).
- :class:`GroundTables` and :func:`boundary`: the Warning (N = 2) and Caution (N = 3)
  boundaries of a rotor and preset across C_T, as the firmware's ground tables hold them, and
  the files ``host-sim boundary --emit`` writes.
- :func:`replay` and :class:`Monitor`: the monitor over a recorded descent (the replay's rules:
  every sample to the monitor, the unusable ones listed; rows whose time does not follow
  rejected), or one sample at a time; with an operating envelope or the firmware's own tables.
- :func:`rotor` and :func:`preset`: rotor and model presets, built in or from TOML files; a
  rotor also from a JSBSim FGRotor or aircraft file (:func:`jsbsim_aircraft`).
- :func:`rotor_airspeed`: the firmware's frame conversion (NED velocity, wind, attitude
  quaternion to the rotor's V_x, V_z).
- :mod:`vrs_monitor.jsbsim`: the monitor in JSBSim's loop (the AH-1S), with a VRS envelope
  protection (needs ``pip install jsbsim``).

Bad input raises :class:`VrsError` (a ``ValueError``) naming the field and its accepted range.
"""

from __future__ import annotations

import enum

import numpy as np

from . import _native
from ._native import (
    BOUNDARY_NODES,
    CT_NODES,
    CT_RANGE,
    INPUT_FIELDS,
    LEVELS,
    OUTPUT_FIELDS,
    THRUST_MEASURED,
    THRUST_WEIGHT,
    GroundTables,
    Monitor,
    VrsError,
    jsbsim_aircraft,
    rotor_airspeed,
)

#: The monitor's input flags (the crate's ``InputFlags``, the C header's ``VRS_INPUT_`` bits):
#: ``InputFlags(r["input_flags"])`` names the flags of an output.
InputFlags = enum.IntFlag("InputFlags", dict(_native.INPUT_FLAGS))
#: The model status flags of each threshold's criteria (``Status``, ``VRS_STATUS_``).
Status = enum.IntFlag("Status", dict(_native.STATUS_FLAGS))

__all__ = [
    "BOUNDARY_NODES",
    "CT_NODES",
    "CT_RANGE",
    "INPUT_FIELDS",
    "LEVELS",
    "OUTPUT_FIELDS",
    "THRUST_MEASURED",
    "THRUST_WEIGHT",
    "GroundTables",
    "InputFlags",
    "Monitor",
    "Status",
    "VrsError",
    "boundary",
    "heave_stability",
    "inflow",
    "level_names",
    "preset",
    "replay",
    "jsbsim_aircraft",
    "rotor",
    "rotor_airspeed",
]


def _points(eta, mu_bar, ct):
    """(η, μ̄, C_T) broadcast together, as contiguous float32 arrays, and the common shape."""
    try:
        e, m, c = np.broadcast_arrays(
            np.asarray(eta, dtype=np.float32),
            np.asarray(mu_bar, dtype=np.float32),
            np.asarray(ct, dtype=np.float32),
        )
    except ValueError as exc:
        raise VrsError(f"eta, mu_bar and ct do not broadcast together: {exc}") from None
    shape = e.shape
    flat = [np.ascontiguousarray(a.ravel()) for a in (e, m, c)]
    return flat, shape


def _model(model, preset):
    """The model name for `model` with `preset`'s constants (the RVM only)."""
    if preset is None:
        return str(model)
    if model != "rvm":
        raise VrsError(f"preset = {preset!r} applies to the RVM only (model = 'rvm'), not to model = {model!r}")
    return {"paper": "rvm-paper", "calibrated": "rvm-calibrated"}.get(str(preset), f"rvm:{preset}")


def _reshape(result, shape):
    return {k: v.reshape(shape) for k, v in result.items()}


def inflow(eta, mu_bar=0.0, ct=0.006, *, model="rvm", preset=None, rings=2, blades=4):
    """Mean induced velocity of `model` at each (η, μ̄, C_T), broadcast together.

    Returns a dict of arrays of the broadcast shape: ``nu`` (ν = V_i / V_h, (M3) for the
    RVM), ``nu0`` (the (P13) baseline), ``eta_plus_nu``, ``nu_eta`` (∂ν/∂η), ``nu_mu``
    (∂ν/∂μ̄) and ``status`` (the crate's ``Status`` bits: clamped inputs, tracking, ...). The
    root is the one continuous with hover. `rings` is the RVM's ring count N (0–4), `blades`
    the rotor's (2–12); `preset` (``"paper"``, ``"calibrated"`` or a preset TOML file) gives
    the RVM's constants (default: calibrated). η and μ̄ out of the model's range are clamped and
    flagged; a C_T outside :data:`CT_RANGE` (NaN, infinite, zero or negative included) raises
    :class:`VrsError`.
    """
    (e, m, c), shape = _points(eta, mu_bar, ct)
    return _reshape(_native.inflow(e, m, c, _model(model, preset), int(rings), int(blades)), shape)


def heave_stability(eta, mu_bar=0.0, ct=None, *, rotor="dauphin", density_kg_m3=None, model="rvm", preset=None, rings=2):
    """Quasi-steady heave stability (M7) of `rotor` at each (η, μ̄, C_T), broadcast together.

    The thrust is C_T ρ A (Ω R)² at the rotor's speed and `density_kg_m3` (default the
    rotor preset's), the mass its weight at 1 g; `ct` defaults to the rotor preset's nominal
    C_T; `model` and `preset` as for :func:`inflow`. Returns ``nu``, ``one_plus_nu_eta`` (negative: heave unstable), ``d`` (D of (M7)),
    ``dthrust_dvz_n_per_m_s``, ``z_w_per_s`` (positive: unstable) and ``status``.
    """
    if ct is None:
        ct = rotor_info(rotor)["ct"]
    (e, m, c), shape = _points(eta, mu_bar, ct)
    density = None if density_kg_m3 is None else float(density_kg_m3)
    return _reshape(_native.heave_stability_at(e, m, c, rotor, density, _model(model, preset), int(rings)), shape)


def rotor(spec="dauphin"):
    """A rotor preset: ``"dauphin"``, ``"castles-gray"``, a rotor TOML file (host-sim's
    format) or a JSBSim FGRotor or aircraft file (``.xml``, mapped as docs/jsbsim.md states). A
    dict: radius_m, blades, solidity, lift_slope_per_rad, twist_rad,
    rotor_speed_rad_s, mass_kg and density_kg_m3 (the nominal condition), ct and v_h_m_s."""
    return _native.rotor(str(spec))


rotor_info = rotor


def preset(spec="calibrated"):
    """A model preset: ``"paper"``, ``"calibrated"`` or a preset TOML file (as
    ``host-sim calibrate`` writes). A dict of the RVM constants by their MODEL.md names."""
    return _native.preset(str(spec))


def boundary(rotor="dauphin", preset="calibrated", ct=None):
    """The Warning (N = 2) and Caution (N = 3) regions of `rotor` with `preset`'s constants at
    thrust coefficient `ct` (default the rotor's nominal), as the monitor uses them: its ground
    tables interpolated at `ct` (:class:`GroundTables`). Each region is a dict of its
    ``BOUNDARY_NODES`` nodes (``mu_bar``, ``eta_entry``, ``eta_exit``: NaN for an empty
    region), ``mu_bar_max``, ``closes`` and ``empty``; ``johnson_2005`` is Johnson 2005's
    zero-damping region, the monitor's second criterion. A C_T outside :data:`CT_RANGE` raises
    :class:`VrsError`; one inside it but outside the tables' span gives the nearer end's regions
    with ``outside_tables`` true."""
    if ct is None:
        ct = rotor_info(rotor)["ct"]
    return GroundTables(rotor, preset).at(float(ct))


def replay(
    time_s,
    vx_m_s,
    vz_m_s,
    *,
    thrust_n=None,
    mass_kg=None,
    load_factor=None,
    density_kg_m3=None,
    rotor_speed_rad_s=None,
    rotor="dauphin",
    model="rvm-calibrated",
    preset=None,
    velocity_filter_s=None,
    envelope=None,
    tables=None,
):
    """The monitor over a recorded descent, by the replay's rules (those of ``host-sim replay``).

    One sample per element of the equal-length 1-D arrays: `time_s` (s), `vx_m_s` and `vz_m_s`
    (in-plane and axial airspeed, V_z positive up), and optionally the measured thrust
    (`thrust_n`) or the weight (`mass_kg`, `load_factor`), `density_kg_m3` and
    `rotor_speed_rad_s`; a column left out takes the rotor preset's value. Every sample goes to
    the monitor as firmware would receive it: an out-of-range, NaN or infinite value (a measured
    thrust of 0 included) is flagged by the monitor, its outputs are in the arrays, and it is
    listed in ``unusable`` (dicts of ``index``, ``flags`` and ``reason``, which names the field
    and its accepted range). A sample whose time is not finite, or does not follow the previous
    one by 0 to 10 s, is not processed but listed in ``rejected`` (``index``, ``kind``,
    ``reason``); a jump of the clock confirmed by the next sample starts a fresh monitor
    (``clock_jumps``). `model` is the monitor's (a comparison model's verdict is its own region at
    the nominal C_T), `preset` the RVM's constants (with ``model="rvm"``); `envelope` a dict of
    (lowest, highest) pairs ``mass_kg``, ``density_kg_m3``, ``load_factor``,
    ``rotor_speed_fraction`` (the tables are computed for it); `tables` the firmware's own
    tables (a :class:`GroundTables`, or the path of a file ``host-sim boundary --emit`` wrote),
    so the replay is that firmware's bit for bit.

    Returns a dict of arrays, one element per processed sample: ``index`` (its element in the
    inputs), ``time_s``, and every output of the monitor's schema (:data:`OUTPUT_FIELDS`: ``level``
    and ``raw_level`` as codes, :data:`LEVELS`; ``input_flags`` and ``status_*`` as bits,
    :class:`InputFlags`, :class:`Status`; a missing value NaN); and ``rejected``, ``unusable``,
    ``clock_jumps``, ``monitor_cannot_warn``. The values are bit for bit those of
    ``host-sim replay`` on the same rows.
    """
    time = np.ascontiguousarray(np.asarray(time_s, dtype=np.float64).ravel())

    def f32(name, a):
        if a is None:
            return None
        a = np.asarray(a, dtype=np.float32)
        if a.ndim != 1:
            raise VrsError(f"{name}: a 1-D array is needed, not of shape {a.shape}")
        return np.ascontiguousarray(a)

    return _native.replay(
        time,
        f32("vx_m_s", vx_m_s),
        f32("vz_m_s", vz_m_s),
        f32("thrust_n", thrust_n),
        f32("mass_kg", mass_kg),
        f32("load_factor", load_factor),
        f32("density_kg_m3", density_kg_m3),
        f32("rotor_speed_rad_s", rotor_speed_rad_s),
        str(rotor),
        _model(model, preset),
        None if velocity_filter_s is None else float(velocity_filter_s),
        envelope,
        tables,
    )


def level_names(codes):
    """Level codes (``level``, ``raw_level``) as their names: clear, caution, warning, invalid.
    A code outside 0–3 raises :class:`VrsError`."""
    c = np.asarray(codes)
    if c.size and (not np.issubdtype(c.dtype, np.integer) or c.min() < 0 or c.max() >= len(LEVELS)):
        bad = c.ravel()[~np.isin(c.ravel(), np.arange(len(LEVELS)))][:1]
        raise VrsError(f"level code {(bad[0] if bad.size else c.ravel()[0]).item()!r} is not one of 0 (clear), 1 (caution), 2 (warning), 3 (invalid)")
    return np.asarray(LEVELS)[c.astype(np.intp)]
