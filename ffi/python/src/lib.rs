//! `vrs_monitor._native`: the Python bindings of vrs-monitor (PyO3). Every number comes from
//! the no_std crate (f32, the firmware's arithmetic) and every file rule from host-sim's
//! library, so a result here is the one firmware and host-sim give for the same inputs. The
//! Python layer (`python/vrs_monitor/__init__.py`) broadcasts and converts arrays, then calls
//! these functions with contiguous 1-D arrays of equal length.
//!
//! Errors: a bad rotor, preset, model or value raises `vrs_monitor.VrsError` (a `ValueError`)
//! whose message names the field and its accepted range, as host-sim's do.

use host_sim::presets::{self, RotorPreset};
use host_sim::science::emit_tables::Language;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use vrs_monitor::inflow::models::ConfiguredModel;
use vrs_monitor::inflow::{FlightPoint, InflowModel, RootChoice};
use vrs_monitor::stability::boundary::RegionTable;
use vrs_monitor::stability::heave_stability;
use vrs_monitor::{AlertLevel, BoundaryTables, Criterion, Inputs, Outputs, Thrust, G};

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

/// The model a name gives (host-sim's names: `mt`, `augmented`, `rvm`, `rvm-paper`,
/// `rvm-calibrated`, `rvm:FILE.toml`, `johnson2005`, `leishman`, `young`, `johnson1980`).
fn configured(model: &str, rings: u8, blades: u8) -> PyResult<ConfiguredModel> {
    host_sim::model_spec::ModelSpec::parse(model).and_then(|m| m.build(rings, blades)).map_err(err)
}

/// ν and its derivatives at each (η, μ̄, C_T), the root continuous with hover.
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

/// A rotor preset (`dauphin`, `castles-gray` or a rotor TOML file) as a dict.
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

/// The ground tables of a rotor and preset across the C_T range of the rotor's envelope (or
/// `ct_range`), as the firmware compiles them in.
#[pyclass(module = "vrs_monitor", frozen)]
struct GroundTables {
    tables: BoundaryTables,
    rotor: String,
    preset: String,
    ct_range: Option<(f32, f32)>,
}

#[pymethods]
impl GroundTables {
    #[new]
    #[pyo3(signature = (rotor="dauphin", preset="calibrated", ct_range=None))]
    fn new(rotor: &str, preset: &str, ct_range: Option<(f32, f32)>) -> PyResult<Self> {
        let e = emitted(rotor, preset, ct_range, Language::Rust, "VRS_BOUNDARY_TABLES")?;
        Ok(GroundTables { tables: e.tables, rotor: rotor.into(), preset: preset.into(), ct_range })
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
    /// Johnson 2005's region; `outside_tables` when `ct` lies outside the span.
    fn at<'py>(&self, py: Python<'py>, ct: f32) -> PyResult<Bound<'py, PyDict>> {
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
        let lang = match language {
            "rust" => Language::Rust,
            "c" => Language::C,
            other => return Err(err(format!("language = {other:?}: accepted \"rust\" or \"c\""))),
        };
        Ok(emitted(&self.rotor, &self.preset, self.ct_range, lang, name)?.text)
    }
}

/// host-sim's emitted file for these arguments (its header names the host-sim command that
/// writes the same file).
fn emitted(
    rotor: &str,
    preset: &str,
    ct_range: Option<(f32, f32)>,
    lang: Language,
    name: &str,
) -> PyResult<host_sim::boundary_cmd::Emitted> {
    let name = host_sim::flags::identifier(name).map_err(|e| err(format!("name: {e}")))?;
    let a = host_sim::boundary_cmd::Args {
        rotor: rotor.into(),
        preset: preset.into(),
        rings: vec![2, 3],
        json: false,
        out: None,
        emit: Some(lang),
        ct_range,
        mass_kg: None,
        density_kg_m3: None,
        load_factor: None,
        rotor_speed_fraction: None,
        name,
    };
    let file = format!("vrs_boundary_tables.{}", if lang == Language::Rust { "rs" } else { "c" });
    host_sim::boundary_cmd::emitted(&a, lang, std::path::Path::new(&file)).map_err(err)
}

