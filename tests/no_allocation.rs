//! The hot paths allocate nothing: a counting global allocator proves it.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use scara_core::cartesian::{CartesianLimits, CartesianPath, Profile, Segment};
use scara_core::nalgebra::{try_convert, DMatrix, Isometry3, Matrix4, Translation3, Vector3};
use scara_core::simulate::{forward, Integrator, TimeGrid, ZeroTorque};
use scara_core::{
    aba_into, analytic_ik_into, coriolis_matrix_into, forward_dynamics_derivatives_into, forward_dynamics_into,
    forward_kinematics_into, gravity_torques_into, inverse_kinematics_into, jacobian_dot_into, jacobian_into,
    lagrange_into, lagrange_mass_matrix_into, rnea_derivatives_into, rnea_into, robots, Frame, Friction, IkOptions,
    Robot, State, Workspace, MAX_ANALYTIC_SOLUTIONS,
};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Whether this thread's allocations count: only the code measured's,
    /// never the test harness's on its other threads.
    static COUNTED: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTED.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTED.with(|c| c.set(true));
    f();
    COUNTED.with(|c| c.set(false));
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

// One test function only: a second would count its allocations in the same total.
#[test]
fn dynamics_and_kinematics_allocate_nothing() {
    let puma: Robot<6> = robots::puma560();
    let scara: Robot<3> = robots::seed_scara();
    let mut ws6 = Workspace::new();
    let mut ws3 = Workspace::new();
    let s = robots::SEED_STATE;
    let (q, qd, qdd) = ([0.1, -0.4, 0.3, 1.0, -0.2, 0.5], [0.3; 6], [-1.0; 6]);
    let mut tau6 = [0.0; 6];
    let mut tau3 = [0.0; 3];
    let mut d = DMatrix::zeros(6, 6);
    let mut c = DMatrix::zeros(6, 6);
    let mut j = DMatrix::zeros(6, 6);
    let mut frames = [Matrix4::zeros(); 6];

    // The allocation counter itself must see an allocation.
    assert_eq!(allocations_during(|| drop(std::hint::black_box(vec![1u8; 16]))), 1);

    let count = allocations_during(|| {
        for _ in 0..1000 {
            rnea_into(&scara, &mut ws3, &s.state(), &s.qdd, Friction::Included, &mut tau3).unwrap();
            rnea_into(&puma, &mut ws6, &State::new(&q, &qd), &qdd, Friction::Included, &mut tau6).unwrap();
        }
    });
    assert_eq!(count, 0, "RNEA allocated");
    assert!((tau3[0] - 17.0 / 6.0).abs() < 1e-12);

    let count = allocations_during(|| {
        lagrange_into(&puma, &mut ws6, &State::new(&q, &qd), &qdd, Friction::Included, &mut tau6).unwrap();
        lagrange_mass_matrix_into(&puma, &mut ws6, &q, d.as_view_mut()).unwrap();
        coriolis_matrix_into(&puma, &mut ws6, &State::new(&q, &qd), c.as_view_mut()).unwrap();
        gravity_torques_into(&puma, &mut ws6, &q, &mut tau6).unwrap();
        forward_kinematics_into(&puma, &mut ws6, &q, &mut frames).unwrap();
        jacobian_into(&puma, &mut ws6, &q, Frame::Tool, j.as_view_mut()).unwrap();
    });
    assert_eq!(count, 0, "Lagrange terms or kinematics allocated");
    assert!(d[(0, 0)] > 0.0);

    // Forward dynamics, and a whole forward simulation (RK4 and Dormand-Prince).
    let mut qdd6 = [0.0; 6];
    let mut last = [0.0; 6];
    let grid = TimeGrid::new(0.05, 0.001).unwrap();
    let count = allocations_during(|| {
        forward_dynamics_into(&puma, &mut ws6, &State::new(&q, &qd), &tau6, Friction::Included, &mut qdd6).unwrap();
        for integrator in [Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-8, atol: 1e-8 }] {
            forward(
                &puma,
                &mut ws6,
                &mut ZeroTorque,
                &State::new(&q, &qd),
                grid,
                integrator,
                Friction::Included,
                |s| {
                    last.copy_from_slice(s.q);
                    Ok(())
                },
            )
            .unwrap();
        }
    });
    assert_eq!(count, 0, "forward dynamics or simulation allocated");

    // The articulated-body algorithm, the derivatives of the dynamics and J̇.
    let (mut e, mut f) = (DMatrix::zeros(6, 6), DMatrix::zeros(6, 6));
    let count = allocations_during(|| {
        aba_into(&puma, &mut ws6, &State::new(&q, &qd), &tau6, Friction::Included, &mut qdd6).unwrap();
        rnea_derivatives_into(
            &puma,
            &mut ws6,
            &State::new(&q, &qd),
            &qdd,
            Friction::Included,
            d.as_view_mut(),
            c.as_view_mut(),
            e.as_view_mut(),
        )
        .unwrap();
        forward_dynamics_derivatives_into(
            &puma,
            &mut ws6,
            &State::new(&q, &qd),
            &tau6,
            Friction::Included,
            d.as_view_mut(),
            c.as_view_mut(),
            e.as_view_mut(),
        )
        .unwrap();
        jacobian_dot_into(&puma, &mut ws6, &State::new(&q, &qd), Frame::Tool, f.as_view_mut()).unwrap();
    });
    assert_eq!(count, 0, "ABA, the derivatives or J̇ allocated");
    assert!(e[(0, 0)] > 0.0);
    assert!(last.iter().zip(&q).any(|(a, b)| a != b), "the simulation moved the robot");

    // Inverse kinematics with restarts, and a Cartesian path's samples.
    let target: Isometry3<f64> = try_convert(frames[5]).unwrap();
    let mut solution = [0.0; 6];
    let reached = Translation3::new(0.1, 0.0, 0.0) * target;
    let segments = [Segment::Line(reached), Segment::Arc { via: Vector3::new(0.3, 0.3, 0.3), to: target }];
    let limits = CartesianLimits { speed: 0.5, acceleration: 2.0, angular_speed: 1.0, angular_acceleration: 4.0 };
    let mut report = None;
    let count = allocations_during(|| {
        let options = IkOptions { restarts: 3, ..IkOptions::default() };
        report = Some(
            inverse_kinematics_into(
                &puma,
                &mut ws6,
                Frame::Tool,
                &target,
                &[0.0; 6],
                &options,
                || false,
                &mut solution,
            )
            .unwrap(),
        );
        let path = CartesianPath::new(target, &segments, limits, Profile::Quintic).unwrap();
        for k in 0..100 {
            std::hint::black_box(path.sample(path.duration() * k as f64 / 100.0));
        }
    });
    assert_eq!(count, 0, "inverse kinematics or a Cartesian path allocated");
    assert!(report.is_some_and(|r| r.success), "{report:?}");

    // Analytic inverse kinematics, every solution of a pose.
    let mut solutions = [[0.0; 6]; MAX_ANALYTIC_SOLUTIONS];
    let mut found = 0;
    let count = allocations_during(|| {
        found = analytic_ik_into(&puma, &mut ws6, Frame::Tool, &target, &q, &mut solutions).unwrap();
    });
    assert_eq!(count, 0, "analytic inverse kinematics allocated");
    assert_eq!(found, 8);
}
