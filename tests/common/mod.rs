//! Random robots and states shared by the integration tests.
#![allow(dead_code)]

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use scara_core::nalgebra::{Matrix3, Rotation3, Vector3};
use scara_core::{Joint, JointType, Limits, Link, Robot};

/// Capacity used for the test robots.
pub const CAP: usize = 8;

pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

pub fn uniform(rng: &mut StdRng, lo: f64, hi: f64) -> f64 {
    rng.random_range(lo..hi)
}

pub fn vector(rng: &mut StdRng, scale: f64) -> Vector3<f64> {
    Vector3::new(uniform(rng, -scale, scale), uniform(rng, -scale, scale), uniform(rng, -scale, scale))
}

pub fn rotation(rng: &mut StdRng) -> Rotation3<f64> {
    Rotation3::from_scaled_axis(vector(rng, 3.0))
}

/// A random physical link: second moments ∫x², ∫y², ∫z² > 0 give principal
/// moments that obey the triangle inequality; a random rotation makes the
/// tensor non-diagonal.
pub fn link(rng: &mut StdRng) -> Link {
    let mass = uniform(rng, 0.2, 5.0);
    let s = Vector3::new(uniform(rng, 0.001, 0.2), uniform(rng, 0.001, 0.2), uniform(rng, 0.001, 0.2));
    let principal = Matrix3::from_diagonal(&Vector3::new(s.y + s.z, s.x + s.z, s.x + s.y));
    let r = rotation(rng).into_inner();
    Link::new(mass, vector(rng, 0.3), r * principal * r.transpose())
}

/// One row of a random standard DH table.
pub fn dh_row(rng: &mut StdRng) -> [f64; 4] {
    [uniform(rng, -3.0, 3.0), uniform(rng, -0.5, 0.5), uniform(rng, -0.6, 0.6), uniform(rng, -3.0, 3.0)]
}

/// A random 6-axis arm in standard DH, joint 3 prismatic, with non-diagonal
/// inertias, friction and armature.
pub fn arm6(rng: &mut StdRng) -> (Vec<JointType>, Vec<[f64; 4]>, Vec<Link>) {
    let kinds = vec![
        JointType::Revolute,
        JointType::Revolute,
        JointType::Prismatic,
        JointType::Revolute,
        JointType::Revolute,
        JointType::Revolute,
    ];
    let rows = (0..6).map(|_| dh_row(rng)).collect();
    let links = (0..6).map(|_| link(rng)).collect();
    (kinds, rows, links)
}

/// The standard-DH robot of a table, with random friction and armature when
/// `drive` is set.
pub fn dh_robot(rng: &mut StdRng, kinds: &[JointType], rows: &[[f64; 4]], links: &[Link], drive: bool) -> Robot<CAP> {
    let joints: Vec<Joint> = kinds
        .iter()
        .zip(rows)
        .zip(links)
        .map(|((&kind, &[theta, d, a, alpha]), &link)| {
            let joint = Joint::dh(kind, theta, d, a, alpha).with_link(link);
            if drive {
                joint
                    .with_friction(uniform(rng, 0.0, 2.0), uniform(rng, 0.0, 1.0))
                    .with_armature(uniform(rng, 0.0, 0.5))
            } else {
                joint
            }
        })
        .collect();
    Robot::chain(&joints).expect("random robot is valid")
}

/// A random 6-axis arm with friction and armature.
pub fn random_arm(rng: &mut StdRng) -> Robot<CAP> {
    let (kinds, rows, links) = arm6(rng);
    dh_robot(rng, &kinds, &rows, &links, true)
}

/// A random state (q, q̇, q̈) of `dof` joints.
pub fn state(rng: &mut StdRng, dof: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut v = |s: f64| (0..dof).map(|_| uniform(rng, -s, s)).collect::<Vec<_>>();
    (v(3.0), v(2.0), v(5.0))
}

/// ‖a − b‖∞ ≤ tol · max(1, ‖a‖∞, ‖b‖∞).
pub fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths differ");
    let scale = a.iter().chain(b).fold(1.0_f64, |m, x| m.max(x.abs()));
    let diff = a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(diff <= tol * scale, "{what}: {a:?} vs {b:?} differ by {diff:e} (scale {scale})");
}

/// A random rigid pose: rotation anywhere, translation within `scale` m.
pub fn pose(rng: &mut StdRng, scale: f64) -> scara_core::nalgebra::Isometry3<f64> {
    use scara_core::nalgebra::{Isometry3, Translation3};
    Isometry3::from_parts(Translation3::from(vector(rng, scale)), rotation(rng).into())
}

/// A random tree of `dof` joints: each joint's parent is any joint before it
/// (or the base), its kind random, its placement and link frame arbitrary
/// poses (as a URDF's are), its link random, with friction and armature.
pub fn random_tree(rng: &mut StdRng, dof: usize) -> Robot<CAP> {
    let joints: Vec<Joint> = (0..dof)
        .map(|i| {
            let parent = if i == 0 { None } else { Some(rng.random_range(0..i)) };
            let kind = if rng.random_bool(0.3) { JointType::Prismatic } else { JointType::Revolute };
            let joint = Joint { link_frame: pose(rng, 0.4), ..Joint::new(kind, pose(rng, 0.4)) };
            joint
                .with_parent(parent)
                .with_link(link(rng))
                .with_friction(uniform(rng, 0.0, 2.0), uniform(rng, 0.0, 1.0))
                .with_armature(uniform(rng, 0.0, 0.5))
        })
        .collect();
    Robot::tree(&joints).expect("random tree is valid")
}

/// Random robots of every shape the algorithms meet: 6-axis DH arms (a
/// prismatic joint among them) and trees of 2 to 7 joints, `k` choosing,
/// each mounted at a random base pose under a random gravity.
pub fn random_robot(rng: &mut StdRng, k: usize) -> Robot<CAP> {
    let robot = if k.is_multiple_of(2) {
        random_arm(rng)
    } else {
        let dof = rng.random_range(2..=7);
        random_tree(rng, dof)
    };
    let base = pose(rng, 1.0);
    robot.with_base(base).unwrap().with_gravity(vector(rng, 10.0)).unwrap()
}

/// `robot` rebuilt with joint i's position limits `limits(i, kind)`.
pub fn limited<const N: usize>(robot: &Robot<N>, limits: impl Fn(usize, JointType) -> Option<[f64; 2]>) -> Robot<N> {
    let joints: Vec<_> = robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| j.with_limits(Limits { position: limits(i, j.kind), ..j.limits }))
        .collect();
    Robot::tree(&joints).unwrap().with_base(robot.base()).unwrap().with_tool(robot.tool()).unwrap()
}
