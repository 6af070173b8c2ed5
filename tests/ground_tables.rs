//! Boundary tables generated on the ground (issue #15): the CRC, the checks `from_tables`
//! makes, and the boundary interpolated across C_T against one computed directly at that C_T.

use std::sync::OnceLock;
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::monitor::{BoundaryTables, ConfigError, Inputs, MonitorConfig, TablesError, Thrust, G};
use vrs_monitor::rotor::Rotor;
use vrs_monitor::stability::boundary::RegionTable;
use vrs_monitor::support::crc::Crc32;
use vrs_monitor::RvmMonitor;

/// The Dauphin's tables over `MonitorConfig::DAUPHIN`'s C_T range, computed once.
fn dauphin() -> &'static BoundaryTables {
    static T: OnceLock<BoundaryTables> = OnceLock::new();
    T.get_or_init(|| {
        let c = MonitorConfig::DAUPHIN;
        BoundaryTables::compute(&c.rotor, RvmConstants::CALIBRATED, c.ct_range()).expect("valid constants")
    })
}

fn leak(t: BoundaryTables) -> &'static BoundaryTables {
    Box::leak(Box::new(t))
}

/// The CRC-32 check value published with the algorithm (IEEE 802.3 / zlib): "123456789" →
/// 0xCBF43926; and the empty string → 0.
#[test]
fn crc32_check_value() {
    let mut c = Crc32::new();
    c.update(b"123456789");
    assert_eq!(c.finish(), 0xCBF4_3926);
    assert_eq!(Crc32::new().finish(), 0);
}

#[test]
fn generated_tables_are_accepted() {
    let m = RvmMonitor::from_tables(MonitorConfig::DAUPHIN, dauphin());
    assert!(m.is_ok(), "{m:?}");
}

/// A corrupted or mismatched table is refused with a typed error (each case with a valid CRC
/// but the one fault, so the check that refuses it is the one named).
#[test]
fn corrupted_or_mismatched_tables_are_refused() {
    let good = *dauphin();
    let cfg = MonitorConfig::DAUPHIN;
    let refuse = |t: BoundaryTables| RvmMonitor::from_tables(cfg, leak(t)).map(|_| ()).unwrap_err();

    let mut t = good;
    t.warning[3].eta_entry[2] += 1e-3; // one value changed, CRC not updated
    assert!(matches!(refuse(t), ConfigError::Tables(TablesError::Crc { stored, .. }) if stored == good.crc32));

    let mut t = good;
    t.crc32 ^= 1;
    assert!(matches!(refuse(t), ConfigError::Tables(TablesError::Crc { .. })));

    let mut t = good;
    t.rotor = Rotor { radius_m: 5.5, ..t.rotor };
    t.crc32 = t.checksum();
    assert_eq!(refuse(t), ConfigError::Tables(TablesError::RotorMismatch));

    let mut t = good;
    t.constants = RvmConstants::PAPER;
    t.crc32 = t.checksum();
    assert_eq!(refuse(t), ConfigError::Tables(TablesError::ModelMismatch));

    let mut t = good;
    t.ct[7] *= 0.9; // the span no longer reaches the heaviest, thinnest-air C_T
    t.crc32 = t.checksum();
    assert!(matches!(refuse(t), ConfigError::Tables(TablesError::CtRange { .. })));

    let mut t = good;
    t.ct.swap(2, 3);
    t.crc32 = t.checksum();
    assert_eq!(refuse(t), ConfigError::Tables(TablesError::Malformed));

    let mut t = good;
    t.caution[0].eta_exit[5] = f32::NAN;
    t.crc32 = t.checksum();
    assert_eq!(refuse(t), ConfigError::Tables(TablesError::Malformed));

    // A comparison model cannot use RVM tables.
    let c = MonitorConfig { model: vrs_monitor::inflow::models::Model::Young, ..cfg };
    assert_eq!(
        RvmMonitor::from_tables(c, dauphin()).map(|_| ()).unwrap_err(),
        ConfigError::Tables(TablesError::ModelMismatch)
    );
}

/// The largest |Δη| of entry and exit between two tables at μ̄ = 0, 0.02, … up to 0.02 short
/// of the smaller closing μ̄ (near a closure the interval shrinks to a point and its η moves
/// fast with μ̄; the closing μ̄ is compared separately).
fn worst_eta(a: &RegionTable, b: &RegionTable) -> f32 {
    let end = a.mu_bar_max.min(b.mu_bar_max) - 0.02;
    let mut worst = 0.0f32;
    for i in 0..=200 {
        let mu = 0.02 * i as f32;
        if mu > end {
            break;
        }
        if let (Some((e1, x1)), Some((e2, x2))) = (a.interval(mu), b.interval(mu)) {
            worst = worst.max((e1 - e2).abs()).max((x1 - x2).abs());
        }
    }
    worst
}

