//! The seed SCARA's RNEA and Euler-Lagrange on a Cortex-M4F (QEMU's
//! mps2-an386), printed over semihosting for tests/firmware.rs to compare
//! with the host's, bit for bit.
//!
//! Each line of output is one fact, `key value…`:
//!
//! | line | meaning |
//! |---|---|
//! | `tau rnea|lagrange <i> <hex> <hex> <hex> <dec> <dec> <dec>` | τ at `STATES[i]`: the f64 bits, then decimals for humans |
//! | `insns_per_tick <x>` | the calibration: 40 at QEMU's 25 MHz SysTick |
//! | `insns rnea|lagrange <n>` | instructions per call, counted by SysTick under `-icount shift=0` |
//! | `stack rnea|lagrange <bytes>` | the deepest one call takes the stack below its caller's, in bytes |
//! | `stack run <bytes>` | the deepest the whole run takes the stack, from its top |
//! | `size robot|workspace <bytes>` | `size_of` the `Robot<3>` and `Workspace<3>` main keeps on its stack |
//! | `done` | the run finished |
//!
//! Instructions are counted as the SysTick ticks of n calls minus those of n
//! empty iterations, scaled by the instructions per tick that a
//! loop of known length measures: QEMU's `-icount shift=0` advances the
//! board's clock one nanosecond per instruction, so the 25 MHz SysTick ticks
//! once per 40 instructions; over thousands of calls that is exact enough.
//! The DWT cycle counter does not count under QEMU.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m::peripheral::{syst::SystClkSource, SYST};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use panic_semihosting as _;
use scara_core::{lagrange_into, rnea_into, robots, Friction, Robot, Workspace};

include!("states.rs");

/// Iterations of the calibration loop, two instructions each.
const CALIBRATION_LOOPS: u32 = 2_000_000;
/// SysTick is a 24-bit down-counter.
const SYST_MAX: u32 = 0x00ff_ffff;

/// One call of an algorithm at a state: the unit whose instructions are counted.
type Dynamics = fn(&Robot<3>, &mut Workspace<3>, &JointState<3>) -> [f64; 3];

/// The algorithms compared with the host, by the names the output uses, and
/// the calls timed of each: as many as SysTick's 2²⁴ ticks allow.
const ALGORITHMS: [(&str, Dynamics, u32); 2] = [("rnea", rnea_at, 2_000), ("lagrange", lagrange_at, 100)];

#[inline(never)]
fn rnea_at(robot: &Robot<3>, ws: &mut Workspace<3>, s: &JointState<3>) -> [f64; 3] {
    let mut tau = [0.0; 3];
    rnea_into(robot, ws, &s.state(), &s.qdd, Friction::Included, &mut tau).expect("a valid state");
    tau
}

#[inline(never)]
fn lagrange_at(robot: &Robot<3>, ws: &mut Workspace<3>, s: &JointState<3>) -> [f64; 3] {
    let mut tau = [0.0; 3];
    lagrange_into(robot, ws, &s.state(), &s.qdd, Friction::Included, &mut tau).expect("a valid state");
    tau
}

/// SysTick ticks that `f` takes; panics if it takes 2²⁴ or more.
fn ticks(syst: &mut SYST, f: impl FnOnce()) -> u32 {
    syst.disable_counter();
    // The counter and COUNTFLAG to 0: the first tick loads SYST_MAX, and
    // COUNTFLAG rises only once all 2²⁴ ticks have gone.
    syst.clear_current();
    syst.enable_counter();
    f();
    let end = SYST::get_current();
    assert!(!syst.has_wrapped(), "SysTick wrapped: time fewer calls");
    (SYST_MAX + 1 - end) & SYST_MAX
}

/// Two instructions per iteration (`subs`, `bne`), `n` iterations.
fn known_loop(n: u32) {
    // SAFETY: counts a scratch register down to zero; no memory is touched.
    unsafe {
        core::arch::asm!(
            "2:",
            "subs {n}, #1",
            "bne 2b",
            n = inout(reg) n => _,
            options(nomem, nostack),
        );
    }
}

const STACK_PAINT: u32 = 0x5ca7_a5ca;
/// Bytes below a stack pointer that are painted, then scanned: for one call,
/// and for the whole run.
const STACK_WINDOW: usize = 16 * 1024;
const RUN_STACK_WINDOW: usize = 64 * 1024;
/// Bytes left alone just below the stack pointer, for the painting's own frame.
const STACK_GUARD: usize = 256;

