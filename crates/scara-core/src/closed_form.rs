//! The closed-form dynamics of the seed's 3-axis SCARA (Schilling, ch. 6),
//! the third, independent check of the two general algorithms.
//!
//! The seed prints it with two typos, corrected here: the q̈₂ term of τ₁ is
//! linear in q̈₂ (printed squared), and the velocity term of τ₁ has sin q₂
//! (printed sin q₁).

use nalgebra::Vector3;

use crate::error::{Error, Result, ScaraMismatch};
use crate::friction::{add_friction, Friction};
use crate::model::{Axis, Joint, JointType, Link, Robot};
use crate::rnea::check_state;
use crate::state::State;

/// The parameters of a 3-axis SCARA of the seed's shape: two thin-rod arms
/// turning about vertical axes and a vertical prismatic quill.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScaraParameters {
    /// Mass of arm 1, kg.
    pub m1: f64,
    /// Mass of arm 2, kg.
    pub m2: f64,
    /// Mass of the quill (link 3), kg.
    pub m3: f64,
    /// Length of arm 1, m.
    pub a1: f64,
    /// Length of arm 2, m.
    pub a2: f64,
    /// Length of the quill, m (sets only its inertia across its axis).
    pub a3: f64,
    /// Height of joint 2 above the base, m (the DH d₁).
    pub d1: f64,
}

impl ScaraParameters {
    /// The seed's SCARA: 1 kg, 1 kg and 0.5 kg; every link 1 m long.
    pub const SEED: ScaraParameters = ScaraParameters { m1: 1.0, m2: 1.0, m3: 0.5, a1: 1.0, a2: 1.0, a3: 1.0, d1: 0.0 };

    /// The standard DH table of the seed, with thin-rod links:
    ///
    /// | i | θ  | d  | a  | α    |
    /// |---|----|----|----|------|
    /// | 1 | q₁ | d₁ | a₁ | 180° |
    /// | 2 | q₂ | 0  | a₂ | 0    |
    /// | 3 | 0  | q₃ | 0  | 0    |
    pub fn joints(&self) -> [Joint; 3] {
        use core::f64::consts::PI;
        let arm = |m: f64, a: f64| Link::rod(m, a, Axis::X, Vector3::new(-a / 2.0, 0.0, 0.0));
        [
            Joint::dh(JointType::Revolute, 0.0, self.d1, self.a1, PI).with_link(arm(self.m1, self.a1)),
            Joint::dh(JointType::Revolute, 0.0, 0.0, self.a2, 0.0).with_link(arm(self.m2, self.a2)),
            Joint::dh(JointType::Prismatic, 0.0, 0.0, 0.0, 0.0).with_link(Link::rod(
                self.m3,
                self.a3,
                Axis::Z,
                Vector3::zeros(),
            )),
        ]
    }

