#![doc = include_str!("../README.md")]
//!
//! `scara-cli`: joint torques, kinematics and the Euler-Lagrange terms of
//! robots described in TOML or URDF files.
//!
//! Exit codes: 0 success, 1 a check that ran and failed, 2 bad input or usage
//! (or output that could not be written), 70 an internal error (a bug of
//! scara, told in one line, never as a Rust panic message or backtrace).

mod args;
mod commands;
mod cost;
mod destination;
mod failure;
mod internal;
mod joints;
mod plot;
mod render;
mod robot_input;

use std::process::ExitCode;

use clap::Parser;

use args::{Cli, Command};
use failure::Failure;
use render::{emit, Output, Plots};

/// Runs the command: its output, or why it failed (with the output of a check that ran).
fn run(cli: Cli) -> Result<Output, (Failure, Option<Output>)> {
    let format = cli.format.unwrap_or_default();
    let (plot, envelope) = match &cli.command {
        Command::Simulate(a) => (a.plot.clone(), a.plot_envelope.clone()),
        _ => (None, None),
    };
    let outputs = [("-o", cli.output.clone()), ("--plot", plot), ("--plot-envelope", envelope)];
    let written = outputs.iter().filter_map(|(flag, path)| Some((*flag, path.clone()?))).collect();
    robot_input::configure(&cli.robot_options, written).map_err(|f| (f, None))?;
    if let (Command::Convert(_), Some(_)) = (&cli.command, cli.format) {
        let message = "--format does not apply to convert: it writes the format of --to".to_string();
        return Err((Failure::Usage(message), None));
    }
    let inputs = cli.command.inputs();
    for (flag, path) in &outputs {
        destination::not_an_input(flag, path.as_deref(), &inputs).map_err(|f| (f, None))?;
    }
    let named: Vec<(&str, &std::path::Path)> =
        outputs.iter().filter_map(|(flag, path)| Some((*flag, path.as_deref()?))).collect();
    destination::distinct(&named).map_err(|f| (f, None))?;
    match cli.command {
        Command::Torques(a) if a.states.is_some() => {
            commands::states::run(&a, cli.output.as_deref(), format).map_err(|f| (f, None))
        }
        Command::Torques(a) => emit(commands::torques::run(&a), format),
        Command::Info(a) => emit(commands::info::run(&a.robot), format),
        Command::Fk(a) => emit(commands::kinematics::fk(&a), format),
        Command::Jacobian(a) => emit(commands::kinematics::jacobian(&a), format),
        Command::Ik(a) => commands::ik::run(&a, cli.output.as_deref(), format),
        Command::Terms(a) => emit(commands::terms::run(&a), format),
        Command::Check(a) => emit(commands::check::run(&a, cli.robot_options.strict), format),
        Command::Simulate(a) => {
            let (report, plots) = commands::simulate::run(&a).map_err(|f| (f, None))?;
            let output = if a.report { emit(Ok(report.sizing()), format) } else { emit(Ok(report), format) }?;
            Ok(Output { plots: Some(Box::new(Plots(plots))), ..output })
        }
        Command::Convert(a) => commands::convert::run(&a).map_err(|f| (f, None)),
        Command::Excite(a) => commands::excite::run(&a, cli.format).map_err(|f| (f, None)),
        Command::Identify(a) => commands::identify::run(&a, cli.output.as_deref(), format),
        Command::Codegen(a) => commands::codegen::run(&a, cli.output.as_deref(), format),
    }
}

fn main() -> ExitCode {
    internal::install_panic_hook();
    destination::remove_staged_on_signals();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let mut stderr = std::io::stderr().lock();
    // `-o -` is standard output, as `-` is standard input for `--states`.
    let to = cli.output.clone().filter(|p| !destination::is_stdout(p));
    match run(cli) {
        Ok(output) => ExitCode::from(if output.print(&mut stderr, to.as_deref()) { 0 } else { 2 }),
        Err((failure, output)) => {
            if let Some(output) = output {
                output.print(&mut stderr, to.as_deref());
            }
            failure.print(&mut stderr);
            ExitCode::from(failure.exit_code())
        }
    }
}
