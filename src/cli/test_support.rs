//! Functions shared by the subcommands' unit tests.

use clap::{Args, Command, FromArgMatches};

/// Parses `argv` (without the program name) as the arguments `A` of one subcommand.
pub fn parse<A: Args + FromArgMatches>(argv: &[&str]) -> Result<A, clap::Error> {
    let matches = A::augment_args(Command::new("dsm-test"))
        .try_get_matches_from(std::iter::once("dsm-test").chain(argv.iter().copied()))?;
    A::from_arg_matches(&matches)
}

/// The shipped Fig. 4 rotor file.
pub fn fig4() -> String {
    format!(
        "{}/rotors/raffa-vatta-fig4.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}
