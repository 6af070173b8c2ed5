//! JSBSim definitions as rotors: an FGRotor file (`<rotor>`, e.g. `aircraft/ah1s/Engines/ah1s_rotor.xml`)
//! or an aircraft file (`<fdm_config>`, e.g. `aircraft/ah1s/ah1s.xml`) mapped to the monitor's
//! [`Rotor`], with units as the file states them (JSBSim's: lengths in FT unless a `unit`
//! attribute says M, CM, KM or IN; angles in RAD unless DEG; weights in LBS unless KG or SLUG).
//!
//! The mapping (docs/jsbsim.md, "A JSBSim rotor as a rotor"):
//!
//! | FGRotor element | monitor |
//! |---|---|
//! | `diameter` | `radius_m` = diameter / 2 |
//! | `numblades` | `blades` |
//! | `chord` | `solidity` = N_b c / (π R) |
//! | `liftcurveslope` (per rad) | `lift_slope_per_rad` |
//! | `twist` (root to tip) | `twist_rad` |
//! | `nominalrpm` | `rotor_speed_rad_s` = rpm · 2π / 60 |
//!
//! Each of these must be present: JSBSim would supply a default for a missing one, but the
//! monitor's tables are for a stated rotor, so none is guessed. The other elements (gear ratio,
//! inertias, hinge offset, inflow lag, tip loss, ground effect, rpm limits, controls) describe
//! JSBSim's own rotor dynamics, which the monitor does not model: they are read by JSBSim, not
//! here. An aircraft file gives the nominal mass (empty weight, point masses and tank
//! contents of `<mass_balance>` and `<propulsion>`), its main rotor (the largest `<rotor>`
//! thruster, read from the aircraft's `Engines/` directory as JSBSim reads it) and where the
//! hub is.

use std::path::{Path, PathBuf};
use vrs_monitor::Rotor;

/// Metres per foot (exact).
const M_PER_FT: f64 = 0.3048;
/// Kilograms per pound (exact).
const KG_PER_LB: f64 = 0.453_592_37;
/// Kilograms per slug (g_n / 0.3048 m/ft pounds).
const KG_PER_SLUG: f64 = KG_PER_LB * 9.806_65 / M_PER_FT;

/// An FGRotor definition mapped to the monitor's rotor.
#[derive(Clone, Debug)]
pub struct FgRotor {
    /// The `name` attribute of `<rotor>` (else the file's stem).
    pub name: String,
    /// The file it was read from.
    pub path: PathBuf,
    /// The monitor's rotor.
    pub rotor: Rotor,
}

/// A JSBSim aircraft as the monitor needs it.
#[derive(Clone, Debug)]
pub struct Aircraft {
    /// The aircraft file's stem (JSBSim's model name: `ah1s`).
    pub name: String,
    /// The aircraft file.
    pub path: PathBuf,
    /// Nominal mass, kg: empty weight + point masses + tank contents.
    pub mass_kg: f64,
    /// The main rotor (the largest `<rotor>` thruster).
    pub main_rotor: FgRotor,
    /// The main rotor thruster's `<location>` (the hub), structural frame (x aft, y right,
    /// z up), m.
    pub hub_m: [f64; 3],
    /// The `<mass_balance>` CG `<location>` (empty aircraft), structural frame, m.
    pub cg_m: [f64; 3],
}

/// Reads an FGRotor file.
pub fn read_rotor(path: &Path) -> Result<FgRotor, String> {
    let text = read_text(path)?;
    let doc = parse(&text, path)?;
    fgrotor(doc.root_element(), path)
}

/// Reads an aircraft file (`<fdm_config>`) and its main rotor.
pub fn read_aircraft(path: &Path) -> Result<Aircraft, String> {
    let text = read_text(path)?;
    let doc = parse(&text, path)?;
    aircraft(doc.root_element(), path)
}

