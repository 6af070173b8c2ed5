//! Boundary tables generated on the ground: their layout and CRC against the documented words
//! and an independent CRC implementation (the `crc` crate), the checks `Monitor::new` makes
//! (every single-byte corruption refused; each fault with a valid CRC refused by name), and
//! the boundary interpolated across C_T against one computed directly at that C_T.

use vrs_monitor::inflow::params::RvmConfig;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::stability::boundary::RegionTable;
use vrs_monitor::support::crc::Crc32;
use vrs_monitor::{
    BoundaryTables, ConfigError, InputFlags, Inputs, Monitor, MonitorConfig, ParamField, Rotor, RotorField,
    RvmConstants, TablesError, Thrust, G, TABLE_WORDS,
};

mod monitors;
mod report;

/// The Dauphin's tables over `MonitorConfig::DAUPHIN`'s C_T range, computed once.
fn dauphin() -> &'static BoundaryTables {
    monitors::tables(&MonitorConfig::DAUPHIN)
}

/// CRC-32 (IEEE) of every word but the last, as little-endian bytes, by the `crc` crate.
fn independent_crc(words: &[u32; TABLE_WORDS]) -> u32 {
    let crc = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);
    let mut d = crc.digest();
    for w in &words[..TABLE_WORDS - 1] {
        d.update(&w.to_le_bytes());
    }
    d.finalize()
}

/// A node word of (η_entry, η_exit): two 16-bit counts of 1/8192.
fn node(entry: f32, exit: f32) -> u32 {
    ((entry * 8192.0) as i16 as u16 as u32) | (((exit * 8192.0) as i16 as u16 as u32) << 16)
}

/// The tables with `edit` applied to their words and the CRC made valid again.
fn edited(edit: impl FnOnce(&mut [u32; TABLE_WORDS])) -> &'static BoundaryTables {
    let mut w = dauphin().words();
    edit(&mut w);
    w[TABLE_WORDS - 1] = independent_crc(&w);
    Box::leak(Box::new(BoundaryTables::from_words(w)))
}

