//! An error as every client words it: one line, at most [`MAX_MESSAGE_CHARS`] characters.
//!
//! Why here: the CLI prints it after `granshear: `, the explorer answers it in a 400's
//! `{"error": …}`; worded once, the two cannot differ. What: [`message`], which adds the
//! nearest names ([`crate::format::suggest`]) to an unknown quantity and cuts a long line
//! at a word. Tested by the doctest
//! and by `tests/serve.rs` (the explorer's 400s against the CLI's stderr).

use crate::eval::Quantity;
use crate::Error;

/// The longest message: the CLI's 200-character line less its `granshear: ` prefix.
pub const MAX_MESSAGE_CHARS: usize = 189;

/// `error` on one line as the clients show it.
///
/// ```
/// use granshear::{api::{eval, message, Settings}, Error};
/// let e = eval("heap-flx", &Settings::new()).unwrap_err();
/// assert!(message(&e).contains("did you mean heap-flux"));
/// ```
pub fn message(error: &Error) -> String {
    let text = match error {
        Error::UnknownQuantity { name, .. } => format!(
            "unknown quantity `{}`{} (`granshear quantities` lists all {})",
            one_line(name, 40),
            crate::format::suggest::did_you_mean(name, Quantity::ALL.iter().map(|q| q.name())),
            Quantity::ALL.len()
        ),
        other => other.to_string(),
    };
    one_line(&text, MAX_MESSAGE_CHARS)
}

/// `text` on one line, cut to at most `max` characters at a word boundary, with `…`.
///
/// ```
/// use granshear::api::one_line;
/// assert_eq!(one_line("a b\nc", 10), "a b c");
/// assert_eq!(one_line(&"word ".repeat(20), 12), "word word…");
/// ```
pub fn one_line(text: &str, max: usize) -> String {
    let flat: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    if flat.chars().count() <= max {
        return flat;
    }
    let cut: String = flat.chars().take(max - 1).collect();
    let at_word = cut.rfind(' ').filter(|&i| i > max / 2).map_or(cut.as_str(), |i| &cut[..i]);
    format!("{}…", at_word.trim_end_matches([',', ';', ':']))
}
