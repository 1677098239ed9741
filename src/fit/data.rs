//! The data a fit reads: rows of swept inputs, a measured `value` and an optional `sigma`.
//!
//! A CSV file names its columns in a header row: one column per swept input (`theta`,
//! `z`, `s`, … — the code names of docs/MODEL.md), `value`, and optionally `sigma` (the
//! standard deviation of each value; the residuals are then divided by it). Every
//! malformed file is an [`Error::Input`] naming the file, the line and the column: a
//! missing `value`, a column that is neither an allowed input nor `value`/`sigma`, a
//! repeated column, a cell that is not a number, a non-finite number, a σ that is not
//! positive. Read with the `csv` crate (quoted fields, trimming, ragged rows refused).

use crate::error::{Error, Result};
use std::path::Path;

/// Fit data: `rows[i][k]` is swept input `columns[k]` at point i.
///
/// ```
/// use granshear::fit::data::Dataset;
/// let csv = "theta,value\n24,1.5\n25,2.0\n";
/// let data = Dataset::from_csv_reader(csv.as_bytes(), "inline", &["theta"])?;
/// assert_eq!(data.columns, vec!["theta"]);
/// assert_eq!((data.rows[1][0], data.values[1]), (25.0, 2.0));
/// assert!(data.sigma.is_none());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Dataset {
    /// The swept inputs' names, in column order.
    pub columns: Vec<String>,
    /// The swept inputs, one row per point.
    pub rows: Vec<Vec<f64>>,
    /// The measured values.
    pub values: Vec<f64>,
    /// Their standard deviations, if given.
    pub sigma: Option<Vec<f64>>,
    /// What the data are called in messages (the file's path, `data`, …).
    pub source: String,
    /// Where each row came from, so that a message about a row names the place a user
    /// can find it: the file's line, the row's position, or a DataFrame's index label.
    pub origins: Vec<Origin>,
}

/// Where one row of a [`Dataset`] came from.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Origin {
    /// A line of a file (1-based, the header counted).
    Line(usize),
    /// The row's position in data built in code (from 1).
    Row(usize),
    /// The index label of a pandas DataFrame's row, as Python prints it.
    Label(String),
}

impl Dataset {
    /// A dataset built in code, checked like a file (`source` names it in errors).
    ///
    /// ```
    /// use granshear::fit::data::Dataset;
    /// let bad = Dataset::new(vec!["z".into()], vec![vec![0.0]], vec![f64::NAN], None, "synthetic");
    /// assert!(bad.unwrap_err().to_string().contains("not finite"));
    /// ```
    pub fn new(
        columns: Vec<String>,
        rows: Vec<Vec<f64>>,
        values: Vec<f64>,
        sigma: Option<Vec<f64>>,
        source: &str,
    ) -> Result<Dataset> {
        let origins = (1..=rows.len()).map(Origin::Row).collect();
        Dataset::checked(columns, rows, values, sigma, source, origins)
    }

    /// The rows checked (lengths, finite numbers, σ > 0), each error at its row's origin.
    fn checked(
        columns: Vec<String>,
        rows: Vec<Vec<f64>>,
        values: Vec<f64>,
        sigma: Option<Vec<f64>>,
        source: &str,
        origins: Vec<Origin>,
    ) -> Result<Dataset> {
        let data = Dataset { columns, rows, values, sigma, source: source.to_string(), origins };
        let lengths = [data.values.len(), data.origins.len()];
        if data.rows.len() != data.values.len()
            || data.sigma.as_ref().is_some_and(|s| s.len() != data.values.len())
            || lengths[0] != lengths[1]
        {
            return Err(Error::Input {
                file: data.source,
                line: 0,
                message: "rows, values, sigma and row labels differ in length".to_string(),
            });
        }
        for (i, row) in data.rows.iter().enumerate() {
            if row.len() != data.columns.len() {
                return Err(
                    data.error_at(i, format!("{} inputs for {} columns", row.len(), data.columns.len()))
                );
            }
            let named = data.columns.iter().map(String::as_str).zip(row.iter().copied());
            let sigma = data.sigma.as_ref().map(|s| ("sigma", s[i]));
            for (name, v) in named.chain([("value", data.values[i])]).chain(sigma) {
                if !v.is_finite() {
                    return Err(data.error_at(i, format!("{name} = {v} is not finite")));
                }
                if name == "sigma" && v <= 0.0 {
                    return Err(data.error_at(i, format!("sigma = {v} is not positive")));
                }
            }
        }
        Ok(data)
    }

