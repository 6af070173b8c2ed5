//! The flat schema every interface carries (`vrs_monitor::schema`, docs/monitor.md "One
//! schema"; REQ-CA-2): the values of an update are its fields in `OUTPUTS`' order, a missing
//! value is NaN, the level codes and names and the thrust-source codes go both ways, and a
//! status prints as its flags' names.

mod monitors;

use vrs_monitor::schema::{Kind, Value, OUTPUTS, THRUST_MEASURED, THRUST_WEIGHT};
use vrs_monitor::{AlertLevel, Inputs, Status, Thrust};

fn sample(vx_m_s: f32, vz_m_s: f32) -> Inputs {
    Inputs {
        vx_m_s,
        vz_m_s,
        thrust: Thrust::Weight { mass_kg: 3500.0, load_factor: 1.0 },
        density_kg_m3: 1.225,
        rotor_speed_rad_s: 36.65,
    }
}

#[test]
fn the_values_are_the_fields_in_the_schemas_order() {
    let mut m = monitors::dauphin();
    // Inside the Warning region (margins present), then an unusable sample (no values).
    let o = monitors::warm_up(&mut m, 0.02, &sample(0.0, -8.0));
    let v = o.values();
    assert_eq!(v.len(), OUTPUTS.len());
    // Each value's variant is its field's kind.
    for (value, field) in v.iter().zip(OUTPUTS.iter()) {
        let kind = match value {
            Value::Level(_) => Kind::Level,
            Value::Real(_) => Kind::Real,
            Value::Bool(_) => Kind::Bool,
            Value::Flags(_) => Kind::Flags,
        };
        assert_eq!(kind, field.kind, "{}", field.name);
    }
    let by_name = |name: &str| {
        let i = OUTPUTS.iter().position(|f| f.name == name).unwrap_or_else(|| panic!("no output {name}"));
        v[i]
    };
    assert_eq!(by_name("level"), Value::Level(AlertLevel::Warning.code()));
    assert_eq!(by_name("eta").to_f64(), f64::from(o.eta));
    assert_eq!(by_name("input_flags").to_f64(), f64::from(o.input_flags.bits()));
    let margin = o.criteria.warning.descent_margin_m_s.expect("inside the Warning region");
    assert_eq!(by_name("descent_margin_warning_m_s").to_f64(), f64::from(margin));
    assert_eq!(by_name("inside_warning").to_f64(), 1.0);
    let bad = m.update(0.02, &sample(f32::NAN, -8.0));
    let v = bad.values();
    let i = OUTPUTS.iter().position(|f| f.name == "descent_margin_warning_m_s").expect("listed");
    assert!(v[i].to_f64().is_nan(), "a missing margin is NaN: {:?}", v[i]);
}

#[test]
fn level_codes_and_names_go_both_ways() {
    for (code, name) in [(0u8, "clear"), (1, "caution"), (2, "warning"), (3, "invalid")] {
        let level = AlertLevel::from_code(code).expect("a level code");
        assert_eq!((level.code(), level.name()), (code, name));
    }
    assert_eq!(AlertLevel::from_code(4), None);
}

#[test]
fn thrust_source_codes_go_both_ways() {
    for t in [Thrust::Newtons(34_000.0), Thrust::Weight { mass_kg: 3500.0, load_factor: 1.2 }] {
        let (source, thrust_n, mass_kg, load_factor) = t.to_source();
        assert_eq!(Thrust::from_source(source, thrust_n, mass_kg, load_factor), t);
    }
    assert_eq!(Thrust::Newtons(1.0).to_source().0, THRUST_MEASURED);
    assert_eq!(Thrust::Weight { mass_kg: 1.0, load_factor: 1.0 }.to_source().0, THRUST_WEIGHT);
    assert_eq!(Thrust::from_source(7, 1.0, 1.0, 1.0), Thrust::Unknown);
    assert_eq!(Thrust::Unknown.to_source().0, 0);
}

#[test]
fn a_status_prints_as_its_flags() {
    assert_eq!(Status::empty().to_string(), "ok");
    let s = Status::TRACKING | Status::STALE;
    let text = s.to_string();
    assert!(text.contains("tracking") && text.contains("stale") && text.contains('|'), "{text}");
}