    /// Reads the parameters off a robot, if it has the seed's shape: joints
    /// revolute, revolute, prismatic in a chain, the seed's geometry with
    /// any lengths and d₁ (whether written in standard or modified DH, or as
    /// URDF), arms that are thin rods centred half-way along them, a quill
    /// whose centre of mass is on its axis and which has no inertia about
    /// it, and gravity along frame 0's −z. The comparison is of the joint
    /// frames the algorithms use, so the convention the robot was written in
    /// does not matter.
    pub fn from_robot<const N: usize>(robot: &Robot<N>) -> Result<Self> {
        let bodies = robot.bodies();
        let kinds = [JointType::Revolute, JointType::Revolute, JointType::Prismatic];
        if bodies.len() != 3 || bodies.iter().zip(kinds).any(|(b, k)| b.kind != k) {
            return Err(Error::NotScara { mismatch: ScaraMismatch::JointTypes });
        }
        if bodies[0].parent.is_some() || bodies[1].parent != Some(0) || bodies[2].parent != Some(1) {
            return Err(Error::NotScara { mismatch: ScaraMismatch::NotAChain });
        }
        let g = robot.gravity_base();
        if !close(g.x, 0.0) || !close(g.y, 0.0) {
            return Err(Error::NotScara { mismatch: ScaraMismatch::Gravity });
        }
        let found = ScaraParameters {
            m1: bodies[0].mass,
            m2: bodies[1].mass,
            m3: bodies[2].mass,
            a1: bodies[1].translation.x,
            a2: bodies[2].translation.x,
            a3: 0.0,
            d1: bodies[0].translation.z,
        };
        let seed: Robot<3> =
            Robot::chain(&found.joints()).map_err(|_| Error::NotScara { mismatch: ScaraMismatch::NotRigid })?;
        let expected = seed.bodies();
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(a, b)| close(*a, *b));
        if let Some(joint) = bodies.iter().zip(expected).position(|(b, e)| {
            !same(b.rotation.as_slice(), e.rotation.as_slice())
                || !same(b.translation.as_slice(), e.translation.as_slice())
        }) {
            return Err(Error::NotScara { mismatch: ScaraMismatch::Geometry { joint } });
        }
        // The motion is about parallel vertical axes: only the centres of
        // mass and the inertias about those axes enter the torques.
        for (joint, (b, e)) in bodies.iter().zip(expected).enumerate().take(2) {
            if !same(b.com.as_slice(), e.com.as_slice()) || !close(b.inertia[(2, 2)], e.inertia[(2, 2)]) {
                return Err(Error::NotScara { mismatch: ScaraMismatch::ArmNotRod { joint } });
            }
        }
        let quill = &bodies[2];
        if !close(quill.com.x, 0.0) || !close(quill.com.y, 0.0) || !close(quill.inertia[(2, 2)], 0.0) {
            return Err(Error::NotScara { mismatch: ScaraMismatch::QuillOffAxis { joint: 2 } });
        }
        Ok(found)
    }

    /// The closed-form joint torques τ₁, τ₂ (N·m) and force f₃ (N) of the
    /// rigid SCARA under gravity g₀ (m/s², positive down frame 0's z axis),
    /// with the seed's two typos corrected.
    pub fn torques(&self, g0: f64, q: &[f64; 3], qd: &[f64; 3], qdd: &[f64; 3]) -> [f64; 3] {
        let ScaraParameters { m1, m2, m3, a1, a2, .. } = *self;
        let (s2, c2) = libm::sincos(q[1]);
        let coupling = ((m2 / 2.0 + m3) * a1 * a2 * c2) + (m2 / 3.0 + m3) * a2 * a2;
        let tau1 = ((m1 / 3.0 + m2 + m3) * a1 * a1 + (m2 + 2.0 * m3) * a1 * a2 * c2 + (m2 / 3.0 + m3) * a2 * a2)
            * qdd[0]
            - coupling * qdd[1]
            - a1 * a2 * s2 * ((m2 + 2.0 * m3) * qd[0] * qd[1] - (m2 / 2.0 + m3) * qd[1] * qd[1]);
        let tau2 =
            -coupling * qdd[0] + (m2 / 3.0 + m3) * a2 * a2 * qdd[1] + (m2 / 2.0 + m3) * a1 * a2 * s2 * qd[0] * qd[0];
        let tau3 = m3 * qdd[2] - g0 * m3;
        [tau1, tau2, tau3]
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

/// Inverse dynamics of a robot of the seed's SCARA shape by its closed form,
/// armature included, friction as `friction` says (b₁..b₃ of the seed, and
/// Coulomb friction, as in the other methods).
///
/// # Errors
/// [`Error::NotScara`] if the robot does not have the seed's shape (see
/// [`ScaraParameters::from_robot`]), or a dimension mismatch.
pub fn closed_form_into<const N: usize>(
    robot: &Robot<N>,
    state: &State<'_>,
    qdd: &[f64],
    friction: Friction,
    tau: &mut [f64],
) -> Result<()> {
    check_state(robot, state, qdd, tau)?;
    let State { q, qd } = *state;
    let params = ScaraParameters::from_robot(robot)?;
    let three = |s: &[f64]| [s[0], s[1], s[2]];
    // Frame 0's z is up, so gravity down it is −g_z.
    let g0 = -robot.gravity_base().z;
    tau.copy_from_slice(&params.torques(g0, &three(q), &three(qd), &three(qdd)));
    for ((tau_i, body), qdd_i) in tau.iter_mut().zip(robot.bodies()).zip(qdd) {
        *tau_i += body.armature * qdd_i;
    }
    add_friction(robot, friction, qd, tau);
    Ok(())
}
