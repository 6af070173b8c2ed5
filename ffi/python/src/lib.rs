//! `vrs_monitor._native`: the Python bindings of vrs-monitor (PyO3). Every number comes from
//! the no_std crate (f32, the firmware's arithmetic) and every ground rule — presets and rotor
//! files, the boundary tables and their files, the replay's rules over samples — from the
//! ground library `vrs-ground`, which host-sim's CLI and the FMU call too: a result here is the
//! one firmware and host-sim give for the same inputs. The outputs are the monitor's one schema
//! (`vrs_monitor::schema`), by its names. The Python layer (`python/vrs_monitor/__init__.py`)
//! broadcasts and converts arrays, then calls these functions with contiguous 1-D arrays of
//! equal length.
//!
//! Errors: a bad rotor, preset, model or value raises `vrs_monitor.VrsError` (a `ValueError`)
//! whose message names the field and its accepted range.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use vrs_ground::presets::{self, RotorPreset};
use vrs_ground::replay::{Replay, Sample, Sink, Unusable};
use vrs_ground::rows::BadRow;
use vrs_ground::tables::{Language, ReadTables, Request, Span};
use vrs_monitor::inflow::models::ConfiguredModel;
use vrs_monitor::inflow::{FlightPoint, InflowModel, RootChoice};
use vrs_monitor::schema::{Kind, Value, OUTPUTS};
use vrs_monitor::stability::boundary::RegionTable;
use vrs_monitor::stability::heave_stability;
use vrs_monitor::support::limits::{CT_MAX, CT_MIN};
use vrs_monitor::{AlertLevel, BoundaryTables, InputFlags, Inputs, OperatingRange, Outputs, Status, Thrust, G};

create_exception!(
    _native,
    VrsError,
    pyo3::exceptions::PyValueError,
    "A rotor, preset, model or value vrs-monitor refuses; the message names the field and its accepted range."
);

fn err(e: impl std::fmt::Display) -> PyErr {
    VrsError::new_err(e.to_string())
}

/// The slice of a 1-D array (the Python layer makes it contiguous).
fn slice<'a, T: numpy::Element>(a: &'a PyReadonlyArray1<'_, T>, name: &str) -> PyResult<&'a [T]> {
    a.as_slice().map_err(|_| err(format!("{name}: not a contiguous 1-D array")))
}

/// Arrays of one length, or an error naming the first that differs.
fn same_length(arrays: &[(&str, usize)]) -> PyResult<usize> {
    let n = arrays.first().map_or(0, |a| a.1);
    match arrays.iter().find(|a| a.1 != n) {
        Some((name, len)) => {
            Err(err(format!("{name} has {len} values, {} has {n}: the arrays must be of one length", arrays[0].0)))
        }
        None => Ok(n),
    }
}

fn array<'py, T: numpy::Element>(py: Python<'py>, v: Vec<T>) -> Bound<'py, PyArray1<T>> {
    v.into_pyarray(py)
}

/// C_T checked: finite and inside the model's range (the tables' and the models' domain).
fn check_ct(ct: f32, at: Option<usize>) -> PyResult<f32> {
    if ct.is_finite() && (CT_MIN..=CT_MAX).contains(&ct) {
        return Ok(ct);
    }
    let where_ = at.map_or(String::new(), |i| format!(" (element {i})"));
    Err(err(format!("ct = {ct}{where_} is outside the accepted range [{CT_MIN}, {CT_MAX}]")))
}

/// The model a name gives (`mt`, `augmented`, `rvm`, `rvm-paper`, `rvm-calibrated`,
/// `rvm:FILE.toml`, `johnson2005`, `leishman`, `young`, `johnson1980`).
fn configured(model: &str, rings: u8, blades: u8) -> PyResult<ConfiguredModel> {
    vrs_ground::model_spec::ModelSpec::parse(model).and_then(|m| m.build(rings, blades)).map_err(err)
}