/// One output value.
#[derive(Clone, Copy)]
enum Value {
    F32(f32),
    U8(u8),
    U16(u16),
    Bool(bool),
}

/// Every output of an update by name, in one order (a missing value is NaN).
fn fields(o: &Outputs) -> Vec<(String, Value)> {
    use Value::{Bool, F32, U16, U8};
    let nan = |v: Option<f32>| F32(v.unwrap_or(f32::NAN));
    let mut v = vec![
        ("level".to_string(), U8(o.level as u8)),
        ("raw_level".into(), U8(o.raw_level as u8)),
        ("eta".into(), F32(o.eta)),
        ("mu_bar".into(), F32(o.mu_bar)),
        ("v_h_m_s".into(), F32(o.v_h_m_s)),
        ("ct".into(), F32(o.ct)),
        ("vz_rate_m_s2".into(), F32(o.vz_rate_m_s2)),
        ("time_to_warning_s".into(), nan(o.time_to_warning_s)),
        ("johnson_2005_inside".into(), Bool(o.johnson_2005_inside)),
        ("input_flags".into(), U16(o.input_flags.bits())),
    ];
    for (t, c) in [("warning", &o.criteria.warning), ("caution", &o.criteria.caution)] {
        v.extend([
            (format!("nu_{t}"), F32(c.nu)),
            (format!("eta_plus_nu_{t}"), F32(c.eta_plus_nu)),
            (format!("one_plus_nu_eta_{t}"), F32(c.one_plus_nu_eta)),
            (format!("z_w_{t}_per_s"), F32(c.z_w_per_s)),
            (format!("inside_{t}"), Bool(c.inside)),
            (format!("descent_margin_{t}_m_s"), nan(c.descent_margin_m_s)),
            (format!("forward_speed_to_exit_{t}_m_s"), nan(c.forward_speed_to_exit_m_s)),
            (format!("status_{t}"), U16(c.status.bits())),
        ]);
    }
    v
}

/// The outputs of an update as a dict of scalars.
fn outputs_dict<'py>(py: Python<'py>, o: &Outputs) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in fields(o) {
        match v {
            Value::F32(x) => d.set_item(k, x)?,
            Value::U8(x) => d.set_item(k, x)?,
            Value::U16(x) => d.set_item(k, x)?,
            Value::Bool(x) => d.set_item(k, x)?,
        }
    }
    Ok(d)
}

/// One output's values over a sequence of updates.
enum Column {
    F32(Vec<f32>),
    U8(Vec<u8>),
    U16(Vec<u16>),
    Bool(Vec<bool>),
}

/// The outputs of a sequence of updates, as columns in [`fields`]' order.
struct OutputColumns(Vec<(String, Column)>);

impl OutputColumns {
    /// No rows yet: the columns named as [`fields`] names them.
    fn new() -> Self {
        let none = Outputs {
            level: AlertLevel::Invalid,
            raw_level: AlertLevel::Invalid,
            eta: f32::NAN,
            mu_bar: f32::NAN,
            v_h_m_s: f32::NAN,
            ct: f32::NAN,
            criteria: vrs_monitor::Criteria { warning: Criterion::UNKNOWN, caution: Criterion::UNKNOWN },
            johnson_2005_inside: false,
            vz_rate_m_s2: f32::NAN,
            time_to_warning_s: None,
            input_flags: vrs_monitor::InputFlags::empty(),
        };
        OutputColumns(
            fields(&none)
                .iter()
                .map(|(k, v)| {
                    let c = match v {
                        Value::F32(_) => Column::F32(Vec::new()),
                        Value::U8(_) => Column::U8(Vec::new()),
                        Value::U16(_) => Column::U16(Vec::new()),
                        Value::Bool(_) => Column::Bool(Vec::new()),
                    };
                    (k.clone(), c)
                })
                .collect(),
        )
    }

