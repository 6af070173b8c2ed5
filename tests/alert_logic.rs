//! The alert logic ([`vrs_monitor::monitor::alert`]) against its documented rules, on random sequences
//! of raw levels (alternations, runs, isolated and long unusable stretches) and time steps
//! (valid, zero, NaN, infinite). The reference below restates the rules sample by sample:
//! at each sample it recomputes each threshold's evidence from the history since that
//! threshold last changed (or the state became known), in integer microseconds, so it shares
//! no state machine with the code under test.

use proptest::prelude::*;
use vrs_monitor::monitor::alert::{AlertLevel, AlertLogic, Hysteresis};

/// Whole microseconds of a valid dt (rule 2).
fn micros(s: f32) -> i64 {
    (f64::from(s) * 1e6).round() as i64
}

fn valid_dt(dt: f32) -> bool {
    (1.0e-6..=10.0).contains(&dt)
}

/// The level the rules show at each sample, and whether it is a hold.
fn reference(h: &Hysteresis, seq: &[(f32, Option<AlertLevel>)]) -> Vec<(AlertLevel, bool)> {
    let (entry, exit, hold) = (micros(h.entry_s), micros(h.exit_s), micros(h.invalid_hold_s));
    // Time of each sample (µs since the first), and whether a clock existed then (rule 3).
    let mut t = Vec::new();
    let (mut now, mut period) = (0i64, 0i64);
    let mut clock = Vec::new();
    for &(dt, _) in seq {
        if valid_dt(dt) {
            period = micros(dt);
        }
        now += period;
        t.push(now);
        clock.push(period > 0);
    }
    let above = |l: AlertLevel, k: usize| if k == 0 { l != AlertLevel::Clear } else { l == AlertLevel::Warning };
    let mut out = Vec::new();
    // Shown state of both thresholds, None when unknown; per threshold the first sample after
    // it last changed or became known.
    let mut shown: Option<[bool; 2]> = None;
    let mut since = [0usize; 2];
    let mut last_usable: Option<usize> = None;
    // The known state's first usable sample (rule 5's warm-up runs from it).
    let mut start = 0usize;
    // Rule 2: the evidence for the state not shown (`a`) at sample n, from the history since
    // `from`: a run starts at 0 at a usable sample in `a`, grows by each later sample's dt in
    // `a` or unusable, shrinks by each in the shown state and ends at zero.
    let evidence = |k: usize, a: bool, from: usize, n: usize| -> Option<i64> {
        let mut e: Option<i64> = None;
        for i in from..=n {
            let dt = if i == 0 { 0 } else { t[i] - t[i - 1] };
            e = match seq[i].1 {
                Some(l) if above(l, k) == a => Some(e.map_or(0, |e| e + dt)),
                Some(_) => e.filter(|&e| e > dt).map(|e| e - dt),
                None => e.map(|e| e + dt),
            };
        }
        e
    };
    for (n, &(_, raw)) in seq.iter().enumerate() {
        match raw {
            Some(l) => {
                // Rule 5: from nothing, both thresholds down and this sample's level starting
                // its run; the warm-up runs `entry` from here.
                if shown.is_none() {
                    shown = Some([false; 2]);
                    since = [n; 2];
                    start = n;
                }
                let warming = t[n] - t[start] < entry;
                let s = shown.as_mut().expect("known");
                // Warning first; Caution does not lower while Warning is shown (rule 1).
                for k in [1, 0] {
                    let a = above(l, k);
                    if a == s[k] {
                        continue;
                    }
                    let wait = if a { entry } else { exit };
                    let blocked = k == 0 && !a && s[1];
                    let at_once = !clock[n] && !warming;
                    if (at_once || evidence(k, a, since[k], n).is_some_and(|e| e >= wait)) && !blocked {
                        s[k] = a;
                        since[k] = n + 1;
                    }
                }
                if s[1] && !s[0] {
                    s[0] = true;
                    since[0] = n + 1;
                }
                last_usable = Some(n);
                let s = *s;
                out.push((
                    if s[1] {
                        AlertLevel::Warning
                    } else if s[0] {
                        AlertLevel::Caution
                    } else if warming {
                        AlertLevel::Invalid
                    } else {
                        AlertLevel::Clear
                    },
                    false,
                ));
            }
            None => {
                let idle = last_usable.map(|u| t[n] - t[u]);
                if !clock[n] || idle.is_none_or(|s| s > hold) {
                    shown = None;
                }
                out.push(match shown {
                    Some([_, true]) => (AlertLevel::Warning, true),
                    Some([true, _]) => (AlertLevel::Caution, true),
                    _ => (AlertLevel::Invalid, false),
                });
                if shown.is_none() {
                    // A run cannot reach back past a forgotten state.
                    since = [n + 1; 2];
                }
            }
        }
    }
    out
}

fn raw_level() -> impl Strategy<Value = Option<AlertLevel>> {
    prop_oneof![
        3 => Just(Some(AlertLevel::Clear)),
        3 => Just(Some(AlertLevel::Caution)),
        3 => Just(Some(AlertLevel::Warning)),
        1 => Just(None),
    ]
}

