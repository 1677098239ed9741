//! Axes: the drawn range of the data, and ticks at round values with one number format per
//! axis.
//!
//! Linear ticks are integer multiples k·s of a step s ∈ {1, 2, 5}·10ⁿ, computed as k·m/10⁻ⁿ
//! (or k·m·10ⁿ) so that each is the double nearest the decimal it is labelled with, and
//! labelled with the step's decimals, and zero as `0`, never `-7e-18`. Log ticks are powers of ten,
//! labelled `10^{n}` (drawn as 10ⁿ), with 2–9 × 10ⁿ as unlabelled minor ticks; an axis
//! spanning less than two decades gets 1–2–5 ticks instead, all in one format.

use crate::error::{Error, Result};

/// One tick: where it is and what it says (in the label markup of
/// [`super::markup`]); an empty label is a minor tick.
#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    /// The data value.
    pub value: f64,
    /// The label, `""` for a minor tick.
    pub label: String,
}

/// The drawn range of one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// The value at the low end (left or bottom).
    pub low: f64,
    /// The value at the high end.
    pub high: f64,
    /// Logarithmic.
    pub log: bool,
}

impl Axis {
    /// The range of `values` with a margin of 3 % of the span (of the log span on a log
    /// axis) on each side; zeros on a log axis are left out (they are drawn at the floor,
    /// below a band of 6 % of the span more), a negative value on a log axis is an error.
    ///
    /// ```
    /// use granshear::report::figure::axis::Axis;
    /// let a = Axis::fit([1.0, 100.0, 0.0].into_iter(), true)?;
    /// assert!(a.low < 1.0 && a.high > 100.0);
    /// assert!(Axis::fit([-1.0, 1.0].into_iter(), true).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn fit(values: impl Iterator<Item = f64>, log: bool) -> Result<Axis> {
        let mut range = (f64::INFINITY, f64::NEG_INFINITY);
        let mut zeros = false;
        for v in values.filter(|v| v.is_finite()) {
            if log && v < 0.0 {
                return Err(Error::Render {
                    what: "a log axis".to_string(),
                    message: format!("a negative value {v} cannot be drawn"),
                });
            }
            if log && v == 0.0 {
                zeros = true;
                continue;
            }
            range = (range.0.min(v), range.1.max(v));
        }
        let (low, high) = range;
        if !(low.is_finite() && high.is_finite()) {
            return Err(Error::Render {
                what: "a panel".to_string(),
                message: "no finite points to draw".to_string(),
            });
        }
        if log {
            let (a, b) = (low.log10(), high.log10());
            let pad = (0.03 * (b - a)).max(0.05);
            // Exact zeros stand on the floor: a band below the data keeps them apart from it.
            let floor = if zeros { pad + (0.06 * (b - a)).max(0.3) } else { pad };
            return Ok(Axis { low: 10f64.powf(a - floor), high: 10f64.powf(b + pad), log });
        }
        let pad = if high > low { 0.03 * (high - low) } else { 0.5 * low.abs().max(1.0) };
        Ok(Axis { low: low - pad, high: high + pad, log })
    }

    /// Where `v` falls along the axis, 0 at `low` and 1 at `high`.
    ///
    /// ```
    /// use granshear::report::figure::axis::Axis;
    /// let a = Axis { low: 1.0, high: 100.0, log: true };
    /// assert!((a.fraction(10.0) - 0.5).abs() < 1e-15);
    /// ```
    pub fn fraction(&self, v: f64) -> f64 {
        if self.log {
            (v.ln() - self.low.ln()) / (self.high.ln() - self.low.ln())
        } else {
            (v - self.low) / (self.high - self.low)
        }
    }

    /// The ticks inside the range, in increasing order.
    ///
    /// ```
    /// use granshear::report::figure::axis::Axis;
    /// let labels: Vec<String> = Axis { low: -0.051, high: 0.002, log: false }
    ///     .ticks().into_iter().map(|t| t.label).collect();
    /// assert_eq!(labels, ["−0.05", "−0.04", "−0.03", "−0.02", "−0.01", "0"]);
    /// let log: Vec<String> = Axis { low: 0.05, high: 2e5, log: true }
    ///     .ticks().into_iter().map(|t| t.label).filter(|l| !l.is_empty()).collect();
    /// assert_eq!(log, ["10^{−1}", "10^{0}", "10^{1}", "10^{2}", "10^{3}", "10^{4}", "10^{5}"]);
    /// assert!(Axis { low: 1.1, high: 1.9, log: true }.ticks().len() >= 3);
    /// ```
    pub fn ticks(&self) -> Vec<Tick> {
        if self.log {
            log_ticks(self.low, self.high)
        } else {
            linear_ticks(self.low, self.high)
        }
    }
}

