//! Flag parsing plumbing: numeric flags that take negative values (so that `--b -1e-3`,
//! `--a -inf` or `--copies -1` reach the range check instead of being read as flags), whole
//! numbers parsed as signed and range-checked ([`ranged`]), and clap's errors rewritten as
//! one line with a flag suggestion only where it is a plausible typo ([`one_line`]).

use clap::Command;
use clap::error::{ContextKind, ContextValue, ErrorKind};
use std::any::TypeId;

/// A whole-number flag in `lo..=hi`: parsed as a signed number first, so a negative or huge
/// value is reported with the allowed range rather than as a parse failure.
pub fn ranged<T>(lo: i128, hi: i128) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync
where
    T: TryFrom<i128> + Clone + Send + Sync + 'static,
{
    move |s: &str| {
        let range = format!("allowed {lo}..={hi}");
        let v: i128 = s
            .trim()
            .parse()
            .map_err(|_| format!("is not a whole number: {range}"))?;
        if v < lo || v > hi {
            return Err(format!("is out of range: {range}"));
        }
        T::try_from(v).map_err(|_| format!("is out of range: {range}"))
    }
}

/// Value types whose flags accept a leading `-` (negative numbers, `-inf`).
fn is_numeric(id: &clap::builder::ValueParser) -> bool {
    let t = id.type_id();
    [
        TypeId::of::<f64>(),
        TypeId::of::<f32>(),
        TypeId::of::<i8>(),
        TypeId::of::<i16>(),
        TypeId::of::<i32>(),
        TypeId::of::<i64>(),
        TypeId::of::<i128>(),
        TypeId::of::<isize>(),
        TypeId::of::<u8>(),
        TypeId::of::<u16>(),
        TypeId::of::<u32>(),
        TypeId::of::<u64>(),
        TypeId::of::<u128>(),
        TypeId::of::<usize>(),
    ]
    .into_iter()
    .any(|n| t == n)
}

/// Lets every numeric option of `cmd` and its subcommands take values starting with `-`
/// (also those added later by other commands: nothing to remember per flag).
pub fn harden(cmd: Command) -> Command {
    let numeric: Vec<clap::Id> = cmd
        .get_arguments()
        .filter(|a| !a.is_positional() && is_numeric(a.get_value_parser()))
        .map(|a| a.get_id().clone())
        .collect();
    let mut cmd = cmd;
    for id in numeric {
        cmd = cmd.mut_arg(id, |a| a.allow_hyphen_values(true));
    }
    let subs: Vec<String> = cmd
        .get_subcommands()
        .map(|s| s.get_name().to_string())
        .collect();
    for s in subs {
        cmd = cmd.mut_subcommand(s, harden);
    }
    cmd
}

fn context(e: &clap::Error, kind: ContextKind) -> Option<String> {
    match e.get(kind)? {
        ContextValue::String(s) => Some(s.clone()),
        ContextValue::Strings(v) => Some(v.join(", ")),
        other => Some(other.to_string()),
    }
}

/// The subcommand named on the command line, if any.
fn subcommand<'a>(cmd: &'a Command, argv: &[String]) -> Option<&'a Command> {
    argv.iter()
        .skip(1)
        .find_map(|a| cmd.get_subcommands().find(|s| s.get_name() == a))
}

/// The closest name to `typed` among `names`, if it is a plausible typo: at most one edit
/// per three letters (at least one, and never every letter), or `typed` (3 letters or more)
/// begins the name.
pub fn suggest<'a>(typed: &str, names: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    names
        .into_iter()
        .filter_map(|n| {
            let d = strsim::levenshtein(typed, n);
            let len = n.chars().count();
            let close = d <= (len / 3).max(1) && d < len;
            let prefix = typed.chars().count() >= 3 && n.starts_with(typed);
            (close || prefix).then_some((if prefix { 0 } else { d }, n))
        })
        .min()
        .map(|(_, n)| n)
}