/// ν and its derivatives at each (η, μ̄, C_T), the root continuous with hover. η and μ̄ out of
/// the model's range are clamped and flagged; C_T outside it is refused.
#[pyfunction]
#[pyo3(signature = (eta, mu_bar, ct, model, rings, blades))]
fn inflow<'py>(
    py: Python<'py>,
    eta: PyReadonlyArray1<'py, f32>,
    mu_bar: PyReadonlyArray1<'py, f32>,
    ct: PyReadonlyArray1<'py, f32>,
    model: &str,
    rings: u8,
    blades: u8,
) -> PyResult<Bound<'py, PyDict>> {
    let m = configured(model, rings, blades)?;
    let (e, u, c) = (slice(&eta, "eta")?, slice(&mu_bar, "mu_bar")?, slice(&ct, "ct")?);
    let n = same_length(&[("eta", e.len()), ("mu_bar", u.len()), ("ct", c.len())])?;
    for (i, &v) in c.iter().enumerate() {
        check_ct(v, (n > 1).then_some(i))?;
    }
    let mut cols: [Vec<f32>; 5] = Default::default();
    let mut status = Vec::with_capacity(n);
    for i in 0..n {
        let s = m.solve(FlightPoint { eta: e[i], mu_bar: u[i], ct: c[i] }, RootChoice::HoverSide);
        for (col, v) in cols.iter_mut().zip([s.nu, s.nu0, s.eta_plus_nu, s.nu_eta, s.nu_mu]) {
            col.push(v);
        }
        status.push(s.status.bits());
    }
    let d = PyDict::new(py);
    for (name, col) in ["nu", "nu0", "eta_plus_nu", "nu_eta", "nu_mu"].iter().zip(cols) {
        d.set_item(name, array(py, col))?;
    }
    d.set_item("status", array(py, status))?;
    Ok(d)
}

/// (M7) at each (η, μ̄, C_T) on `rotor` at air density `density_kg_m3` (the thrust from C_T,
/// the mass its weight at 1 g).
#[pyfunction]
#[pyo3(signature = (eta, mu_bar, ct, rotor, density_kg_m3, model, rings))]
#[allow(clippy::too_many_arguments)]
fn heave_stability_at<'py>(
    py: Python<'py>,
    eta: PyReadonlyArray1<'py, f32>,
    mu_bar: PyReadonlyArray1<'py, f32>,
    ct: PyReadonlyArray1<'py, f32>,
    rotor: &str,
    density_kg_m3: Option<f32>,
    model: &str,
    rings: u8,
) -> PyResult<Bound<'py, PyDict>> {
    let r = presets::rotor(rotor).map_err(err)?;
    let rho = density_kg_m3.unwrap_or(r.density_kg_m3);
    if !(0.3..=1.5).contains(&rho) {
        return Err(err(format!("density_kg_m3 = {rho} is outside the accepted range [0.3, 1.5]")));
    }
    let m = configured(model, rings, r.rotor.blades)?;
    let (e, u, c) = (slice(&eta, "eta")?, slice(&mu_bar, "mu_bar")?, slice(&ct, "ct")?);
    let n = same_length(&[("eta", e.len()), ("mu_bar", u.len()), ("ct", c.len())])?;
    for (i, &v) in c.iter().enumerate() {
        check_ct(v, (n > 1).then_some(i))?;
    }
    let disk = r.rotor.disk();
    let tip = disk.tip_speed_m_s(r.rotor.rotor_speed_rad_s);
    let mut cols: [Vec<f32>; 5] = Default::default();
    let mut status = Vec::with_capacity(n);
    for i in 0..n {
        let s = m.solve(FlightPoint { eta: e[i], mu_bar: u[i], ct: c[i] }, RootChoice::HoverSide);
        let mass = c[i] * rho * disk.area_m2 * tip * tip / G;
        let h = heave_stability(rho, disk.area_m2, tip, disk.sigma_a, c[i], mass, &s);
        for (col, v) in cols.iter_mut().zip([s.nu, h.one_plus_nu_eta, h.d, h.dthrust_dvz_n_per_m_s, h.z_w_per_s]) {
            col.push(v);
        }
        status.push(s.status.bits());
    }
    let d = PyDict::new(py);
    for (name, col) in ["nu", "one_plus_nu_eta", "d", "dthrust_dvz_n_per_m_s", "z_w_per_s"].iter().zip(cols) {
        d.set_item(name, array(py, col))?;
    }
    d.set_item("status", array(py, status))?;
    Ok(d)
}