    fn push(&mut self, o: &Outputs) {
        for ((_, c), (_, v)) in self.0.iter_mut().zip(fields(o)) {
            match (c, v) {
                (Column::F32(c), Value::F32(x)) => c.push(x),
                (Column::U8(c), Value::U8(x)) => c.push(x),
                (Column::U16(c), Value::U16(x)) => c.push(x),
                (Column::Bool(c), Value::Bool(x)) => c.push(x),
                _ => {}
            }
        }
    }

    /// The columns as arrays.
    fn into_dict<'py>(self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, c) in self.0 {
            match c {
                Column::F32(v) => d.set_item(k, array(py, v))?,
                Column::U8(v) => d.set_item(k, array(py, v))?,
                Column::U16(v) => d.set_item(k, array(py, v))?,
                Column::Bool(v) => d.set_item(k, array(py, v))?,
            }
        }
        Ok(d)
    }
}

/// Writes `v` so that Rust parses back the same f32 (its shortest round-trip form).
fn field(s: &mut String, v: f32) {
    use std::fmt::Write as _;
    let _ = write!(s, ",{v:?}");
}

/// The monitor over a recorded descent, by host-sim's replay itself: the same rules for bad
/// rows and jumps of the clock, the same monitor, the same outputs. Rows are the arrays'
/// elements; `None` columns take the rotor preset's values as a replay file without them does.
#[pyfunction]
#[pyo3(signature = (time_s, vx_m_s, vz_m_s, thrust_n, mass_kg, load_factor, density_kg_m3, rotor_speed_rad_s, rotor, model, velocity_filter_s))]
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
) -> PyResult<Bound<'py, PyDict>> {
    let r = presets::rotor(rotor).map_err(err)?;
    let filter = velocity_filter_s.unwrap_or(vrs_monitor::MonitorConfig::DAUPHIN.velocity_filter_s);
    if !(0.0..=5.0).contains(&filter) {
        return Err(err(format!("velocity_filter_s = {filter} is outside the accepted range [0, 5]")));
    }
    let monitor = host_sim::replay::monitor(&r, model, filter).map_err(err)?;
    let t = slice(&time_s, "time_s")?;
    let mut columns: Vec<(&str, &[f32])> =
        vec![("vx_m_s", slice(&vx_m_s, "vx_m_s")?), ("vz_m_s", slice(&vz_m_s, "vz_m_s")?)];
    for (name, a) in [
        ("thrust_n", &thrust_n),
        ("mass_kg", &mass_kg),
        ("load_factor", &load_factor),
        ("density_kg_m3", &density_kg_m3),
        ("rotor_speed_rad_s", &rotor_speed_rad_s),
    ] {
        if let Some(a) = a {
            columns.push((name, slice(a, name)?));
        }
    }
    let lengths: Vec<(&str, usize)> =
        std::iter::once(("time_s", t.len())).chain(columns.iter().map(|(n, v)| (*n, v.len()))).collect();
    let n = same_length(&lengths)?;
    if n == 0 {
        return Err(err("time_s: no samples"));
    }
    // The rows as the replay format (header line 1, element i at line i + 2).
    let mut text = String::from("time_s");
    for (name, _) in &columns {
        text.push(',');
        text.push_str(name);
    }
    text.push('\n');
    for i in 0..n {
        text.push_str(&format!("{:?}", t[i]));
        for (_, v) in &columns {
            field(&mut text, v[i]);
        }
        text.push('\n');
    }
    let mut out = OutputColumns::new();
    let mut index: Vec<i64> = Vec::with_capacity(n);
    let mut time: Vec<f64> = Vec::with_capacity(n);
    let mut on_row = |line: u64, t: f64, o: &Outputs| {
        index.push(line as i64 - 2);
        time.push(t);
        out.push(o);
    };
    // The kind as host-sim's JSON names it (`not_finite`, `out_of_range`, ...).
    let key = |k: host_sim::table::Reason| serde_json::to_value(k).ok().and_then(|v| v.as_str().map(String::from));
    let mut bad: Vec<(i64, String, String)> = Vec::new();
    let mut on_bad = |b: &host_sim::table::BadRow| {
        bad.push((b.line as i64 - 2, key(b.kind).unwrap_or_else(|| b.kind.name().into()), b.reason.clone()))
    };
    let progress = indicatif::ProgressBar::hidden();
    let sinks =
        host_sim::replay::Sinks { out: None, on_row: Some(&mut on_row), on_bad: &mut on_bad, progress: &progress };
    let summary = host_sim::replay::replay(std::io::Cursor::new(text), "the arrays", &r, monitor, 10.0, &[], sinks)
        .map_err(err)?;
    let d = out.into_dict(py)?;
    d.set_item("index", array(py, index))?;
    d.set_item("time_s", array(py, time))?;
    let rejected = PyList::empty(py);
    for (i, kind, reason) in bad {
        let e = PyDict::new(py);
        e.set_item("index", i)?;
        e.set_item("kind", kind)?;
        // The reason names the field; the row is the arrays' element `index`.
        e.set_item("reason", reason)?;
        rejected.append(e)?;
    }
    d.set_item("rejected", rejected)?;
    let jumps = PyList::empty(py);
    for j in &summary.clock_jumps {
        let e = PyDict::new(py);
        e.set_item("index", j.line as i64 - 2)?;
        e.set_item("time_s", j.time_s)?;
        e.set_item("after_s", j.after_s)?;
        jumps.append(e)?;
    }
    d.set_item("clock_jumps", jumps)?;
    d.set_item("monitor_cannot_warn", summary.monitor_cannot_warn.clone())?;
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
    #[pyo3(signature = (rotor="dauphin", model="rvm-calibrated", velocity_filter_s=None))]
    fn new(rotor: &str, model: &str, velocity_filter_s: Option<f32>) -> PyResult<Self> {
        let r = presets::rotor(rotor).map_err(err)?;
        let filter = velocity_filter_s.unwrap_or(vrs_monitor::MonitorConfig::DAUPHIN.velocity_filter_s);
        if !(0.0..=5.0).contains(&filter) {
            return Err(err(format!("velocity_filter_s = {filter} is outside the accepted range [0, 5]")));
        }
        let monitor = host_sim::replay::monitor(&r, model, filter).map_err(err)?;
        Ok(Monitor { monitor, rotor: r })
    }

    /// One sample taken `dt_s` after the previous one. Values outside their ranges are not
    /// refused: the monitor flags them (`input_flags`), as firmware sees them.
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
        self.monitor.level() as u8
    }
}

/// Level names by code.
const LEVELS: [&str; 4] =
    [AlertLevel::Clear.name(), AlertLevel::Caution.name(), AlertLevel::Warning.name(), AlertLevel::Invalid.name()];

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("VrsError", m.py().get_type::<VrsError>())?;
    m.add("LEVELS", LEVELS.to_vec())?;
    m.add("BOUNDARY_NODES", vrs_monitor::BOUNDARY_NODES)?;
    m.add("CT_NODES", vrs_monitor::CT_NODES)?;
    m.add_function(wrap_pyfunction!(inflow, m)?)?;
    m.add_function(wrap_pyfunction!(heave_stability_at, m)?)?;
    m.add_function(wrap_pyfunction!(rotor, m)?)?;
    m.add_function(wrap_pyfunction!(preset, m)?)?;
    m.add_function(wrap_pyfunction!(replay, m)?)?;
    m.add_class::<GroundTables>()?;
    m.add_class::<Monitor>()?;
    Ok(())
}
