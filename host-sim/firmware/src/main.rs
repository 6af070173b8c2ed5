//! Cortex-M4F firmware for QEMU mps2-an386 (see Cargo.toml): the Dauphin monitor
//! (`Monitor::new` with the ground-generated tables of `dauphin_tables.rs`) replaying the canned
//! profile, once with the configuration's staggered tracking (the budgeted update) and once
//! with every-sample tracking. Output lines (semihosting):
//!   `N <ticks>`: SysTick ticks of the start-up (`Monitor::new`: the tables' checks);
//!   `O <ticks>`: ticks of an empty measurement (subtracted from each update);
//!   `U <i> <class> <ticks> <level> <johnson_2005> <nu_2> <nu_3> <margin_caution>
//!     <margin_warning>`: one update with staggered tracking (`johnson_2005` 1 inside Johnson
//!     2005's zero-damping region, else 0), the floats as hex bit patterns (a missing margin is
//!     `none`); `V ...`: the same with every-sample tracking;
//!   `S <bytes>`, `SV <bytes>`: stack used by `update` (below the caller's SP; the updates'
//!     records are buffered and printed afterwards, so formatting is not counted), staggered
//!     and every sample;
//!   `SN <bytes>`: stack used by `Monitor::new` below its caller's SP; `M <bytes>`: the size of
//!   the monitor's state on this target (0 in the baseline image); `E`: end. Exits through
//!   semihosting (status 0).
//! SysTick runs on the 25 MHz core clock; under `-icount shift=10` one instruction is 1024 ns
//! of virtual time, so instructions = ticks · 40 / 1024.
#![no_std]
#![no_main]

use vrs_canned as canned;

/// The Dauphin's boundary tables, generated on the ground (`host-sim boundary --rotor dauphin
/// --preset calibrated --emit rust --out host-sim/firmware/src/dauphin_tables.rs`; CI checks
/// the file is what that command writes).
mod dauphin_tables;

use core::sync::atomic::{AtomicU32, Ordering};
use cortex_m::peripheral::{syst::SystClkSource, SYST};
use cortex_m_rt::{entry, exception};
use cortex_m_semihosting::{debug, hprintln};

/// SysTick wraps (for the long `Monitor::new` measurement).
static WRAPS: AtomicU32 = AtomicU32::new(0);
const RELOAD: u32 = 0x00FF_FFFF;
const PAINT: u32 = 0xA5A5_5A5A;

#[exception]
fn SysTick() {
    WRAPS.fetch_add(1, Ordering::Relaxed);
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    hprintln!("PANIC");
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}

extern "C" {
    static mut __sheap: u32;
    static _stack_start: u32;
}

/// Ticks elapsed between two readings (down-counter) with `wraps` wraps in between.
fn elapsed(start: u32, end: u32, wraps: u32) -> u64 {
    u64::from(wraps) * (u64::from(RELOAD) + 1) + u64::from(start) - u64::from(end)
}

/// Ticks between two readings of the 24-bit down-counter (less than one period apart).
fn ticks24(start: u32, end: u32) -> u32 {
    start.wrapping_sub(end) & RELOAD
}

/// Paints from the end of static data to 256 bytes below the current SP (the margin covers
/// this function's own frame); returns that SP.
fn paint_stack() -> usize {
    // SAFETY: writes only between the end of static data and 256 bytes below the current SP,
    // memory no live object uses.
    unsafe {
        let bottom = core::ptr::addr_of_mut!(__sheap);
        let sp = cortex_m::register::msp::read() as *mut u32;
        let mut p = bottom;
        while (p as usize) < (sp as usize) - 256 {
            p.write_volatile(PAINT);
            p = p.add(1);
        }
        sp as usize
    }
}

/// Lowest address written since [`paint_stack`] (the first word that lost its paint).
fn lowest_touched() -> usize {
    // SAFETY: reads the painted region only.
    unsafe {
        let bottom = core::ptr::addr_of_mut!(__sheap);
        let top = core::ptr::addr_of!(_stack_start) as usize;
        let mut p = bottom;
        while (p as usize) < top && p.read_volatile() == PAINT {
            p = p.add(1);
        }
        p as usize
    }
}

/// One update's record, printed after the run.
#[derive(Clone, Copy)]
struct Record {
    class: usize,
    ticks: u32,
    level: u8,
    johnson_2005: bool,
    nu_2: u32,
    nu_3: u32,
    caution: Option<u32>,
    warning: Option<u32>,
}