/// A region table as a dict: its nodes' μ̄, η_entry and η_exit, its μ̄ range, whether it closes
/// there and whether it is empty.
fn region<'py>(py: Python<'py>, t: &RegionTable) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let n = vrs_monitor::BOUNDARY_NODES;
    let nodes = t.nodes();
    let (mu, (entry, exit)): (Vec<f32>, (Vec<f32>, Vec<f32>)) =
        (0..n).map(|i| (if t.empty { f32::NAN } else { t.node_mu_bar(i) }, nodes[i])).unzip();
    let nan = |v: Vec<f32>| if t.empty { vec![f32::NAN; n] } else { v };
    d.set_item("mu_bar", array(py, mu))?;
    d.set_item("eta_entry", array(py, nan(entry)))?;
    d.set_item("eta_exit", array(py, nan(exit)))?;
    d.set_item("mu_bar_max", t.mu_bar_max)?;
    d.set_item("closes", t.closes)?;
    d.set_item("empty", t.empty)?;
    Ok(d)
}

/// A rotor preset (`dauphin`, `castles-gray`, a rotor TOML file, or a JSBSim FGRotor or
/// aircraft file) as a dict.
#[pyfunction]
fn rotor<'py>(py: Python<'py>, spec: &str) -> PyResult<Bound<'py, PyDict>> {
    let r = presets::rotor(spec).map_err(err)?;
    rotor_dict(py, &r)
}

fn rotor_dict<'py>(py: Python<'py>, r: &RotorPreset) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", &r.name)?;
    d.set_item("radius_m", r.rotor.radius_m)?;
    d.set_item("blades", r.rotor.blades)?;
    d.set_item("solidity", r.rotor.solidity)?;
    d.set_item("lift_slope_per_rad", r.rotor.lift_slope_per_rad)?;
    d.set_item("twist_rad", r.rotor.twist_rad)?;
    d.set_item("rotor_speed_rad_s", r.rotor.rotor_speed_rad_s)?;
    d.set_item("mass_kg", r.mass_kg)?;
    d.set_item("density_kg_m3", r.density_kg_m3)?;
    d.set_item("ct", r.ct())?;
    d.set_item("v_h_m_s", r.v_h_m_s())?;
    Ok(d)
}

/// The rotor's in-plane and axial airspeed `(vx_m_s, vz_m_s)` from the earth-frame velocity
/// and wind (NED, m/s) and the body-to-NED attitude quaternion `[w, x, y, z]`: the firmware's
/// own frame conversion (`vrs_monitor::frames::rotor_airspeed`, f32; the rotor axis is the
/// body z axis).
#[pyfunction]
fn rotor_airspeed(velocity_ned_m_s: [f32; 3], wind_ned_m_s: [f32; 3], q_body_to_ned: [f32; 4]) -> (f32, f32) {
    let a = vrs_monitor::frames::rotor_airspeed(velocity_ned_m_s, wind_ned_m_s, q_body_to_ned);
    (a.vx_m_s, a.vz_m_s)
}

/// A JSBSim aircraft file (`<fdm_config>`) as the monitor reads it: name, mass_kg (empty
/// weight, point masses, tank contents), rotor (the main rotor's mapping, a dict as `rotor`
/// gives), rotor_file, hub_m and cg_m (the hub's and the empty CG's locations, structural
/// frame: x aft, y right, z up, m).
#[pyfunction]
fn jsbsim_aircraft<'py>(py: Python<'py>, path: &str) -> PyResult<Bound<'py, PyDict>> {
    let a = vrs_ground::jsbsim::read_aircraft(std::path::Path::new(path)).map_err(err)?;
    let r = presets::jsbsim_rotor(&a.path, None, None).map_err(err)?;
    let d = PyDict::new(py);
    d.set_item("name", &a.name)?;
    d.set_item("mass_kg", a.mass_kg)?;
    d.set_item("rotor", rotor_dict(py, &r)?)?;
    d.set_item("rotor_file", a.main_rotor.path.display().to_string())?;
    d.set_item("hub_m", a.hub_m.to_vec())?;
    d.set_item("cg_m", a.cg_m.to_vec())?;
    Ok(d)
}