/// A clap error as one line, naming the flag and the value; `argv` finds the subcommand.
pub fn one_line(e: &clap::Error, cmd: &Command, argv: &[String]) -> String {
    let sub = subcommand(cmd, argv);
    let help = match sub {
        Some(s) => format!("see 'wovenfold {} --help'", s.get_name()),
        None => "see 'wovenfold --help'".to_string(),
    };
    match e.kind() {
        ErrorKind::UnknownArgument => {
            let arg = context(e, ContextKind::InvalidArg).unwrap_or_default();
            let bare = arg.trim_start_matches('-');
            let bare = bare.split('=').next().unwrap_or(bare);
            let scope = sub.unwrap_or(cmd);
            let longs = scope.get_arguments().filter_map(|a| a.get_long());
            match suggest(bare, longs.chain(["help"])) {
                Some(s) if arg.starts_with("--") => {
                    format!("unexpected argument '{arg}': did you mean '--{s}'? ({help})")
                }
                _ => format!("unexpected argument '{arg}' ({help})"),
            }
        }
        ErrorKind::InvalidSubcommand => {
            let arg = context(e, ContextKind::InvalidSubcommand).unwrap_or_default();
            let names = cmd.get_subcommands().map(|s| s.get_name());
            match suggest(&arg, names) {
                Some(s) => format!("unknown command '{arg}': did you mean '{s}'? ({help})"),
                None => format!("unknown command '{arg}' ({help})"),
            }
        }
        ErrorKind::ValueValidation | ErrorKind::InvalidValue => {
            let arg = context(e, ContextKind::InvalidArg).unwrap_or_default();
            let flag = arg.split_whitespace().next().unwrap_or(&arg).to_string();
            let value = context(e, ContextKind::InvalidValue).unwrap_or_default();
            let reason = match (std::error::Error::source(e), e.kind()) {
                (Some(s), _) => s.to_string(),
                (None, ErrorKind::InvalidValue) => match context(e, ContextKind::ValidValue) {
                    Some(v) => format!("allowed {v}"),
                    None => "a value is needed".to_string(),
                },
                (None, _) => String::new(),
            };
            let negative = value.trim_start().starts_with('-');
            let reason = if negative && reason.contains("invalid digit") {
                "is out of range: allowed whole numbers >= 0".to_string()
            } else {
                reason
            };
            if value.is_empty() {
                format!("{flag} needs a value ({help})")
            } else if reason.starts_with("is ") {
                format!("{flag} = {value} {reason}")
            } else {
                format!("{flag} = {value}: {reason}")
            }
        }
        _ => {
            let text = e.render().to_string();
            let text = text
                .split("\nUsage:")
                .next()
                .unwrap_or(&text)
                .split("For more information")
                .next()
                .unwrap_or(&text);
            let text = text.trim().trim_start_matches("error:").trim();
            let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
            format!("{text} ({help})")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_are_plausible_typos_only() {
        let flags = [
            "a", "b", "smooth", "scheme", "size", "stats", "part", "output",
        ];
        assert_eq!(suggest("bogus", flags), None);
        assert_eq!(suggest("smoth", flags), Some("smooth"));
        assert_eq!(suggest("sise", flags), Some("size"));
        assert_eq!(suggest("stat", flags), Some("stats"));
        assert_eq!(suggest("out", flags), Some("output"));
        assert_eq!(suggest("c", flags), None);
        assert_eq!(suggest("zzzzzz", flags), None);
    }

    #[test]
    fn ranged_numbers_name_the_range() {
        let p = ranged::<u32>(0, 6);
        assert_eq!(p("3"), Ok(3));
        assert_eq!(p("-1").unwrap_err(), "is out of range: allowed 0..=6");
        assert_eq!(p("7").unwrap_err(), "is out of range: allowed 0..=6");
        assert!(p("1.5").unwrap_err().contains("whole number"));
        assert!(p("99999999999999999999999999999999999999999").is_err());
    }
}
