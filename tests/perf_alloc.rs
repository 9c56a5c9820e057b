//! Proves that the gearbox stepping loop (`Simulation::step` and `advance` by whole steps)
//! allocates nothing, on the banded fast path, the dense reference path and the modal
//! reduction, with every excitation source on. A counting `#[global_allocator]` counts the
//! allocations of the current thread while a thread-local flag is set; its own test binary.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use gearbox::config::{Config, Drive, TorsionBoundary};
use gearbox::dynamics::{Integrator, Simulation};
use gearbox::gearbox::Gearbox;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    if COUNTING.try_with(|c| c.get()).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    }
}

// SAFETY: forwards every call unchanged to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

#[test]
fn counting_allocator_sees_allocations() {
    let n = allocations_in(|| {
        let v = vec![1.0_f64; 100];
        std::hint::black_box(&v);
    });
    assert!(n >= 1);
}

fn check(c: &Config, integrator: Integrator) {
    let g = Gearbox::new(c).unwrap();
    let mut s = Simulation::with_integrator(&g, integrator).unwrap();
    s.step().unwrap(); // warm
    let count = allocations_in(|| {
        for _ in 0..300 {
            s.step().unwrap();
        }
        // 1 ms in whole internal steps (dt = 1e-5 s)
        s.advance(1e-3).unwrap();
        s.set_input_speed(60.0);
        s.set_load_torque(90.0);
        for _ in 0..50 {
            s.step().unwrap();
            std::hint::black_box(s.outputs());
        }
    });
    assert_eq!(
        count, 0,
        "{integrator:?}: the stepping loop allocated {count} times"
    );
    assert_eq!(s.steps(), 451);
}

#[test]
fn simulation_step_and_advance_allocate_nothing() {
    let mut c = Config::default();
    c.mesh.stage1.damping_ratio = 0.02;
    c.mesh.separation = true;
    check(&c, Integrator::Banded);
    check(&c, Integrator::Dense);
    check(&c, Integrator::Modal(20));
    let mut c = Config::default();
    c.boundary.torsion = TorsionBoundary::Inertias;
    c.simulation.drive = Drive::Torque;
    check(&c, Integrator::Banded);
}