/// A model preset (`paper`, `calibrated` or a preset TOML file) as a dict of its constants.
#[pyfunction]
fn preset<'py>(py: Python<'py>, spec: &str) -> PyResult<Bound<'py, PyDict>> {
    let p = presets::model(spec).map_err(err)?;
    let c = p.constants;
    let d = PyDict::new(py);
    d.set_item("name", &p.name)?;
    for (k, v) in [
        ("k_gamma", c.k_gamma),
        ("nu_peak", c.nu_peak),
        ("eta_peak", c.eta_peak),
        ("core_radius", c.core_radius),
        ("spacing_factor", c.spacing_factor),
        ("axial_strength", c.axial_strength),
        ("in_plane_age_offset", c.in_plane_age_offset),
        ("in_plane_transport", c.in_plane_transport),
    ] {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// An envelope from a dict `{mass_kg: (lo, hi), density_kg_m3: ..., load_factor: ...,
/// rotor_speed_fraction: ...}` (keys left out: the rotor's default).
fn envelope_of(rotor: &RotorPreset, e: &Bound<'_, PyDict>) -> PyResult<OperatingRange> {
    const KEYS: [&str; 4] = ["mass_kg", "density_kg_m3", "load_factor", "rotor_speed_fraction"];
    for k in e.keys() {
        let k: String = k.extract()?;
        if !KEYS.contains(&k.as_str()) {
            return Err(err(format!("envelope: unknown key `{k}` (accepted: {})", KEYS.join(", "))));
        }
    }
    let pair = |k: &str| -> PyResult<Option<(f32, f32)>> {
        match e.get_item(k)? {
            None => Ok(None),
            Some(v) => {
                let (lo, hi): (f32, f32) =
                    v.extract().map_err(|_| err(format!("envelope[{k:?}]: a pair (lowest, highest) is needed")))?;
                if lo.partial_cmp(&hi).is_none_or(|o| o.is_gt()) {
                    return Err(err(format!("envelope[{k:?}] = ({lo}, {hi}): the lowest must not exceed the highest")));
                }
                Ok(Some((lo, hi)))
            }
        }
    };
    Ok(vrs_ground::tables::envelope(
        rotor,
        pair("mass_kg")?,
        pair("density_kg_m3")?,
        pair("load_factor")?,
        pair("rotor_speed_fraction")?,
    ))
}

/// The ground tables of a rotor and preset across the C_T range of an envelope (the rotor's by
/// default, or `envelope`, or `ct_range`), as the firmware compiles them in; or read from a
/// file `host-sim boundary --emit` wrote ([`GroundTables::read`]).
#[pyclass(module = "vrs_monitor", frozen)]
struct GroundTables {
    tables: BoundaryTables,
    /// What they were computed for (None: read from a file).
    request: Option<Request>,
    /// As read from a file.
    read: Option<ReadTables>,
}

#[pymethods]
impl GroundTables {
    #[new]
    #[pyo3(signature = (rotor="dauphin", preset="calibrated", ct_range=None, envelope=None))]
    fn new(
        rotor: &str,
        preset: &str,
        ct_range: Option<(f32, f32)>,
        envelope: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let r = presets::rotor(rotor).map_err(err)?;
        let span = match (ct_range, envelope) {
            (Some(_), Some(_)) => return Err(err("ct_range and envelope: the tables span one or the other")),
            (Some((lo, hi)), None) => {
                check_ct(lo, None)?;
                check_ct(hi, None)?;
                Some(Span::CtRange(lo, hi))
            }
            (None, Some(e)) => Some(Span::Envelope(envelope_of(&r, e)?)),
            (None, None) => None,
        };
        let request = Request::new(rotor, preset, span).map_err(err)?;
        let e = request.emit(Language::Rust, "VRS_BOUNDARY_TABLES", "vrs_boundary_tables.rs").map_err(err)?;
        Ok(GroundTables { tables: e.tables, request: Some(request), read: None })
    }

    /// The tables of a file `host-sim boundary --emit rust|c` (or :meth:`emit`) wrote, their
    /// words checked (magic, layout, CRC-32, every field's range).
    #[staticmethod]
    fn read(path: &str) -> PyResult<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| err(format!("cannot read {path}: {e}")))?;
        let r = vrs_ground::tables::read(path, &text).map_err(err)?;
        Ok(GroundTables { tables: r.tables, request: None, read: Some(r) })
    }

    /// C_T at the nodes.
    #[getter]
    fn ct_nodes<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f32>> {
        array(py, self.tables.ct_nodes().to_vec())
    }

    /// Every 32-bit word, in the layout's order.
    #[getter]
    fn words<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u32>> {
        array(py, self.tables.words().to_vec())
    }

    /// The CRC-32 stored in the last word.
    #[getter]
    fn crc32(&self) -> u32 {
        self.tables.stored_crc32()
    }

    /// The Warning and Caution regions at `ct` (interpolated as the monitor does) and
    /// Johnson 2005's region; `outside_tables` when `ct` lies outside the tables' span (the
    /// nearer end's regions then). A C_T outside the model's range is refused.
    fn at<'py>(&self, py: Python<'py>, ct: f32) -> PyResult<Bound<'py, PyDict>> {
        let ct = check_ct(ct, None)?;
        let (b, outside) = self.tables.at(ct);
        let d = PyDict::new(py);
        d.set_item("ct", ct)?;
        d.set_item("outside_tables", outside)?;
        d.set_item("warning", region(py, &b.warning)?)?;
        d.set_item("caution", region(py, &b.caution)?)?;
        d.set_item("johnson_2005", region(py, &self.tables.johnson_2005())?)?;
        Ok(d)
    }

    /// The file `host-sim boundary --emit LANGUAGE` writes for these tables: the constant
    /// `name` with its provenance header (`language`: "rust" or "c").
    #[pyo3(signature = (language="rust", name="VRS_BOUNDARY_TABLES"))]
    fn emit(&self, language: &str, name: &str) -> PyResult<String> {
        let lang = Language::parse(language).map_err(err)?;
        let Some(request) = &self.request else {
            return Err(err("tables read from a file: their file is the one they were read from"));
        };
        let file = format!("vrs_boundary_tables.{}", if lang == Language::Rust { "rs" } else { "c" });
        Ok(request.emit(lang, name, &file).map_err(err)?.text)
    }
}