/// m·10ⁿ as the double nearest that decimal.
fn scaled(m: i64, n: i32) -> f64 {
    if n >= 0 {
        m as f64 * 10f64.powi(n)
    } else {
        m as f64 / 10f64.powi(-n)
    }
}

/// The minus sign of typeset numbers.
fn signed(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => text,
    }
}

fn linear_ticks(low: f64, high: f64) -> Vec<Tick> {
    let raw = (high - low) / 5.0;
    let mut n = raw.log10().floor() as i32;
    let mantissa = raw / 10f64.powi(n);
    let m: i64 = match mantissa {
        x if x < 1.5 => 1,
        x if x < 3.5 => 2,
        x if x < 7.5 => 5,
        _ => {
            n += 1;
            1
        }
    };
    let step = scaled(m, n);
    let (first, last) = ((low / step).ceil() as i64, (high / step).floor() as i64);
    let values: Vec<f64> = (first..=last).map(|k| scaled(k * m, n)).collect();
    let largest = values.iter().fold(0f64, |a, v| a.max(v.abs()));
    let fixed = largest < 1e5 && n >= -4;
    values
        .into_iter()
        .map(|value| {
            let label = if value == 0.0 {
                "0".to_string()
            } else if fixed {
                signed(format!("{value:.*}", (-n).max(0) as usize))
            } else {
                scientific(value, n)
            };
            Tick { value, label }
        })
        .collect()
}

/// `m×10^{e}` with the digits the step `10^{step_exponent}` resolves; `0` for zero.
fn scientific(value: f64, step_exponent: i32) -> String {
    if value == 0.0 {
        return "0".to_string();
    }
    let e = value.abs().log10().floor() as i32;
    let digits = (e - step_exponent).max(0) as usize;
    let mantissa = format!("{:.*}", digits, value / 10f64.powi(e));
    signed(format!("{mantissa}×10^{{{}}}", signed(e.to_string())))
}

fn log_ticks(low: f64, high: f64) -> Vec<Tick> {
    let (a, b) = (low.log10(), high.log10());
    let (first, last) = (a.ceil() as i32, b.floor() as i32);
    let decades = last - first + 1;
    if decades >= 2 {
        let stride = [1, 2, 3, 5, 10, 20, 50, 100].into_iter().find(|s| decades / s <= 8).unwrap_or(100);
        let mut ticks = Vec::new();
        for n in (first - 1)..=last {
            let decade = scaled(1, n);
            if n >= first && n.rem_euclid(stride) == 0 {
                ticks.push(Tick { value: decade, label: format!("10^{{{}}}", signed(n.to_string())) });
            }
            if stride == 1 && decades <= 6 {
                ticks.extend(
                    (2..10)
                        .map(|m| scaled(m, n))
                        .filter(|v| (low..=high).contains(v))
                        .map(|value| Tick { value, label: String::new() }),
                );
            }
        }
        ticks.sort_by(|x, y| x.value.total_cmp(&y.value));
        return ticks;
    }
    // Less than two decades: 1–2–5 (or every digit) times the powers of ten in range.
    let candidates = |mantissas: &[i64]| -> Vec<(i64, i32)> {
        ((a.floor() as i32)..=(b.ceil() as i32))
            .flat_map(|n| mantissas.iter().map(move |&m| (m, n)))
            .filter(|&(m, n)| (low..=high).contains(&scaled(m, n)))
            .collect()
    };
    let mut chosen = candidates(&[1, 2, 5]);
    if chosen.len() < 3 {
        chosen = candidates(&[1, 2, 3, 4, 5, 6, 7, 8, 9]);
    }
    if chosen.len() < 2 {
        // A narrow range inside one decade (1.1 to 1.9): linear ticks, placed on the log scale.
        return linear_ticks(low, high);
    }
    let fixed = chosen.iter().all(|&(m, n)| (1e-3..1e5).contains(&scaled(m, n)));
    chosen
        .into_iter()
        .map(|(m, n)| {
            let value = scaled(m, n);
            let label = if fixed {
                format!("{:.*}", (-n).max(0) as usize, value)
            } else {
                format!("{m}×10^{{{}}}", signed(n.to_string()))
            };
            Tick { value, label }
        })
        .collect()
}
