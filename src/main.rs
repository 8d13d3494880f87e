//! `dsm`: exact rotordynamics by the dynamic stiffness method, command line.
#![forbid(unsafe_code)]

use dsm::cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let result = cli::app::run(std::env::args_os(), &mut out)
        .and_then(|()| std::io::Write::flush(&mut out).map_err(cli::error::CliError::from));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader has what it wanted (`dsm response ... | head`): a quiet end.
        Err(e) if e.is_closed_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            // Whatever was written before the error still reaches the reader.
            let _ = std::io::Write::flush(&mut out);
            cli::error::fail(&e)
        }
    }
}
