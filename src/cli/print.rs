//! Every byte the command line prints goes through here, never through `print!`/`println!`
//! (which panic when stdout is closed or full).
//!
//! - Standard output: [`out`] and [`outln`]. A closed pipe (EPIPE, `wovenfold ... | head`)
//!   means nobody reads any more: that and every later print is dropped quietly and the
//!   command ends as it would have (its files written, its exit code kept). Any other write
//!   error (a full disk, `>/dev/full`) is a one-line error, exit code 2.
//! - Standard error: [`err_line`], best effort: if even that cannot be written there is nobody
//!   left to tell, and the exit code says it.

use super::CliError;
use std::io::{ErrorKind, Write};
use std::sync::atomic::{AtomicBool, Ordering};

/// Set once standard output turned out to be a closed pipe.
static STDOUT_GONE: AtomicBool = AtomicBool::new(false);

/// Prints `text` to standard output as it is.
pub fn out(text: &str) -> Result<(), CliError> {
    if STDOUT_GONE.load(Ordering::Relaxed) {
        return Ok(());
    }
    let mut o = std::io::stdout().lock();
    match o.write_all(text.as_bytes()).and_then(|_| o.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => {
            STDOUT_GONE.store(true, Ordering::Relaxed);
            Ok(())
        }
        Err(e) => Err(CliError::input(format!(
            "cannot write to standard output: {e}"
        ))),
    }
}

/// Prints `text` and a newline to standard output.
pub fn outln(text: impl std::fmt::Display) -> Result<(), CliError> {
    out(&format!("{text}\n"))
}

/// Prints one line to standard error, ignoring failure.
pub fn err_line(text: &str) {
    let mut e = std::io::stderr().lock();
    let _ = e
        .write_all(format!("{}\n", text.trim_end()).as_bytes())
        .and_then(|_| e.flush());
}