impl GroundTables {
    /// The tables as the ground library's monitors take them.
    fn as_read(&self) -> ReadTables {
        match &self.read {
            Some(r) => r.clone(),
            None => ReadTables {
                tables: self.tables,
                rotor: self.request.as_ref().map(|r| r.rotor.name.clone()),
                preset: self.request.as_ref().map(|r| r.preset.name.clone()),
                envelope: match self.request.as_ref().map(|r| r.span) {
                    Some(Span::Envelope(e)) => Some(e),
                    _ => None,
                },
            },
        }
    }
}

/// The monitor's options: the filter, an envelope dict, tables (a `GroundTables` or a path).
fn options(
    rotor: &RotorPreset,
    velocity_filter_s: Option<f32>,
    envelope: Option<&Bound<'_, PyDict>>,
    tables: Option<&Bound<'_, PyAny>>,
) -> PyResult<vrs_ground::monitors::Options> {
    let mut o = vrs_ground::monitors::Options::default();
    if let Some(f) = velocity_filter_s {
        o.velocity_filter_s = f;
    }
    o.envelope = envelope.map(|e| envelope_of(rotor, e)).transpose()?;
    o.tables = match tables {
        None => None,
        Some(t) => {
            if let Ok(g) = t.cast::<GroundTables>() {
                Some(g.get().as_read())
            } else if let Ok(path) = t.extract::<String>() {
                Some(GroundTables::read(&path)?.as_read())
            } else {
                return Err(err("tables: a GroundTables, or the path of a file `host-sim boundary --emit` wrote"));
            }
        }
    };
    Ok(o)
}

/// One output value as Python carries it.
fn value_object(py: Python<'_>, v: Value) -> PyResult<Py<PyAny>> {
    Ok(match v {
        Value::Level(c) => c.into_pyobject(py)?.into_any().unbind(),
        Value::Real(x) => x.into_pyobject(py)?.into_any().unbind(),
        Value::Bool(b) => pyo3::types::PyBool::new(py, b).to_owned().into_any().unbind(),
        Value::Flags(f) => f.into_pyobject(py)?.into_any().unbind(),
    })
}

/// The outputs of an update as a dict of scalars, by the schema's names.
fn outputs_dict<'py>(py: Python<'py>, o: &Outputs) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (f, v) in OUTPUTS.iter().zip(o.values()) {
        d.set_item(f.name, value_object(py, v)?)?;
    }
    Ok(d)
}

/// One output's values over a sequence of updates.
enum Column {
    Level(Vec<u8>),
    Real(Vec<f32>),
    Bool(Vec<bool>),
    Flags(Vec<u32>),
}

/// The outputs of a sequence of updates, as columns in the schema's order.
struct Columns(Vec<Column>);

impl Columns {
    fn new() -> Columns {
        Columns(
            OUTPUTS
                .iter()
                .map(|f| match f.kind {
                    Kind::Level => Column::Level(Vec::new()),
                    Kind::Real => Column::Real(Vec::new()),
                    Kind::Bool => Column::Bool(Vec::new()),
                    Kind::Flags | Kind::Code => Column::Flags(Vec::new()),
                })
                .collect(),
        )
    }