/// The same image without the monitor: the same output code and canned profile, so that the
/// difference in size is the library's (and its tables').
#[cfg(feature = "baseline")]
#[entry]
fn main() -> ! {
    let empty = Record { class: 0, ticks: 0, level: 0, johnson_2005: false, nu_2: 0, nu_3: 0, caution: None, warning: None };
    let mut records = [empty; canned::LEN];
    let sp = paint_stack();
    for (i, r) in records.iter_mut().enumerate() {
        let (class, dt, inputs) = core::hint::black_box(canned::sample(i));
        r.class = class;
        r.ticks = core::hint::black_box(dt.to_bits() ^ inputs.vz_m_s.to_bits());
    }
    let stack = sp.saturating_sub(lowest_touched());
    let n = core::hint::black_box(0u64);
    hprintln!("N {}", elapsed(0, 0, core::hint::black_box(0)) + n);
    hprintln!("O {}", ticks24(0, 0));
    print("U", &records);
    print("V", &records);
    hprintln!("S {}", stack);
    hprintln!("SV {}", stack);
    hprintln!("SN {}", stack);
    hprintln!("M 0");
    hprintln!("E");
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}

/// One update as a control loop calls it: out of line, so that the count is the update's own
/// code and not a copy inlined into this harness (and the same whichever tracking it runs).
#[inline(never)]
fn update(m: &mut vrs_monitor::Monitor<'_>, dt: f32, inputs: &vrs_monitor::Inputs) -> vrs_monitor::Outputs {
    m.update(dt, inputs)
}

/// Replays the canned profile through `m`; returns the stack `update` used.
fn replay(m: &mut vrs_monitor::Monitor<'_>, overhead: u32, records: &mut [Record; canned::LEN]) -> usize {
    let sp = paint_stack();
    for (i, r) in records.iter_mut().enumerate() {
        // Opaque inputs, so that the update cannot be specialised to the canned values.
        let (class, dt, inputs) = core::hint::black_box(canned::sample(i));
        let a = SYST::get_current();
        let o = update(m, dt, &inputs);
        let b = SYST::get_current();
        let bits = |v: Option<f32>| v.map(f32::to_bits);
        *r = Record {
            class,
            ticks: ticks24(a, b).saturating_sub(overhead),
            level: o.level as u8,
            johnson_2005: o.johnson_2005_inside,
            nu_2: o.criteria.warning.nu.to_bits(),
            nu_3: o.criteria.caution.nu.to_bits(),
            caution: bits(o.criteria.caution.descent_margin_m_s),
            warning: bits(o.criteria.warning.descent_margin_m_s),
        };
    }
    sp.saturating_sub(lowest_touched())
}

fn print(tag: &str, records: &[Record; canned::LEN]) {
    for (i, r) in records.iter().enumerate() {
        hprintln!(
            "{} {} {} {} {} {} {:08x} {:08x} {} {}",
            tag,
            i,
            r.class,
            r.ticks,
            r.level,
            u8::from(r.johnson_2005),
            r.nu_2,
            r.nu_3,
            Hex(r.caution),
            Hex(r.warning)
        );
    }
}

#[cfg(not(feature = "baseline"))]
#[entry]
fn main() -> ! {
    use vrs_monitor::{Monitor, MonitorConfig, Tracking};
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        debug::exit(debug::EXIT_FAILURE);
        loop {}
    };
    let sp_new = paint_stack();
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(RELOAD);
    cp.SYST.clear_current();
    cp.SYST.enable_interrupt();
    cp.SYST.enable_counter();

    let tables = &dauphin_tables::VRS_BOUNDARY_TABLES;
    let w0 = WRAPS.load(Ordering::Relaxed);
    let t0 = SYST::get_current();
    let monitor = Monitor::new(MonitorConfig::DAUPHIN, tables);
    let t1 = SYST::get_current();
    let w1 = WRAPS.load(Ordering::Relaxed);
    let stack_new = sp_new.saturating_sub(lowest_touched());
    let every = Monitor::new(MonitorConfig { tracking: Tracking::EverySample, ..MonitorConfig::DAUPHIN }, tables);
    let (Ok(mut m), Ok(mut every)) = (monitor, every) else {
        hprintln!("CONFIG ERROR");
        debug::exit(debug::EXIT_FAILURE);
        loop {}
    };
    hprintln!("N {}", elapsed(t0, t1, w1 - w0));
    cp.SYST.disable_interrupt();

    let a = SYST::get_current();
    let b = SYST::get_current();
    let overhead = ticks24(a, b);
    hprintln!("O {}", overhead);

    let empty = Record { class: 0, ticks: 0, level: 0, johnson_2005: false, nu_2: 0, nu_3: 0, caution: None, warning: None };
    let mut records = [empty; canned::LEN];
    let stack_update = replay(&mut m, overhead, &mut records);
    print("U", &records);
    let stack_every = replay(&mut every, overhead, &mut records);
    print("V", &records);
    hprintln!("S {}", stack_update);
    hprintln!("SV {}", stack_every);
    hprintln!("SN {}", stack_new);
    hprintln!("M {}", core::mem::size_of::<vrs_monitor::Monitor<'static>>());
    hprintln!("E");
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}

/// A bit pattern or `none`.
struct Hex(Option<u32>);

impl core::fmt::Display for Hex {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.0 {
            Some(v) => write!(f, "{v:08x}"),
            None => f.write_str("none"),
        }
    }
}