    /// An error about row `i`, placed where a user finds that row: `file:line: message`
    /// for a file, `data: row 4: message` for rows built in code, `data: index 30:
    /// message` for a DataFrame's row labelled 30.
    ///
    /// ```
    /// use granshear::fit::data::Dataset;
    /// let data = Dataset::from_csv_reader("theta,value\n24,1\n\n25,2\n".as_bytes(), "f.csv", &["theta"])?;
    /// assert_eq!(data.error_at(1, "theta is too large".into()).to_string(), "f.csv:4: theta is too large");
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn error_at(&self, i: usize, message: String) -> Error {
        let (line, message) = match self.origins.get(i) {
            Some(Origin::Line(line)) => (*line, message),
            Some(Origin::Row(row)) => (0, format!("row {row}: {message}")),
            Some(Origin::Label(label)) => (0, format!("index {label}: {message}")),
            None => (0, message),
        };
        Error::Input { file: self.source.clone(), line, message }
    }

    /// Data given as named columns (a pandas DataFrame, a dict of arrays): the same column
    /// rules as a file's header, all columns of one length, then checked like [`Dataset::new`]
    /// (`source` names it in errors, rows counted from 1).
    ///
    /// ```
    /// use granshear::fit::data::Dataset;
    /// let data = Dataset::from_columns(
    ///     vec![("value".into(), vec![1.0, 2.0]), ("theta".into(), vec![24.0, 25.0])], "data", &["theta"])?;
    /// assert_eq!((data.columns.clone(), data.rows[1][0]), (vec!["theta".to_string()], 25.0));
    /// let err = Dataset::from_columns(vec![("theta".into(), vec![24.0])], "data", &["theta"]).unwrap_err();
    /// assert!(err.to_string().contains("missing column `value`"));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_columns(columns: Vec<(String, Vec<f64>)>, source: &str, allowed: &[&str]) -> Result<Dataset> {
        Dataset::from_labelled_columns(columns, None, source, allowed)
    }

    /// [`Dataset::from_columns`] with each row's label (a DataFrame's index, as Python
    /// prints it), which messages about a row then name.
    ///
    /// ```
    /// use granshear::fit::data::Dataset;
    /// let columns = vec![("z".into(), vec![0.0, 1.0]), ("value".into(), vec![1.0, f64::NAN])];
    /// let err = Dataset::from_labelled_columns(columns, Some(vec!["10".into(), "30".into()]), "data", &["z"]);
    /// assert_eq!(err.unwrap_err().to_string(), "data: index 30: value = NaN is not finite");
    /// ```
    pub fn from_labelled_columns(
        columns: Vec<(String, Vec<f64>)>,
        labels: Option<Vec<String>>,
        source: &str,
        allowed: &[&str],
    ) -> Result<Dataset> {
        let error = |message: String| Error::Input { file: source.to_string(), line: 0, message };
        let header: Vec<String> = columns.iter().map(|c| c.0.clone()).collect();
        let value_at = check_header(&header, allowed).map_err(error)?;
        let n = columns[value_at].1.len();
        if let Some((name, c)) = columns.iter().find(|c| c.1.len() != n) {
            return Err(error(format!("column `{name}` has {} values, `value` has {n}", c.len())));
        }
        let sigma = columns.iter().find(|c| c.0 == "sigma").map(|c| c.1.clone());
        let inputs: Vec<&(String, Vec<f64>)> =
            columns.iter().filter(|c| c.0 != "value" && c.0 != "sigma").collect();
        let rows = (0..n).map(|i| inputs.iter().map(|c| c.1[i]).collect()).collect();
        let names = inputs.iter().map(|c| c.0.clone()).collect();
        let origins = match labels {
            Some(labels) => labels.into_iter().map(Origin::Label).collect(),
            None => (1..=n).map(Origin::Row).collect(),
        };
        Dataset::checked(names, rows, columns[value_at].1.clone(), sigma, source, origins)
    }

    /// Reads a CSV file (see the module doc); `allowed` lists the input columns it may have.
    ///
    /// ```
    /// let err = granshear::fit::data::Dataset::from_csv_path("no/such.csv".as_ref(), &["z"]);
    /// assert!(err.is_err());
    /// ```
    pub fn from_csv_path(path: &Path, allowed: &[&str]) -> Result<Dataset> {
        let name = path.display().to_string();
        let file = std::fs::File::open(path).map_err(|e| Error::io(&name, e))?;
        Dataset::from_csv_reader(file, &name, allowed)
    }

    /// Reads CSV text from any reader (`source` names it in errors).
    ///
    /// ```
    /// use granshear::fit::data::Dataset;
    /// let err = Dataset::from_csv_reader("theta,speed\n24,1\n".as_bytes(), "f.csv", &["theta"]).unwrap_err();
    /// assert!(err.to_string().contains("unknown column `speed`"));
    /// ```
    pub fn from_csv_reader<R: std::io::Read>(
        mut reader: R,
        source: &str,
        allowed: &[&str],
    ) -> Result<Dataset> {
        let error = |line: usize, message: String| Error::Input { file: source.to_string(), line, message };
        // The csv crate's own position of a record that follows a comment line points at
        // the comment (csv 1.3: line and byte both); the file's line, which a user looks
        // for, is the first line from there that is neither a comment nor blank.
        let mut bytes = Vec::new();
        reader.read_to_end(&mut bytes).map_err(|e| Error::io(source, e))?;
        let lines: Vec<&[u8]> = bytes.split(|&b| b == b'\n').collect();
        let skipped = |line: &[u8]| {
            let text = line.trim_ascii();
            text.is_empty() || text.starts_with(b"#")
        };
        let line_at = |position: Option<&csv::Position>| {
            position.map_or(0, |p| {
                let first = (p.line() as usize).saturating_sub(1);
                (first..lines.len()).find(|&k| !skipped(lines[k])).map_or(0, |k| k + 1)
            })
        };
        let mut csv =
            csv::ReaderBuilder::new().trim(csv::Trim::All).comment(Some(b'#')).from_reader(bytes.as_slice());
        let header: Vec<String> =
            csv.headers().map_err(|e| error(1, e.to_string()))?.iter().map(str::to_string).collect();
        let value_at = check_header(&header, allowed).map_err(|message| error(1, message))?;
        let sigma_at = header.iter().position(|c| c == "sigma");
        let input_at: Vec<usize> =
            (0..header.len()).filter(|&k| k != value_at && Some(k) != sigma_at).collect();
        let (mut rows, mut values, mut sigma, mut lines) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for record in csv.records() {
            let record = record.map_err(|e| error(line_at(e.position()), format!("malformed row: {e}")))?;
            let line = line_at(record.position());
            lines.push(Origin::Line(line));
            let cell = |k: usize| -> Result<f64> {
                let text = record.get(k).unwrap_or("");
                text.parse::<f64>()
                    .map_err(|_| error(line, format!("{} = `{text}` is not a number", header[k])))
                    .and_then(|v| {
                        if v.is_finite() {
                            Ok(v)
                        } else {
                            Err(error(line, format!("{} = {v} is not finite", header[k])))
                        }
                    })
            };
            rows.push(input_at.iter().map(|&k| cell(k)).collect::<Result<Vec<f64>>>()?);
            values.push(cell(value_at)?);
            if let Some(k) = sigma_at {
                // Checked here, where the file's own line (the header counted) is known.
                let v = cell(k)?;
                if v <= 0.0 {
                    return Err(error(line, format!("sigma = {v} is not positive")));
                }
                sigma.push(v);
            }
        }
        let columns = input_at.iter().map(|&k| header[k].clone()).collect();
        Dataset::checked(columns, rows, values, sigma_at.map(|_| sigma), source, lines)
    }
}

/// The column rules of a header: each name once, each an allowed input, `value` or
/// `sigma`, and `value` present; its position, or the message of the first broken rule.
fn check_header(header: &[String], allowed: &[&str]) -> std::result::Result<usize, String> {
    for (k, name) in header.iter().enumerate() {
        if header[..k].contains(name) {
            return Err(format!("column `{name}` appears twice"));
        }
        if !(name == "value" || name == "sigma" || allowed.contains(&name.as_str())) {
            let known = allowed.iter().copied().chain(["value", "sigma"]);
            return Err(format!(
                "unknown column `{name}`{}; allowed: {}, value, sigma",
                crate::format::suggest::did_you_mean(name, known),
                allowed.join(", ")
            ));
        }
    }
    header
        .iter()
        .position(|c| c == "value")
        .ok_or_else(|| "missing column `value` (the measured values)".to_string())
}