    fn push(&mut self, o: &Outputs) {
        for (c, v) in self.0.iter_mut().zip(o.values()) {
            match (c, v) {
                (Column::Level(c), Value::Level(x)) => c.push(x),
                (Column::Real(c), Value::Real(x)) => c.push(x),
                (Column::Bool(c), Value::Bool(x)) => c.push(x),
                (Column::Flags(c), Value::Flags(x)) => c.push(x),
                _ => {}
            }
        }
    }

    fn into_dict<'py>(self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (f, c) in OUTPUTS.iter().zip(self.0) {
            match c {
                Column::Level(v) => d.set_item(f.name, array(py, v))?,
                Column::Real(v) => d.set_item(f.name, array(py, v))?,
                Column::Bool(v) => d.set_item(f.name, array(py, v))?,
                Column::Flags(v) => d.set_item(f.name, array(py, v))?,
            }
        }
        Ok(d)
    }
}

/// What a replay over arrays collects.
struct ArraySink {
    index: Vec<i64>,
    time: Vec<f64>,
    columns: Columns,
    rejected: Vec<BadRow>,
    unusable: Vec<Unusable>,
}

impl Sink for ArraySink {
    fn row(&mut self, line: u64, time_s: f64, o: &Outputs) -> Result<(), String> {
        self.index.push(line as i64);
        self.time.push(time_s);
        self.columns.push(o);
        Ok(())
    }
    fn rejected(&mut self, row: &BadRow) {
        self.rejected.push(row.clone());
    }
    fn unusable(&mut self, row: &Unusable) {
        self.unusable.push(row.clone());
    }
}

/// The kind of a rejection as the summaries name it (`not_finite`, `time`, ...).
fn kind_name(k: vrs_ground::rows::Reason) -> String {
    k.name().replace(' ', "_")
}

/// An optional column's slice.
fn opt<'a>(a: &'a Option<PyReadonlyArray1<'_, f32>>, name: &str) -> PyResult<Option<&'a [f32]>> {
    a.as_ref().map(|a| slice(a, name)).transpose()
}