/// What a JSBSim file is: a rotor, or an aircraft with its main rotor.
#[derive(Clone, Debug)]
pub enum Definition {
    /// An FGRotor file, with the aircraft that uses it when JSBSim's layout shows one
    /// (`AIRCRAFT/Engines/ROTOR.xml` named by a thruster of `AIRCRAFT/*.xml`).
    Rotor(FgRotor, Option<Aircraft>),
    /// An aircraft file.
    Aircraft(Aircraft),
}

impl Definition {
    /// The rotor.
    pub fn rotor(&self) -> &FgRotor {
        match self {
            Definition::Rotor(r, _) => r,
            Definition::Aircraft(a) => &a.main_rotor,
        }
    }
    /// The aircraft, when known.
    pub fn aircraft(&self) -> Option<&Aircraft> {
        match self {
            Definition::Rotor(_, a) => a.as_ref(),
            Definition::Aircraft(a) => Some(a),
        }
    }
}

fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read JSBSim file {}: {e}", path.display()))
}

/// Reads a JSBSim rotor or aircraft file.
pub fn read_definition(path: &Path) -> Result<Definition, String> {
    let text = read_text(path)?;
    let doc = parse(&text, path)?;
    let root = doc.root_element();
    match root.tag_name().name() {
        "rotor" => {
            let r = fgrotor(root, path)?;
            let a = aircraft_using(&r)?;
            Ok(Definition::Rotor(r, a))
        }
        "fdm_config" => Ok(Definition::Aircraft(aircraft(root, path)?)),
        other => Err(format!(
            "JSBSim file {}: root element <{other}> is neither an FGRotor definition (<rotor>) nor an aircraft (<fdm_config>)",
            path.display()
        )),
    }
}

fn parse<'a>(text: &'a str, path: &Path) -> Result<roxmltree::Document<'a>, String> {
    roxmltree::Document::parse(text).map_err(|e| format!("JSBSim file {}: not well-formed XML: {e}", path.display()))
}

type Node<'a, 'i> = roxmltree::Node<'a, 'i>;

/// `file: <a>/<b>: what` — the element path from the root.
fn at(path: &Path, node: Node, what: &str) -> String {
    let mut names: Vec<String> = node
        .ancestors()
        .filter(|n| n.is_element())
        .map(|n| match n.attribute("name").or(n.attribute("file")) {
            Some(v) if n.parent().is_some_and(|p| p.is_element()) => format!("<{} \"{v}\">", n.tag_name().name()),
            _ => format!("<{}>", n.tag_name().name()),
        })
        .collect();
    names.reverse();
    let line = node.document().text_pos_at(node.range().start).row;
    format!("JSBSim file {}, line {line}: {}: {what}", path.display(), names.join(""))
}

fn child<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    node.children().find(|c| c.is_element() && c.tag_name().name() == name)
}

fn required<'a, 'i>(node: Node<'a, 'i>, name: &str, path: &Path, why: &str) -> Result<Node<'a, 'i>, String> {
    child(node, name).ok_or_else(|| at(path, node, &format!("no <{name}> element ({why}; none is assumed)")))
}

/// The element's number (its text, trimmed).
fn number(node: Node, path: &Path) -> Result<f64, String> {
    let text = node.text().unwrap_or("").trim();
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(at(path, node, &format!("\"{text}\" is not a finite number"))),
    }
}

/// The element's value in the base unit of its quantity (`factors`: accepted units and their
/// factors, the first the default when there is no `unit` attribute).
fn quantity(node: Node, path: &Path, factors: &[(&str, f64)]) -> Result<f64, String> {
    let v = number(node, path)?;
    let unit = node.attribute("unit").map(str::trim);
    let factor = match unit {
        None => factors[0].1,
        Some(u) => match factors.iter().find(|(n, _)| n.eq_ignore_ascii_case(u)) {
            Some((_, f)) => *f,
            None => {
                let names: Vec<&str> = factors.iter().map(|(n, _)| *n).collect();
                return Err(at(path, node, &format!("unit \"{u}\" is not one of {}", names.join(", "))));
            }
        },
    };
    Ok(v * factor)
}

