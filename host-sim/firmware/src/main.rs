//! Cortex-M4F firmware for QEMU mps2-an386 (see Cargo.toml). Output lines (semihosting):
//!   `N <ticks>`: SysTick ticks of the start-up: `CyclicMonitor::from_tables` with the
//!     ground-generated tables of `dauphin_tables.rs` (default: the 3 000-instruction update,
//!     criteria on a five-sample cycle), or `RvmMonitor::new_rvm`'s boundary search with the
//!     per-sample criteria (feature `search`);
//!   `O <ticks>`: ticks of an empty measurement (subtracted from each update);
//!   `U <i> <class> <ticks> <level> <nu_2> <nu_3> <margin_caution> <margin_warning>`: one
//!     update, the floats as hex bit patterns (a missing margin is `none`);
//!   `S <bytes>`: stack used by `update` (below the caller's SP; the updates' records are
//!     buffered and printed afterwards, so formatting is not counted);
//!   `SN <bytes>`: stack used by `Monitor::new` below its caller's SP; `E`: end. Exits through
//!   semihosting (status 0).
//! SysTick runs on the 25 MHz core clock; under `-icount shift=10` one instruction is 1024 ns
//! of virtual time, so instructions = ticks · 40 / 1024.
#![no_std]
#![no_main]

use vrs_canned as canned;

/// The Dauphin's boundary tables, generated on the ground (`host-sim boundary --rotor dauphin
/// --preset calibrated --emit rust --out host-sim/firmware/src/dauphin_tables.rs`; CI checks
/// the file is what that command writes).
#[cfg(not(feature = "search"))]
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
    nu_2: u32,
    nu_3: u32,
    caution: Option<u32>,
    warning: Option<u32>,
}

#[cfg(feature = "baseline")]
#[entry]
fn main() -> ! {
    let mut cp = cortex_m::Peripherals::take().unwrap_or_else(|| loop {});
    cp.SYST.set_clock_source(SystClkSource::Core);
    hprintln!("baseline");
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}

#[cfg(not(feature = "baseline"))]
#[entry]
fn main() -> ! {
    #[cfg(not(feature = "search"))]
    use vrs_monitor::monitor::CyclicMonitor;
    use vrs_monitor::monitor::MonitorConfig;
    #[cfg(feature = "search")]
    use vrs_monitor::monitor::RvmMonitor;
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

    let w0 = WRAPS.load(Ordering::Relaxed);
    let t0 = SYST::get_current();
    #[cfg(not(feature = "search"))]
    let monitor = CyclicMonitor::from_tables(MonitorConfig::DAUPHIN, &dauphin_tables::VRS_BOUNDARY_TABLES);
    #[cfg(feature = "search")]
    let monitor = RvmMonitor::new_rvm(MonitorConfig::DAUPHIN);
    let t1 = SYST::get_current();
    let w1 = WRAPS.load(Ordering::Relaxed);
    let Ok(mut m) = monitor else {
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

    let stack_new = sp_new.saturating_sub(lowest_touched());
    let empty = Record { class: 0, ticks: 0, level: 0, nu_2: 0, nu_3: 0, caution: None, warning: None };
    let mut records = [empty; canned::LEN];
    let sp = paint_stack();
    for (i, r) in records.iter_mut().enumerate() {
        let (class, dt, inputs) = canned::sample(i);
        let a = SYST::get_current();
        let o = core::hint::black_box(m.update(dt, core::hint::black_box(&inputs)));
        let b = SYST::get_current();
        let bits = |v: Option<f32>| v.map(f32::to_bits);
        *r = Record {
            class,
            ticks: ticks24(a, b).saturating_sub(overhead),
            level: o.level as u8,
            nu_2: o.criteria.warning.nu.to_bits(),
            nu_3: o.criteria.caution.nu.to_bits(),
            caution: bits(o.criteria.caution.descent_margin_m_s),
            warning: bits(o.criteria.warning.descent_margin_m_s),
        };
    }
    let stack_update = sp.saturating_sub(lowest_touched());
    for (i, r) in records.iter().enumerate() {
        hprintln!(
            "U {} {} {} {} {:08x} {:08x} {} {}",
            i,
            r.class,
            r.ticks,
            r.level,
            r.nu_2,
            r.nu_3,
            Hex(r.caution),
            Hex(r.warning)
        );
    }
    hprintln!("S {}", stack_update);
    hprintln!("SN {}", stack_new);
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