/// The monitor over a recorded descent, by the ground library's replay rules (those of
/// `host-sim replay`): every sample to the monitor as firmware receives it (the unusable ones
/// listed), rows whose time does not follow rejected, a jump of the clock a fresh monitor.
/// Rows are the arrays' elements; `None` columns take the rotor preset's values.
#[pyfunction]
#[pyo3(signature = (time_s, vx_m_s, vz_m_s, thrust_n, mass_kg, load_factor, density_kg_m3, rotor_speed_rad_s, rotor, model, velocity_filter_s, envelope, tables))]
#[allow(clippy::too_many_arguments)]
fn replay<'py>(
    py: Python<'py>,
    time_s: PyReadonlyArray1<'py, f64>,
    vx_m_s: PyReadonlyArray1<'py, f32>,
    vz_m_s: PyReadonlyArray1<'py, f32>,
    thrust_n: Option<PyReadonlyArray1<'py, f32>>,
    mass_kg: Option<PyReadonlyArray1<'py, f32>>,
    load_factor: Option<PyReadonlyArray1<'py, f32>>,
    density_kg_m3: Option<PyReadonlyArray1<'py, f32>>,
    rotor_speed_rad_s: Option<PyReadonlyArray1<'py, f32>>,
    rotor: &str,
    model: &str,
    velocity_filter_s: Option<f32>,
    envelope: Option<&Bound<'py, PyDict>>,
    tables: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let r = presets::rotor(rotor).map_err(err)?;
    let monitor = vrs_ground::monitors::for_options(&r, model, &options(&r, velocity_filter_s, envelope, tables)?)
        .map_err(err)?;
    let cannot_warn =
        vrs_ground::monitors::cannot_warn(&monitor, &r.monitor_config(vrs_monitor::RvmConstants::CALIBRATED));
    if thrust_n.is_some() && (mass_kg.is_some() || load_factor.is_some()) {
        return Err(err("thrust_n and mass_kg/load_factor: the thrust is either measured or the weight; give one"));
    }
    let t = slice(&time_s, "time_s")?;
    let (vx, vz) = (slice(&vx_m_s, "vx_m_s")?, slice(&vz_m_s, "vz_m_s")?);
    let (thrust, mass, load) =
        (opt(&thrust_n, "thrust_n")?, opt(&mass_kg, "mass_kg")?, opt(&load_factor, "load_factor")?);
    let (density, omega) = (opt(&density_kg_m3, "density_kg_m3")?, opt(&rotor_speed_rad_s, "rotor_speed_rad_s")?);
    let mut lengths = vec![("time_s", t.len()), ("vx_m_s", vx.len()), ("vz_m_s", vz.len())];
    for (name, a) in [
        ("thrust_n", thrust),
        ("mass_kg", mass),
        ("load_factor", load),
        ("density_kg_m3", density),
        ("rotor_speed_rad_s", omega),
    ] {
        if let Some(a) = a {
            lengths.push((name, a.len()));
        }
    }
    let n = same_length(&lengths)?;
    if n == 0 {
        return Err(err("time_s: no samples"));
    }
    let mut sink = ArraySink {
        index: Vec::new(),
        time: Vec::new(),
        columns: Columns::new(),
        rejected: Vec::new(),
        unusable: Vec::new(),
    };
    let mut replay = Replay::new(monitor, r.rotor.rotor_speed_rad_s, 10.0);
    replay.summary_mut().file = "the arrays".into();
    for i in 0..n {
        let load_i = load.map_or(1.0, |l| l[i]);
        let thrust_i = match (thrust, mass) {
            (Some(tn), _) => Thrust::Newtons(tn[i]),
            (None, Some(m)) => Thrust::Weight { mass_kg: m[i], load_factor: load_i },
            (None, None) => Thrust::Weight { mass_kg: r.mass_kg, load_factor: load_i },
        };
        let inputs = Inputs {
            vx_m_s: vx[i],
            vz_m_s: vz[i],
            thrust: thrust_i,
            density_kg_m3: density.map_or(r.density_kg_m3, |d| d[i]),
            rotor_speed_rad_s: omega.map_or(r.rotor.rotor_speed_rad_s, |w| w[i]),
        };
        replay.sample(Sample { line: i as u64, time_s: t[i], inputs }, &mut sink).map_err(err)?;
    }
    let summary = replay.finish(&mut sink);
    let ArraySink { index, time, columns, rejected, unusable } = sink;
    let d = columns.into_dict(py)?;
    d.set_item("index", array(py, index))?;
    d.set_item("time_s", array(py, time))?;
    let list = PyList::empty(py);
    for b in rejected {
        let e = PyDict::new(py);
        e.set_item("index", b.line as i64)?;
        e.set_item("kind", kind_name(b.kind))?;
        e.set_item("reason", b.reason)?;
        list.append(e)?;
    }
    d.set_item("rejected", list)?;
    let list = PyList::empty(py);
    for u in unusable {
        let e = PyDict::new(py);
        e.set_item("index", u.line as i64)?;
        e.set_item("flags", u.flags)?;
        e.set_item("reason", u.reason)?;
        list.append(e)?;
    }
    d.set_item("unusable", list)?;
    let jumps = PyList::empty(py);
    for j in &summary.clock_jumps {
        let e = PyDict::new(py);
        e.set_item("index", j.line as i64)?;
        e.set_item("time_s", j.time_s)?;
        e.set_item("after_s", j.after_s)?;
        jumps.append(e)?;
    }
    d.set_item("clock_jumps", jumps)?;
    d.set_item("monitor_cannot_warn", cannot_warn.map(|why| format!("model {model}: {why}")))?;
    Ok(d)
}

/// The monitor, one sample at a time, as firmware runs it.
#[pyclass(module = "vrs_monitor")]
struct Monitor {
    monitor: vrs_monitor::Monitor<'static>,
    rotor: RotorPreset,
}

#[pymethods]
impl Monitor {
    #[new]
    #[pyo3(signature = (rotor="dauphin", model="rvm-calibrated", velocity_filter_s=None, envelope=None, tables=None))]
    fn new(
        rotor: &str,
        model: &str,
        velocity_filter_s: Option<f32>,
        envelope: Option<&Bound<'_, PyDict>>,
        tables: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let r = presets::rotor(rotor).map_err(err)?;
        let o = options(&r, velocity_filter_s, envelope, tables)?;
        let monitor = vrs_ground::monitors::for_options(&r, model, &o).map_err(err)?;
        Ok(Monitor { monitor, rotor: r })
    }