fn refuse(t: &'static BoundaryTables) -> ConfigError {
    Monitor::new(MonitorConfig::DAUPHIN, t).map(|_| ()).unwrap_err()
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

/// The words are those the layout documents (vrs_monitor's `BoundaryTables`): the header, the
/// Dauphin's rotor and the calibrated constants as f32 bits, the C_T nodes uniform in
/// sqrt(C_T) between the configuration's range (its ends exactly), and the CRC the `crc` crate
/// computes; `from_words` reads back the same tables.
#[test]
fn the_layout_is_the_documented_one() {
    let t = dauphin();
    let w = t.words();
    assert_eq!(w[..4], [u32::from_le_bytes(*b"VRSB"), 3, 16, 12]);
    let r = Rotor::DAUPHIN;
    let rotor =
        [r.radius_m.to_bits(), 4, r.solidity.to_bits(), 5.73f32.to_bits(), r.twist_rad.to_bits(), 36.65f32.to_bits()];
    assert_eq!(w[4..10], rotor);
    let k = RvmConstants::CALIBRATED;
    let constants = [
        k.k_gamma,
        k.nu_peak,
        k.eta_peak,
        k.core_radius,
        k.spacing_factor,
        k.axial_strength,
        k.in_plane_age_offset,
        k.in_plane_transport,
    ];
    assert_eq!(w[10..18], constants.map(f32::to_bits));
    let (lo, hi) = MonitorConfig::DAUPHIN.ct_range();
    assert_eq!((f32::from_bits(w[18]), f32::from_bits(w[33])), (lo, hi));
    for k in 1..15 {
        let s = f64::from(lo).sqrt() + (f64::from(hi).sqrt() - f64::from(lo).sqrt()) * k as f64 / 15.0;
        let got = f64::from(f32::from_bits(w[18 + k]));
        // f32 arithmetic in sqrt, the lerp and the square: a few ulps (1e-6 relative).
        assert!((got - s * s).abs() <= 1e-6 * s * s, "node {k}: {got} vs {}", s * s);
    }
    // After the 2 × 16 RVM region tables of 14 words: Johnson 2005's region, closing at V_xM =
    // 0.95 with flags "closes", its axial node at the published points −0.45 and −1.5 (to the
    // nearest 1/8192), its last node the midpoint −0.975.
    let j = 34 + 2 * 16 * 14;
    assert_eq!(TABLE_WORDS, j + 14 + 1);
    assert_eq!((f32::from_bits(w[j]), w[j + 1]), (0.95, 1));
    assert_eq!(w[j + 2], node(-0.45, -1.5));
    assert_eq!(w[j + 13], node(-0.975, -0.975));
    assert_eq!(t.johnson_2005(), vrs_monitor::monitor::boundaries::johnson_2005_region());
    assert_eq!(w[TABLE_WORDS - 1], independent_crc(&w));
    assert_eq!(t.stored_crc32(), t.checksum());
    assert_eq!(BoundaryTables::from_words(w), *t);
}

/// Every single-byte corruption of the Dauphin's tables — each byte inverted, and each of its
/// eight bits flipped, one at a time — is refused with a tables error (CRC-32 detects every
/// burst of up to 32 bits; a flipped magic, layout or CRC word is refused by its own check).
#[test]
fn every_single_byte_corruption_is_refused() {
    let good = dauphin().words();
    let (mut tried, mut refused) = (0usize, 0usize);
    for byte in 0..4 * TABLE_WORDS {
        for mask in [0xFFu32, 1, 2, 4, 8, 16, 32, 64, 128] {
            let mut w = good;
            w[byte / 4] ^= mask << (8 * (byte % 4));
            let t = BoundaryTables::from_words(w);
            tried += 1;
            match Monitor::new(MonitorConfig::DAUPHIN, &t) {
                Err(ConfigError::Tables(_)) => refused += 1,
                other => panic!("byte {byte} ^ {mask:#04x}: {:?}", other.map(|_| ())),
            }
        }
    }
    assert_eq!((tried, refused), (9 * 4 * TABLE_WORDS, 9 * 4 * TABLE_WORDS));
    report::report("ground_tables", &format!("{refused} of {tried} single-byte corruptions refused"));
}

/// A fault with a valid CRC is refused by the check it breaks, naming the word where the
/// words are malformed.
#[test]
fn faults_with_a_valid_crc_are_refused_by_name() {
    let good = *dauphin();
    assert!(Monitor::new(MonitorConfig::DAUPHIN, dauphin()).is_ok());
    let t = |e: fn(&mut [u32; TABLE_WORDS])| refuse(edited(e));
    assert!(matches!(t(|w| w[0] = 0), ConfigError::Tables(TablesError::Magic { found: 0 })));
    assert!(matches!(t(|w| w[1] = 2), ConfigError::Tables(TablesError::Layout { version: 2, .. })));
    assert!(matches!(t(|w| w[3] = 11), ConfigError::Tables(TablesError::Layout { mu_nodes: 11, .. })));
    let mut w = good.words();
    w[40] ^= 1;
    assert!(matches!(refuse(Box::leak(Box::new(BoundaryTables::from_words(w)))),
        ConfigError::Tables(TablesError::Crc { stored, .. }) if stored == good.stored_crc32()));
    let malformed = |word: u16| ConfigError::Tables(TablesError::Malformed { word });
    assert_eq!(t(|w| w[4] = 0.05f32.to_bits()), malformed(4)); // radius below 0.1 m
    assert_eq!(t(|w| w[5] = 256), malformed(5)); // blades
    assert_eq!(t(|w| w[10] = 2.0f32.to_bits()), malformed(10)); // k_gamma
    assert_eq!(t(|w| w.swap(20, 21)), malformed(21)); // C_T not ascending
    assert_eq!(t(|w| w[19] = f32::NAN.to_bits()), malformed(19));
    // Region words: the Warning table at C_T node 0 starts at word 34: μ̄_max, flags, then per
    // μ̄ node (η_entry, η_exit) as two 16-bit counts of 1/8192.
    assert_eq!(t(|w| w[35] = 4), malformed(35)); // a flag bit that does not exist
    assert_eq!(t(|w| w[36] = node(0.9, -1.0)), malformed(36)); // η_entry above the search's top (0.5)
    assert_eq!(t(|w| w[36] = node(-0.5, -3.5)), malformed(36)); // η_exit below its bottom (−3)
    assert_eq!(t(|w| w[36] = node(-1.0, -0.5)), malformed(36)); // η_exit above η_entry
    assert_eq!(t(|w| w[34] = 0), malformed(34)); // a region with no μ̄ extent
    assert_eq!(t(|w| w[34] = f32::NAN.to_bits()), malformed(34));
    assert_eq!(t(|w| w[35] = 3), malformed(34)); // "no region" with nonzero words
                                                 // Johnson 2005's region (words 482–495) is checked as the RVM's are.
    assert_eq!(t(|w| w[483] = 4), malformed(483));
    assert_eq!(t(|w| w[484] = node(-1.0, -0.5)), malformed(484));
    assert_eq!(t(|w| w[482] = 0), malformed(482));
    let r = Rotor::DAUPHIN;
    assert_eq!(
        t(|w| w[4] = 5.5f32.to_bits()), // a valid radius, another rotor's
        ConfigError::Tables(TablesError::RotorMismatch { field: RotorField::RadiusM, tables: 5.5, config: r.radius_m })
    );
    let k = RvmConstants::CALIBRATED;
    assert_eq!(
        t(|w| w[11] = 2.5f32.to_bits()),
        ConfigError::Tables(TablesError::ModelMismatch { field: ParamField::NuPeak, tables: 2.5, config: k.nu_peak })
    );
    assert!(matches!(
        t(|w| w[33] = (f32::from_bits(w[33]) * 0.99).to_bits()), // the span no longer covers the envelope
        ConfigError::Tables(TablesError::CtRange { .. })
    ));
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
/// against the boundary computed directly at that C_T: within 0.01 in η (about 0.12 m/s of
/// descent rate, a tenth of the 1 m/s the weight moves the entry by), and the closing μ̄
/// within 0.02.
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
            report::report(
                "ground_tables",
                &format!(
                    "{mass} kg, {rho} kg/m³ (C_T {ct:.5}): {name} |Δη| {d:.4}, closes {:.3} vs {:.3}",
                    got.mu_bar_max, want.mu_bar_max
                ),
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

/// The monitor judges a heavy aircraft against the heavy aircraft's boundary: at 5250 kg, a
/// descent between the nominal (3500 kg) Caution entry and the heavy one is Clear for the
/// heavy aircraft, and flagged outside the span only beyond it.
#[test]
fn the_verdict_follows_the_weight() {
    let cfg = MonitorConfig::DAUPHIN;
    let mut ground = monitors::dauphin();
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
    assert!(!out.input_flags.contains(InputFlags::CT_OUTSIDE_TABLES));
    // Beyond the envelope (9000 kg pulling 2.5 g: C_T 0.043 against the span's 0.031): flagged.
    let o = ground.update(0.02, &Inputs { thrust: Thrust::Weight { mass_kg: 9000.0, load_factor: 2.5 }, ..inputs });
    assert!(o.input_flags.contains(InputFlags::CT_OUTSIDE_TABLES));
}

/// Tables for another rotor are refused naming the first field that differs with both values,
/// even one ulp of twist (a twist typed as degrees × π / 180 in another order of operations
/// lands an ulp away); the tables' own rotor and constants are what `rotor()` and
/// `constants()` give, and a configuration made of them is accepted.
#[test]
fn a_mismatched_rotor_is_named_with_both_values() {
    let t = dauphin();
    let twist = f32::from_bits(Rotor::DAUPHIN.twist_rad.to_bits() + 1); // one ulp more negative
    let config = MonitorConfig { rotor: Rotor { twist_rad: twist, ..Rotor::DAUPHIN }, ..MonitorConfig::DAUPHIN };
    let e = Monitor::new(config, t).map(|_| ()).unwrap_err();
    assert_eq!(
        e,
        ConfigError::Tables(TablesError::RotorMismatch {
            field: RotorField::TwistRad,
            tables: Rotor::DAUPHIN.twist_rad,
            config: twist
        })
    );
    let text = e.to_string();
    assert!(text.contains("twist_rad is -0.17802359 in the tables, -0.1780236 in the configuration"), "{text}");
    let fixed = MonitorConfig { rotor: t.rotor(), constants: t.constants(), ..config };
    assert!(Monitor::new(fixed, t).is_ok());
}
