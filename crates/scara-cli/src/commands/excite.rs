//! `scara-cli excite`: an exciting motion for identification, written as a
//! motion file (`simulate --motion` reads it): quintic waypoints through a
//! Fourier series per joint whose base regressor is well conditioned.

use std::fmt::Write;

use scara_core::Friction;
use scara_identify::{Excitation, ExcitationLimits, BASE_SEED};

use crate::args::ExciteArgs;
use crate::failure::Failure;
use crate::render::{exact, Output};
use crate::robot_input::load;

/// The motion file of `e`: waypoints every `step` s over one period.
fn motion_toml(e: &Excitation, robot: &str, joints: &[String], step: f64) -> Result<String, Failure> {
    let motion = e.motion(step).map_err(|err| Failure::Usage(err.to_string()))?;
    let scara_io::MotionNumbers::Waypoints { times, q, qd, qdd, .. } = motion.numbers() else {
        return Err(Failure::Usage("internal: the excitation is not waypoints".to_string()));
    };
    let dof = e.dof();
    let mut text = String::new();
    let _ = writeln!(text, "# An exciting motion for identifying {robot}: scara-cli excite,");
    let _ = writeln!(
        text,
        "# period {} s, {} harmonics, condition number {:.6e}.",
        e.period, e.harmonics, e.condition_number
    );
    let _ = writeln!(text, "# Joints: {}. Radians (and metres).", joints.join(", "));
    let _ = writeln!(text, "# q_j(t) = q0_j + sum_k a_jk/(k w) sin(k w t) - b_jk/(k w) cos(k w t), w = 2 pi / period");
    for (j, joint) in joints.iter().enumerate().take(dof) {
        let h = e.harmonics;
        let list = |v: &[f64]| v.iter().map(|x| exact(*x)).collect::<Vec<_>>().join(", ");
        let _ = writeln!(
            text,
            "# {}: q0 = {}, a = [{}], b = [{}]",
            joint,
            exact(e.offsets[j]),
            list(&e.sine[j * h..(j + 1) * h]),
            list(&e.cosine[j * h..(j + 1) * h])
        );
    }
    let _ = writeln!(text, "type = \"quintic\"\nangles = \"rad\"\nduration = {}", exact(e.period));
    let list = |v: &[f64]| v.iter().map(|x| exact(*x)).collect::<Vec<_>>().join(", ");
    let _ = writeln!(text, "times = [{}]", list(times));
    for (key, values) in [("q", q), ("qd", qd), ("qdd", qdd)] {
        let _ = writeln!(text, "{key} = [");
        for row in values.chunks_exact(dof) {
            let _ = writeln!(text, "  [{}],", list(row));
        }
        let _ = writeln!(text, "]");
    }
    Ok(text)
}

pub fn run(args: &ExciteArgs) -> Result<Output, Failure> {
    let loaded = load(&args.robot)?;
    let friction = if args.no_friction { Friction::Excluded } else { Friction::Included };
    let mut limits = ExcitationLimits::of(&loaded.robot);
    if let Some(a) = args.max_acceleration {
        limits.acceleration = vec![a; loaded.robot.dof()];
    }
    if !(args.step.is_finite() && args.step > 0.0) {
        return Err(Failure::Usage(format!("--step must be a positive number of seconds, not {}", args.step)));
    }
    let fail = |e: scara_identify::IdentifyError| Failure::Usage(e.to_string());
    let base = scara_identify::base_parameters(&loaded.robot, friction, BASE_SEED).map_err(fail)?;
    let e = scara_identify::excitation(
        &loaded.robot,
        &base,
        args.period,
        args.harmonics,
        args.seed,
        &limits,
        args.evaluations.max(1),
    )
    .map_err(fail)?;
    let text = motion_toml(&e, &loaded.name, &loaded.joint_names, args.step)?;
    let note = format!(
        "excitation of {} base parameters: condition number {:.4e} over one period of {} s",
        base.len(),
        e.condition_number,
        e.period
    );
    Ok(Output::new(text, loaded.warnings.clone(), vec![note]))
}