    /// One sample taken `dt_s` after the previous one. Values outside their ranges are not
    /// refused: the monitor flags them (`input_flags`), as firmware sees them. The thrust is
    /// measured (`thrust_n`) or the weight (`mass_kg`, default the rotor's, and `load_factor`).
    #[pyo3(signature = (dt_s, vx_m_s, vz_m_s, thrust_n=None, mass_kg=None, load_factor=1.0, density_kg_m3=None, rotor_speed_rad_s=None))]
    #[allow(clippy::too_many_arguments)]
    fn update<'py>(
        &mut self,
        py: Python<'py>,
        dt_s: f32,
        vx_m_s: f32,
        vz_m_s: f32,
        thrust_n: Option<f32>,
        mass_kg: Option<f32>,
        load_factor: f32,
        density_kg_m3: Option<f32>,
        rotor_speed_rad_s: Option<f32>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let thrust = match (thrust_n, mass_kg) {
            (Some(_), Some(_)) => {
                return Err(err("thrust_n and mass_kg: the thrust is either measured or the weight; give one"))
            }
            (Some(t), None) => Thrust::Newtons(t),
            (None, m) => Thrust::Weight { mass_kg: m.unwrap_or(self.rotor.mass_kg), load_factor },
        };
        let inputs = Inputs {
            vx_m_s,
            vz_m_s,
            thrust,
            density_kg_m3: density_kg_m3.unwrap_or(self.rotor.density_kg_m3),
            rotor_speed_rad_s: rotor_speed_rad_s.unwrap_or(self.rotor.rotor.rotor_speed_rad_s),
        };
        let o = self.monitor.update(dt_s, &inputs);
        outputs_dict(py, &o)
    }

    /// The level currently shown (0 clear, 1 caution, 2 warning, 3 invalid).
    #[getter]
    fn level(&self) -> u8 {
        self.monitor.level().code()
    }
}

/// Level names by code.
const LEVELS: [&str; 4] =
    [AlertLevel::Clear.name(), AlertLevel::Caution.name(), AlertLevel::Warning.name(), AlertLevel::Invalid.name()];

/// The schema's fields as dicts (name, kind, unit, description, no_value).
fn fields<'py>(py: Python<'py>, f: &[vrs_monitor::schema::Field]) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for f in f {
        let d = PyDict::new(py);
        d.set_item("name", f.name)?;
        d.set_item(
            "kind",
            match f.kind {
                Kind::Level => "level",
                Kind::Real => "real",
                Kind::Bool => "bool",
                Kind::Flags => "flags",
                Kind::Code => "code",
            },
        )?;
        d.set_item("unit", f.unit)?;
        d.set_item("description", f.description)?;
        d.set_item("no_value", f.no_value)?;
        list.append(d)?;
    }
    Ok(list)
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("VrsError", py.get_type::<VrsError>())?;
    m.add("LEVELS", LEVELS.to_vec())?;
    m.add("BOUNDARY_NODES", vrs_monitor::BOUNDARY_NODES)?;
    m.add("CT_NODES", vrs_monitor::CT_NODES)?;
    m.add("CT_RANGE", (CT_MIN, CT_MAX))?;
    m.add("OUTPUT_FIELDS", fields(py, &OUTPUTS)?)?;
    m.add("INPUT_FIELDS", fields(py, &vrs_monitor::schema::INPUTS)?)?;
    let flags: Vec<(String, u32)> = InputFlags::all().iter_names().map(|(n, f)| (n.to_string(), f.bits())).collect();
    m.add("INPUT_FLAGS", flags)?;
    let status: Vec<(String, u16)> = Status::all().iter_names().map(|(n, f)| (n.to_string(), f.bits())).collect();
    m.add("STATUS_FLAGS", status)?;
    m.add("THRUST_MEASURED", vrs_monitor::schema::THRUST_MEASURED)?;
    m.add("THRUST_WEIGHT", vrs_monitor::schema::THRUST_WEIGHT)?;
    m.add_function(wrap_pyfunction!(inflow, m)?)?;
    m.add_function(wrap_pyfunction!(heave_stability_at, m)?)?;
    m.add_function(wrap_pyfunction!(rotor, m)?)?;
    m.add_function(wrap_pyfunction!(rotor_airspeed, m)?)?;
    m.add_function(wrap_pyfunction!(jsbsim_aircraft, m)?)?;
    m.add_function(wrap_pyfunction!(preset, m)?)?;
    m.add_function(wrap_pyfunction!(replay, m)?)?;
    m.add_class::<GroundTables>()?;
    m.add_class::<Monitor>()?;
    Ok(())
}