/// The boundary at a heavy and a light Dauphin and in thin air, interpolated from the tables,
/// against the boundary computed directly at that C_T: within 0.01 in η (the figure:
/// about 0.12 m/s of descent rate, a tenth of the 1 m/s the weight moves the entry by), and
/// the closing μ̄ within 0.02.
#[test]
fn interpolated_boundary_matches_a_direct_one() {
    let t = dauphin();
    let r = Rotor::DAUPHIN;
    let model = |rings| {
        RingVortexModel::new(RvmConfig { constants: RvmConstants::CALIBRATED, rings, blades: r.blades }).unwrap()
    };
    let (m2, m3) = (model(2), model(3));
    let sigma_a = r.disk().sigma_a;
    for (mass, rho) in [(2500.0f32, 1.225f32), (5250.0, 1.225), (3500.0, 0.9)] {
        let ct = r.thrust_coefficient(mass * G, rho, r.rotor_speed_rad_s);
        let (at, outside) = t.at(ct);
        assert!(!outside, "C_T {ct} inside the span");
        let w = RegionTable::compute(&m2, sigma_a, ct);
        let mut c = RegionTable::compute(&m3, sigma_a, ct);
        c.enclose(&w);
        for (name, got, want) in [("Warning", &at.warning, &w), ("Caution", &at.caution, &c)] {
            let d = worst_eta(got, want);
            println!(
                "{mass} kg, {rho} kg/m³ (C_T {ct:.5}): {name} |Δη| {d:.4}, closes {:.3} vs {:.3}",
                got.mu_bar_max, want.mu_bar_max
            );
            assert!(d < 0.01, "{mass} kg, {rho} kg/m³: {name} |Δη| = {d}");
            assert!(
                (got.mu_bar_max - want.mu_bar_max).abs() < 0.02,
                "{name} closes {} vs {}",
                got.mu_bar_max,
                want.mu_bar_max
            );
        }
    }
}

/// The monitor with ground tables judges a heavy aircraft against the heavy aircraft's
/// boundary: at 5250 kg, a descent between the nominal (3500 kg) Caution entry and the heavy
/// one is Clear for the heavy aircraft, and flagged outside the span only beyond it.
#[test]
fn the_verdict_follows_the_weight() {
    let cfg = MonitorConfig::DAUPHIN;
    let mut ground = RvmMonitor::from_tables(cfg, dauphin()).unwrap();
    let r = cfg.rotor;
    let heavy = 5250.0f32;
    let ct = r.thrust_coefficient(heavy * G, 1.225, r.rotor_speed_rad_s);
    let v_h = r.hover_induced_velocity_m_s(heavy * G, 1.225);
    let (tables, _) = ground.boundaries_at(ct);
    let nominal = ground.boundaries();
    let entry_heavy = tables.caution.interval(0.0).unwrap().0;
    let entry_nominal = nominal.caution.interval(0.0).unwrap().0;
    assert!(entry_heavy < entry_nominal - 0.02, "heavier: entry lower ({entry_heavy} vs {entry_nominal})");
    // Halfway between the two entries, steady.
    let eta = 0.5 * (entry_heavy + entry_nominal);
    let inputs = Inputs {
        vx_m_s: 0.0,
        vz_m_s: eta * v_h,
        thrust: Thrust::Weight { mass_kg: heavy, load_factor: 1.0 },
        density_kg_m3: 1.225,
        rotor_speed_rad_s: r.rotor_speed_rad_s,
    };
    let mut out = ground.update(0.02, &inputs);
    for _ in 0..50 {
        out = ground.update(0.02, &inputs);
    }
    assert_eq!(out.raw_level, vrs_monitor::AlertLevel::Clear, "{out:?}");
    assert!(!out.input_flags.contains(vrs_monitor::monitor::InputFlags::CT_OUTSIDE_TABLES));
    // Beyond the envelope (9000 kg pulling 2.5 g: C_T 0.043 against the span's 0.031): flagged.
    let o = ground.update(0.02, &Inputs { thrust: Thrust::Weight { mass_kg: 9000.0, load_factor: 2.5 }, ..inputs });
    assert!(o.input_flags.contains(vrs_monitor::monitor::InputFlags::CT_OUTSIDE_TABLES));
}
