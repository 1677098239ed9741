//! Numbers as text for tables: the shortest decimal that reads back to the same `f64`.
//!
//! Rust's `{}` never uses an exponent (`4.9185e-19` prints as 36 characters) and `{:e}`
//! always does (`0.5` prints as `5e-1`); both print the shortest digits that round-trip.
//! [`shortest`] takes whichever text is shorter, so CSV cells stay short at any magnitude
//! and parse back bit for bit. Both the profile CSV (`numeric::profile`) and the figure
//! CSV (`report::figure`) use it, and [`csv_text`], the one CSV writer (the `csv` crate); tested by its doctest and `tests/figures.rs` (round trip
//! of random bit patterns).
//!
//! [`suggest`] finds the names close to a mistyped one, for every unknown-name error.

pub mod suggest;

/// The shorter of `{v}` and `{v:e}`, both shortest round-trip: `0.5`, `1e-3`, `4.9185e-19`,
/// `100`, `1e20`.
///
/// ```
/// use granshear::format::shortest;
/// assert_eq!(shortest(0.5), "0.5");
/// assert_eq!(shortest(0.0), "0");
/// assert_eq!(shortest(1e20), "1e20");
/// assert_eq!(shortest(0.0000000000000000004918500705361256), "4.918500705361256e-19");
/// assert_eq!(shortest(-2.5e-7).parse::<f64>(), Ok(-2.5e-7));
/// ```
pub fn shortest(v: f64) -> String {
    let plain = format!("{v}");
    let exponent = format!("{v:e}");
    if exponent.len() < plain.len() {
        exponent
    } else {
        plain
    }
}

/// `v` rounded to `digits` significant digits, in the shorter of plain and exponent form
/// (`29.8`, `1e-7`, `1e308`): the degrees of an angle computed from radians
/// (`29.799999999999997`) print as the degrees the user typed.
///
/// ```
/// use granshear::format::rounded;
/// assert_eq!(rounded(29.799999999999997, 7), "29.8");
/// assert_eq!(rounded(1.0000000000000002e-7, 7), "1e-7");
/// assert_eq!(rounded(1e308, 7), "1e308");
/// assert_eq!(rounded(f64::INFINITY, 7), "inf");
/// ```
pub fn rounded(v: f64, digits: usize) -> String {
    let text = format!("{:.*e}", digits.max(1) - 1, v);
    shortest(text.parse().unwrap_or(v))
}

/// Rows of text cells as RFC 4180 CSV: a cell holding a comma, a quote or a line break is
/// quoted, quotes inside doubled. Rows are written as given (they may differ in length).
///
/// ```
/// let text = granshear::format::csv_text(&[vec!["a,b".to_string(), "1".to_string()]]);
/// assert_eq!(text, "\"a,b\",1\n");
/// ```
pub fn csv_text(rows: &[Vec<String>]) -> String {
    let mut writer = csv::WriterBuilder::new()
        .flexible(true)
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    for row in rows {
        // Writing to memory has no I/O to fail.
        writer.write_record(row).expect("a CSV record written to memory");
    }
    let bytes = writer.into_inner().map_err(|e| e.into_error()).expect("a CSV buffer in memory");
    // The cells are Rust strings, so the bytes are UTF-8.
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::shortest;

    #[test]
    fn numbers_round_trip_in_the_shorter_form() {
        for (x, want) in
            [(0.5, "0.5"), (1e-300, "1e-300"), (145.0833, "145.0833"), (1e20, "1e20"), (0.0, "0")]
        {
            assert_eq!(shortest(x), want);
        }
        for x in [std::f64::consts::PI * 1e-200, 1.0 / 3.0, 6.02e23, -2.5e-7, f64::MIN_POSITIVE] {
            assert_eq!(shortest(x).parse::<f64>().unwrap(), x);
        }
    }
}