const LENGTH_M: [(&str, f64); 5] = [("FT", M_PER_FT), ("M", 1.0), ("CM", 0.01), ("KM", 1000.0), ("IN", 0.0254)];
const ANGLE_RAD: [(&str, f64); 2] = [("RAD", 1.0), ("DEG", std::f64::consts::PI / 180.0)];
const WEIGHT_KG: [(&str, f64); 3] = [("LBS", KG_PER_LB), ("KG", 1.0), ("SLUG", KG_PER_SLUG)];

fn fgrotor(root: Node, path: &Path) -> Result<FgRotor, String> {
    if root.tag_name().name() != "rotor" {
        return Err(at(path, root, "not an FGRotor definition (its root element must be <rotor>)"));
    }
    let diameter_m = quantity(required(root, "diameter", path, "the rotor radius")?, path, &LENGTH_M)?;
    let blades_node = required(root, "numblades", path, "the number of blades")?;
    let blades = number(blades_node, path)?;
    if blades.fract() != 0.0 || !(1.0..=255.0).contains(&blades) {
        return Err(at(path, blades_node, &format!("{blades} is not a whole number of blades")));
    }
    let chord_m = quantity(required(root, "chord", path, "the blade chord, for the solidity")?, path, &LENGTH_M)?;
    let slope_node = required(root, "liftcurveslope", path, "the lift-curve slope")?;
    if let Some(u) = slope_node.attribute("unit") {
        return Err(at(
            path,
            slope_node,
            &format!(
                "unit \"{u}\": JSBSim reads the lift-curve slope without a unit (per rad; `Xunit=\"1/RAD\"` is a hint)"
            ),
        ));
    }
    let slope = number(slope_node, path)?;
    let twist_rad = quantity(required(root, "twist", path, "the blade twist")?, path, &ANGLE_RAD)?;
    let rpm_node = required(root, "nominalrpm", path, "the nominal rotor speed")?;
    let rpm = number(rpm_node, path)?;
    let radius_m = diameter_m / 2.0;
    let rotor = Rotor {
        radius_m: radius_m as f32,
        blades: blades as u8,
        solidity: (blades * chord_m / (std::f64::consts::PI * radius_m)) as f32,
        lift_slope_per_rad: slope as f32,
        twist_rad: twist_rad as f32,
        rotor_speed_rad_s: (rpm * 2.0 * std::f64::consts::PI / 60.0) as f32,
    };
    // A field out of range is named by its element, with the monitor's range in its units.
    if let Err(e) = rotor.validate() {
        use vrs_monitor::RotorField as F;
        let (element, node) = match e.field {
            F::RadiusM => ("diameter (as a radius, m)", root),
            F::Blades => ("numblades", blades_node),
            F::Solidity => ("chord (as the solidity N_b c / (π R))", root),
            F::LiftSlopePerRad => ("liftcurveslope (per rad)", slope_node),
            F::TwistRad => ("twist (rad)", root),
            F::RotorSpeedRadS => ("nominalrpm (as rad/s)", rpm_node),
        };
        return Err(at(path, node, &format!("{element}: {e}")));
    }
    let name = root.attribute("name").map(str::to_string).unwrap_or_else(|| stem(path));
    Ok(FgRotor { name, path: path.to_path_buf(), rotor })
}

fn stem(path: &Path) -> String {
    path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
}

/// A `<location>`'s x, y, z in m.
fn location(node: Node, path: &Path) -> Result<[f64; 3], String> {
    let factor = quantity_factor(node, path, &LENGTH_M, "IN")?;
    let mut out = [0.0; 3];
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        out[i] = number(required(node, axis, path, "a coordinate of the location")?, path)? * factor;
    }
    Ok(out)
}

/// The factor of a container's `unit` attribute (its children's numbers are in it).
fn quantity_factor(node: Node, path: &Path, factors: &[(&str, f64)], default: &str) -> Result<f64, String> {
    let u = node.attribute("unit").unwrap_or(default).trim();
    factors
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(u))
        .map(|(_, f)| *f)
        .ok_or_else(|| at(path, node, &format!("unit \"{u}\" is not a length JSBSim accepts here")))
}