/// Raw levels in runs (so that waits are reached) and alternations (so that they are not).
fn raw_sequence() -> impl Strategy<Value = Vec<Option<AlertLevel>>> {
    proptest::collection::vec((raw_level(), raw_level(), 1usize..40, any::<bool>()), 1..12).prop_map(|parts| {
        let mut v = Vec::new();
        for (a, b, n, alternate) in parts {
            for i in 0..n {
                v.push(if alternate && i % 2 == 1 { b } else { a });
            }
        }
        v
    })
}

fn time_step() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => Just(0.02f32),
        2 => Just(0.1f32),
        1 => Just(0.3f32),
        1 => 1.0e-6f32..10.0,
        1 => Just(0.0f32),
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(-0.02f32),
    ]
}

fn hysteresis() -> impl Strategy<Value = Hysteresis> {
    (
        prop_oneof![Just(0.0f32), Just(0.1), Just(1.0), 0.0f32..3.0],
        prop_oneof![Just(0.0f32), Just(0.2), Just(2.0), 0.0f32..3.0],
        prop_oneof![Just(0.0f32), Just(0.05), Just(1.0), 0.0f32..2.0],
    )
        .prop_map(|(entry_s, exit_s, invalid_hold_s)| Hysteresis { entry_s, exit_s, invalid_hold_s })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]
    /// The level shown at every sample is the one the rules give: a threshold whose new state
    /// has persisted its time is shown at that sample (never later), none is shown before its
    /// time, an unusable sample is never Clear, and no hold outlives `invalid_hold_s`.
    #[test]
    fn alert_logic_follows_the_documented_rules(
        h in hysteresis(),
        raws in raw_sequence(),
        dts in proptest::collection::vec(time_step(), 1..400),
    ) {
        let seq: Vec<(f32, Option<AlertLevel>)> =
            raws.iter().enumerate().map(|(i, r)| (dts[i % dts.len()], *r)).collect();
        let want = reference(&h, &seq);
        let mut logic = AlertLogic::new(&h);
        let mut since_usable = 0i64;
        let mut period = 0i64;
        for (n, (&(dt, raw), &(level, holding))) in seq.iter().zip(&want).enumerate() {
            let got = logic.step(valid_dt(dt).then_some(dt), raw);
            prop_assert_eq!((got.level, got.holding), (level, holding), "sample {}: {:?}", n, &seq[..=n]);
            if valid_dt(dt) {
                period = micros(dt);
            }
            since_usable = if raw.is_some() { 0 } else { since_usable + period };
            if raw.is_none() {
                prop_assert_ne!(got.level, AlertLevel::Clear);
            }
            if got.holding {
                prop_assert!(since_usable <= micros(h.invalid_hold_s) && period > 0, "hold past its bound at {}", n);
            }
        }
    }
}

/// The rules' worked examples, by hand: alternation Caution/Warning shows Caution after
/// entry_s; a Warning held through 1 s of unusable samples, then Invalid; the warm-up at start
/// and after a forgotten state.
#[test]
fn worked_examples() {
    let h = Hysteresis { entry_s: 1.0, exit_s: 2.0, invalid_hold_s: 1.0 };
    let mut a = AlertLogic::new(&h);
    // The warm-up: entry_s of Clear reads Invalid, flagged, then Clear.
    for k in 0..10 {
        let s = a.step(Some(0.1), Some(AlertLevel::Clear));
        assert!(s.level == AlertLevel::Invalid && s.warming_up, "{k}");
    }
    assert_eq!(a.step(Some(0.1), Some(AlertLevel::Clear)).level, AlertLevel::Clear);
    for k in 0..10 {
        let raw = if k % 2 == 0 { AlertLevel::Warning } else { AlertLevel::Caution };
        assert_eq!(a.step(Some(0.1), Some(raw)).level, AlertLevel::Clear, "{k}");
    }
    assert_eq!(a.step(Some(0.1), Some(AlertLevel::Warning)).level, AlertLevel::Caution);
    for _ in 0..10 {
        a.step(Some(0.1), Some(AlertLevel::Warning));
    }
    assert_eq!(a.level(), AlertLevel::Warning);
    for k in 0..10 {
        let s = a.step(Some(0.1), None);
        assert!(s.holding && s.level == AlertLevel::Warning, "{k}");
    }
    let s = a.step(Some(0.1), None);
    assert!(!s.holding && s.level == AlertLevel::Invalid);
    // The forgotten state warms up again: a Caution shows after entry_s of evidence.
    for k in 0..10 {
        let s = a.step(Some(0.1), Some(AlertLevel::Caution));
        assert!(s.level == AlertLevel::Invalid && s.warming_up, "{k}");
    }
    assert_eq!(a.step(Some(0.1), Some(AlertLevel::Caution)).level, AlertLevel::Caution);
}
