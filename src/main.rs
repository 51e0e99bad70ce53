//! The `wovenfold` command line: flag parsing and glue over the library. Every command turns
//! its flags into validated library values, calls the library, and writes files atomically.
//! Exit codes: 0 success, 1 a check failed (e.g. `check` on an unclean mesh), 2 bad input.

mod cli;

use clap::Parser;

fn main() {
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("wovenfold: {}", e.message.replace('\n', " "));
            std::process::exit(e.code);
        }
    }
}