fn aircraft(root: Node, path: &Path) -> Result<Aircraft, String> {
    if root.tag_name().name() != "fdm_config" {
        return Err(at(path, root, "not an aircraft definition (its root element must be <fdm_config>)"));
    }
    let mb = required(root, "mass_balance", path, "the aircraft's mass")?;
    let mut mass_kg = quantity(required(mb, "emptywt", path, "the empty weight")?, path, &WEIGHT_KG)?;
    let cg = mb
        .children()
        .find(|c| c.is_element() && c.tag_name().name() == "location" && c.attribute("name") == Some("CG"))
        .ok_or_else(|| at(path, mb, "no <location name=\"CG\"> element (the empty aircraft's CG)"))?;
    let cg_m = location(cg, path)?;
    for pm in mb.children().filter(|c| c.is_element() && c.tag_name().name() == "pointmass") {
        mass_kg += quantity(required(pm, "weight", path, "the point mass's weight")?, path, &WEIGHT_KG)?;
    }
    let prop = required(root, "propulsion", path, "the rotor, as a thruster")?;
    for tank in prop.children().filter(|c| c.is_element() && c.tag_name().name() == "tank") {
        if let Some(c) = child(tank, "contents") {
            mass_kg += quantity(c, path, &WEIGHT_KG)?;
        }
    }
    // The thrusters that are rotors, read from the aircraft's Engines directory.
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut best: Option<(FgRotor, [f64; 3])> = None;
    for engine in prop.children().filter(|c| c.is_element() && c.tag_name().name() == "engine") {
        let Some(thruster) = child(engine, "thruster") else { continue };
        let Some(file) = thruster.attribute("file") else { continue };
        let rotor_path = dir.join("Engines").join(format!("{file}.xml"));
        let Ok(text) = std::fs::read_to_string(&rotor_path) else {
            return Err(at(path, thruster, &format!("cannot read its file {}", rotor_path.display())));
        };
        let doc = parse(&text, &rotor_path)?;
        if doc.root_element().tag_name().name() != "rotor" {
            continue;
        }
        let r = fgrotor(doc.root_element(), &rotor_path)?;
        let hub = location(required(thruster, "location", path, "the hub's location")?, path)?;
        if best.as_ref().is_none_or(|(b, _)| r.rotor.radius_m > b.rotor.radius_m) {
            best = Some((r, hub));
        }
    }
    let (main_rotor, hub_m) =
        best.ok_or_else(|| at(path, prop, "no <engine> has a <thruster> whose file is an FGRotor (<rotor>)"))?;
    Ok(Aircraft { name: stem(path), path: path.to_path_buf(), mass_kg, main_rotor, hub_m, cg_m })
}