/// The initial stack pointer, the top of RAM: main's own frame (the robot,
/// the workspace) lies between it and main's stack pointer.
fn stack_top() -> usize {
    extern "C" {
        // Provided by cortex-m-rt's link.x.
        static _stack_start: u32;
    }
    // Only the symbol's address is taken, never its value.
    core::ptr::addr_of!(_stack_start) as usize
}

/// Fills the words of [bottom, top) with `STACK_PAINT`.
fn paint_stack(bottom: usize, top: usize) {
    // SAFETY: the callers pass a window below the live stack and far above
    // .bss in the board's 4 MB of RAM (memory.x); nothing else uses it.
    for p in (bottom..top).step_by(4) {
        unsafe { core::ptr::write_volatile(p as *mut u32, STACK_PAINT) };
    }
}

/// The lowest word of [bottom, top) that is no longer `STACK_PAINT`, or `top`.
fn lowest_touched(bottom: usize, top: usize) -> usize {
    // SAFETY: the window `paint_stack` painted, read back.
    (bottom..top)
        .step_by(4)
        .find(|&p| unsafe { core::ptr::read_volatile(p as *const u32) } != STACK_PAINT)
        .unwrap_or(top)
}

/// The deepest, in bytes below this function's caller's stack pointer, that
/// `f` takes the stack.
#[inline(never)]
fn stack_depth(f: impl FnOnce()) -> usize {
    let sp = cortex_m::register::msp::read() as usize;
    paint_stack(sp - STACK_WINDOW, sp - STACK_GUARD);
    f();
    sp - lowest_touched(sp - STACK_WINDOW, sp - STACK_GUARD)
}

fn print_tau(name: &str, i: usize, tau: &[f64; 3]) {
    hprintln!(
        "tau {} {} {:016x} {:016x} {:016x} {:e} {:e} {:e}",
        name,
        i,
        tau[0].to_bits(),
        tau[1].to_bits(),
        tau[2].to_bits(),
        tau[0],
        tau[1],
        tau[2]
    );
}

#[entry]
fn main() -> ! {
    let run_sp = cortex_m::register::msp::read() as usize;
    paint_stack(run_sp - RUN_STACK_WINDOW, run_sp - STACK_GUARD);

    let mut peripherals = cortex_m::Peripherals::take().expect("taken once, here");
    let syst = &mut peripherals.SYST;
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(SYST_MAX);
    syst.enable_counter();

    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();

    for (name, dynamics, _) in ALGORITHMS {
        for (i, s) in STATES.iter().enumerate() {
            print_tau(name, i, &dynamics(&robot, &mut ws, s));
        }
    }

    let calibration = ticks(syst, || known_loop(black_box(CALIBRATION_LOOPS)));
    let instructions_per_tick = f64::from(2 * CALIBRATION_LOOPS) / f64::from(calibration);
    hprintln!("insns_per_tick {:.3}", instructions_per_tick);
    for (name, dynamics, calls) in ALGORITHMS {
        let empty = ticks(syst, || {
            for _ in 0..calls {
                black_box((&robot, &mut ws, &STATES[0]));
            }
        });
        let full = ticks(syst, || {
            for _ in 0..calls {
                let (robot, ws, s) = black_box((&robot, &mut ws, &STATES[0]));
                black_box(dynamics(robot, ws, s));
            }
        });
        let per_call = f64::from(full - empty) * instructions_per_tick / f64::from(calls);
        hprintln!("insns {} {:.0}", name, per_call);
    }
    for (name, dynamics, _) in ALGORITHMS {
        let depth = stack_depth(|| {
            black_box(dynamics(black_box(&robot), black_box(&mut ws), black_box(&STATES[0])));
        });
        hprintln!("stack {} {}", name, depth);
    }
    hprintln!("size robot {}", core::mem::size_of::<Robot<3>>());
    hprintln!("size workspace {}", core::mem::size_of::<Workspace<3>>());
    hprintln!("stack run {}", stack_top() - lowest_touched(run_sp - RUN_STACK_WINDOW, run_sp - STACK_GUARD));

    hprintln!("done");
    debug::exit(debug::EXIT_SUCCESS);
    #[allow(clippy::empty_loop)]
    loop {}
}
