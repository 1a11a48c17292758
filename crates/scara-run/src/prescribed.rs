//! A prescribed run of a motion that carries loads: the torques at each
//! sample are those of the robot as it is then, with the load held or without.

use scara_core::motion::Motion;
use scara_core::simulate::{prescribed_with, PrescribedSample, TimeGrid};
use scara_core::{Friction, Result, Robot, Workspace};

use scara_io::PayloadEvent;

/// Inverse dynamics along `motion` at every time of `grid`, as
/// [`prescribed_with`] computes it, on `robot` as it is at each time: from
/// each event's `from` (that sample included) until its `to` (excluded),
/// holding its load ([`PayloadEvent::holder`]); as it is given outside them. Without
/// events, [`prescribed_with`] itself.
///
/// # Errors
/// Those of [`prescribed_with`]; an event's load that [`PayloadEvent::holder`] refuses.
#[allow(clippy::too_many_arguments)]
pub fn prescribed_carrying<const N: usize, M: Motion>(
    robot: &Robot<N>,
    ws: &mut Workspace<N>,
    motion: &M,
    events: &[PayloadEvent],
    grid: TimeGrid,
    friction: Friction,
    lagrange: bool,
    mut sink: impl FnMut(&PrescribedSample<'_>) -> Result<()>,
) -> Result<()> {
    if events.is_empty() {
        return prescribed_with(robot, ws, motion, grid, friction, lagrange, sink);
    }
    let loaded = events.iter().map(|e| e.holder(robot)).collect::<Result<Vec<_>>>()?;
    // The robot at time t: the one holding the event whose span holds t.
    let at = |t: f64| events.iter().position(|e| e.from <= t && t < e.to);
    let mut k = 0;
    while k <= grid.steps {
        let held = at(grid.time(k));
        let mut last = k;
        while last < grid.steps && at(grid.time(last + 1)) == held {
            last += 1;
        }
        let piece = TimeGrid { start: grid.time(k), dt: grid.dt, steps: last - k };
        let model = held.map_or(robot, |i| &loaded[i]);
        prescribed_with(model, ws, motion, piece, friction, lagrange, &mut sink)?;
        k = last + 1;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use scara_core::nalgebra::Vector3;
    use scara_core::{rnea_into, robots, Link, State};
    use scara_io::MotionSpec;

    use super::*;

    #[test]
    fn each_sample_is_computed_on_the_robot_holding_what_it_holds_then() {
        let robot: Robot<3> = robots::seed_scara();
        let s = robots::SEED_STATE;
        let motion = MotionSpec::constant_acceleration(s.q.to_vec(), s.qd.to_vec(), s.qdd.to_vec()).unwrap();
        let load = Link::point_mass(2.0, Vector3::new(0.0, 0.0, 0.05));
        // Picked up and put down between samples: held at 0.11 … 0.20 s.
        let event = PayloadEvent { from: 0.105, to: 0.205, payload: load };
        let grid = TimeGrid::new(0.3, 0.01).unwrap();
        let mut ws = Workspace::new();
        let mut run = Vec::new();
        let view = motion.view().unwrap();
        prescribed_carrying(&robot, &mut ws, &view, &[event], grid, Friction::Included, false, |sample| {
            run.push((sample.t, sample.q.to_vec(), sample.qd.to_vec(), sample.qdd.to_vec(), sample.rnea.to_vec()));
            Ok(())
        })
        .unwrap();
        assert_eq!(run.len(), grid.samples());
        let with_load = robot.with_payload(load).unwrap();
        let (mut held, mut free) = (0, 0);
        for (k, (t, q, qd, qdd, tau)) in run.iter().enumerate() {
            assert!((t - grid.time(k)).abs() < 1e-12, "{t} at sample {k}");
            let holding = *t > 0.105 && *t < 0.205;
            let model = if holding { &with_load } else { &robot };
            let mut expected = [0.0; 3];
            rnea_into(model, &mut ws, &State::new(q, qd), qdd, Friction::Included, &mut expected).unwrap();
            assert_eq!(tau, &expected, "t = {t}");
            if holding {
                held += 1;
            } else {
                free += 1;
            }
        }
        assert_eq!((held, free), (10, 21));
    }
}