/// The aircraft that uses rotor `r` in JSBSim's layout: `r` is `AIRCRAFT/Engines/ROTOR.xml`
/// and one `AIRCRAFT/*.xml` aircraft file has a thruster `file="ROTOR"`. None when the layout
/// shows none; an error when that aircraft file is itself faulty.
fn aircraft_using(r: &FgRotor) -> Result<Option<Aircraft>, String> {
    let Some(engines) = r.path.parent() else { return Ok(None) };
    if engines.file_name().is_none_or(|n| n != "Engines") {
        return Ok(None);
    }
    let Some(dir) = engines.parent() else { return Ok(None) };
    let Ok(entries) = std::fs::read_dir(dir) else { return Ok(None) };
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("xml")))
        .collect();
    files.sort();
    let want = stem(&r.path);
    for f in files {
        let Ok(text) = std::fs::read_to_string(&f) else { continue };
        let Ok(doc) = roxmltree::Document::parse(&text) else { continue };
        let root = doc.root_element();
        if root.tag_name().name() != "fdm_config" {
            continue;
        }
        let uses = root.descendants().any(|n| n.has_tag_name("thruster") && n.attribute("file") == Some(want.as_str()));
        if uses {
            let a = aircraft(root, &f)?;
            if a.main_rotor.path == r.path {
                return Ok(Some(a));
            }
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    const AH1S_ROTOR: &str = r#"<?xml version="1.0"?>
<rotor name="ah1s_rotor">
  <diameter  unit="FT"> 44.0 </diameter>
  <numblades> 2 </numblades>
  <nominalrpm> 324.0 </nominalrpm>
  <chord unit="FT"> 2.25 </chord>
  <liftcurveslope> 6.0 </liftcurveslope>
  <twist> -0.175 </twist>
  <inflowlag> 0.09 </inflowlag>
</rotor>"#;

    fn rotor_of(text: &str) -> Result<FgRotor, String> {
        let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
        fgrotor(doc.root_element(), Path::new("r.xml"))
    }

    #[test]
    fn the_mapping_in_closed_form() {
        let r = rotor_of(AH1S_ROTOR).unwrap().rotor;
        // 44 ft diameter: R = 22 × 0.3048 m; σ = 2 c / (π R) with c = 2.25 ft; 324 rpm.
        assert_eq!(r.radius_m, (22.0 * 0.3048f64) as f32);
        assert_eq!(r.solidity, (2.0 * 2.25 / (std::f64::consts::PI * 22.0)) as f32);
        assert_eq!(r.rotor_speed_rad_s, (324.0 * std::f64::consts::PI / 30.0) as f32);
        assert_eq!((r.blades, r.lift_slope_per_rad, r.twist_rad), (2, 6.0, -0.175));
        // Units as stated: the same rotor in metres and degrees maps to the same values
        // (to the f32 rounding of the converted inputs: one ulp).
        let m = AH1S_ROTOR
            .replace(r#"unit="FT"> 44.0"#, r#"unit="M"> 13.4112"#)
            .replace("<twist> -0.175", r#"<twist unit="DEG"> -10.026761"#);
        let rm = rotor_of(&m).unwrap().rotor;
        assert!((rm.radius_m - r.radius_m).abs() <= f32::EPSILON * r.radius_m);
        assert!((rm.twist_rad - r.twist_rad).abs() <= 1e-7, "{} vs {}", rm.twist_rad, r.twist_rad);
    }

    #[test]
    fn what_cannot_be_mapped_is_named() {
        let missing = rotor_of(&AH1S_ROTOR.replace("<chord unit=\"FT\"> 2.25 </chord>", "")).unwrap_err();
        assert!(missing.contains("<rotor \"ah1s_rotor\">") || missing.contains("<rotor>"), "{missing}");
        assert!(missing.contains("no <chord> element"), "{missing}");
        let unit = rotor_of(&AH1S_ROTOR.replace("unit=\"FT\"> 2.25", "unit=\"YD\"> 2.25")).unwrap_err();
        assert!(unit.contains("<chord>") && unit.contains("\"YD\"") && unit.contains("FT, M, CM, KM, IN"), "{unit}");
        let text = rotor_of(&AH1S_ROTOR.replace("<numblades> 2 ", "<numblades> two ")).unwrap_err();
        assert!(text.contains("<numblades>") && text.contains("\"two\""), "{text}");
        let half = rotor_of(&AH1S_ROTOR.replace("<numblades> 2 ", "<numblades> 2.5 ")).unwrap_err();
        assert!(half.contains("<numblades>") && half.contains("whole number"), "{half}");
        let range = rotor_of(&AH1S_ROTOR.replace("<liftcurveslope> 6.0", "<liftcurveslope> 60.0")).unwrap_err();
        assert!(range.contains("liftcurveslope") && range.contains("accepted range"), "{range}");
        let xml = rotor_of(&AH1S_ROTOR.replace("</chord>", "</chrd>")).unwrap_err();
        assert!(xml.contains("chord") && xml.contains("chrd"), "{xml}");
    }
}
