//! Prints the seed SCARA's joint torques by every method.
use scara_core::{closed_form_into, lagrange_into, rnea_into, robots, Friction, Robot, Workspace};

fn main() -> Result<(), scara_core::Error> {
    let robot: Robot<3> = robots::seed_scara();
    let mut ws = Workspace::new();
    let s = robots::SEED_STATE;
    let mut tau = [0.0; 3];
    rnea_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau)?;
    println!("rnea        {tau:?}");
    lagrange_into(&robot, &mut ws, &s.state(), &s.qdd, Friction::Included, &mut tau)?;
    println!("lagrange    {tau:?}");
    closed_form_into(&robot, &s.state(), &s.qdd, Friction::Included, &mut tau)?;
    println!("closed form {tau:?}");
    Ok(())
}
