#![doc = include_str!("../README.md")]
//!
//! The native module `scara._core` of the Python package `scara`.
//!
//! A thin layer over scara-core: convert the arrays, call the core (in Rust,
//! the GIL released and the states split across cores for a batch), map the
//! errors to the package's exceptions.
//!
//! | module          | its one job                                                  |
//! |-----------------|--------------------------------------------------------------|
//! | `model`         | the robot a `Robot` wraps, with its names                    |
//! | `load`          | robot files through scara-io                                 |
//! | `robot`         | the `Robot` class: making one, its description and gravity   |
//! | `builder`       | robots built in Python: DH rows, `Robot.dh`, replacements    |
//! | `link`          | `scara.Link` and the shapes that make one                    |
//! | `parameters`    | a joint's parameters given as keywords                       |
//! | `values`        | parameter values: numbers, vectors, inertias, limits         |
//! | `views`         | read-only views of joints, links, limits; the DH table       |
//! | `display`       | the robot as a table (repr, HTML) and as TOML or URDF text   |
//! | `rtb`           | `Robot.from_rtb`: a Robotics Toolbox `DHRobot`               |
//! | `identification`| regressor, base parameters, `identify`, `excitation`         |
//! | `dynamics`      | `Robot`'s dynamics methods                                   |
//! | `kinematics`    | `Robot`'s kinematics methods                                 |
//! | `ik`            | `Robot.ik` and `IkResult`: poses to joint positions          |
//! | `simulation`    | `Robot.prescribed` and `Robot.simulate`                      |
//! | `motion`        | motions as Python objects                                    |
//! | `torque`        | torque inputs as Python objects                              |
//! | `results`       | the results of a run over time                               |
//! | `codegen`       | `Robot.codegen`: code specialised to the robot, as texts     |
//! | `compute`       | one method call over one state or a batch                    |
//! | `batch`         | a batch split across cores, one workspace per thread         |
//! | `states`        | joint-state and array arguments                              |
//! | `out`           | the `out=` argument: a result written in place               |
//! | `frames`        | the frame argument of `jacobian`                             |
//! | `layout`        | column-major to row-major                                    |
//! | `limits`        | memory a call may ask for, how often it looks for Ctrl-C     |
//! | `pickle`        | the pickled form of a robot                                  |
//! | `errors`        | the exceptions and the mapping of core errors to them       |

use pyo3::prelude::*;
use pyo3::types::PyTuple;

mod batch;
mod builder;
mod cartesian;
mod codegen;
mod compute;
mod derivatives;
mod display;
mod dynamics;
mod errors;
mod external;
mod frames;
mod identification;
mod ik;
mod kinematics;
mod layout;
mod limits;
mod link;
mod load;
mod model;
mod motion;
mod names;
mod out;
mod parameters;
mod pickle;
mod results;
mod robot;
mod rtb;
mod simulation;
mod states;
mod torque;
mod values;
mod views;

/// Robot dynamics for serial manipulators: inverse dynamics by Recursive
/// Newton-Euler and Euler-Lagrange, mass matrix, Coriolis and gravity terms,
/// kinematics, one state or a batch.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<link::PyLink>()?;
    m.add_class::<builder::PyRow>()?;
    m.add_class::<builder::Revolute>()?;
    m.add_class::<builder::Prismatic>()?;
    m.add_class::<views::JointView>()?;
    builder::PyRow::add_parameters(&m.py().get_type::<builder::PyRow>())?;
    views::JointView::add_parameters(&m.py().get_type::<views::JointView>())?;
    let parameters: Vec<&str> = scara_io::parameters::PARAMETERS.iter().map(|p| p.python_name()).collect();
    m.add("JOINT_PARAMETERS", PyTuple::new(m.py(), parameters)?)?;
    m.add("UNITS", units(m.py())?)?;
    m.add_class::<views::LimitsView>()?;
    m.add_function(wrap_pyfunction!(link::rod, m)?)?;
    m.add_function(wrap_pyfunction!(link::cylinder, m)?)?;
    m.add_function(wrap_pyfunction!(link::cuboid, m)?)?;
    m.add_function(wrap_pyfunction!(link::sphere, m)?)?;
    m.add_class::<motion::Motion>()?;
    m.add_class::<motion::ConstantAcceleration>()?;
    m.add_class::<motion::Waypoints>()?;
    m.add_class::<motion::Samples>()?;
    m.add_class::<cartesian::CartesianPath>()?;
    m.add_class::<torque::RecordedTorque>()?;
    m.add_class::<torque::ComputedTorque>()?;
    m.add_class::<ik::IkResult>()?;
    m.add_class::<results::Trajectory>()?;
    m.add_class::<results::PrescribedResult>()?;
    m.add_class::<results::SimulationResult>()?;
    m.add_class::<results::Summary>()?;
    m.add_class::<identification::PyBaseParameters>()?;
    m.add_class::<identification::PyIdentification>()?;
    m.add_class::<identification::PyExcitation>()?;
    m.add_function(wrap_pyfunction!(identification::identify, m)?)?;
    m.add_function(wrap_pyfunction!(identification::identify_from_samples, m)?)?;
    m.add_function(wrap_pyfunction!(identification::excitation, m)?)?;
    errors::register(m)?;
    errors::quiet_panics();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("CAPACITY", scara_io::CAPACITY)?;
    Ok(())
}

/// `UNITS[quantity][joint type]`: the SI unit of a joint's q, qd, qdd and
/// tau, and of each joint parameter, as scara-io gives them to every front end.
fn units(py: Python<'_>) -> PyResult<Bound<'_, pyo3::types::PyDict>> {
    use scara_core::{JointType, Quantity};
    let units = pyo3::types::PyDict::new(py);
    let state = [
        ("q", Quantity::Position),
        ("qd", Quantity::Velocity),
        ("qdd", Quantity::Acceleration),
        ("tau", Quantity::Torque),
    ];
    let parameters = scara_io::parameters::PARAMETERS.iter().map(|p| (p.python_name(), p.quantity));
    for (name, quantity) in state.into_iter().chain(parameters) {
        let by_type = pyo3::types::PyDict::new(py);
        for kind in [JointType::Revolute, JointType::Prismatic] {
            by_type.set_item(scara_io::joint_type_name(kind), scara_io::parameters::unit(quantity, kind))?;
        }
        units.set_item(name, by_type)?;
    }
    Ok(units)
}
