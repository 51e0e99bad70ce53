//! The `wovenfold` command line: flag parsing and glue over the library. Every command turns
//! its flags into validated library values, calls the library, and writes files atomically.
//! Exit codes: 0 success, 1 a check failed (e.g. `check` on an unclean mesh), 2 bad input or a
//! file that cannot be written. Errors are one line on standard error; nothing panics on a
//! closed or full standard output (see `cli::print`).

mod cli;

fn main() {
    let argv: Vec<String> = std::env::args_os()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let code = match cli::parse(&argv) {
        Ok(args) => match cli::run(args) {
            Ok(code) => code,
            Err(e) => {
                cli::print::err_line(&format!("wovenfold: {}", e.message.replace('\n', " ")));
                e.code
            }
        },
        Err(code) => code,
    };
    std::process::exit(code);
}
