//! The figure of `granshear fit --plot`: data (dots) and best fit (line) on the left,
//! residuals data − fit (dots, about a zero line) on the right.
//!
//! Drawn by the project's figure writer, [`crate::report::figure`] (which imports nothing
//! above the model's parameters, the error type and the number format, so this import
//! makes no layer cycle): the same print size, fonts, palette, round ticks and legend
//! placement as the report's figures; `granshear fit --plot FILE` writes SVG, PDF or PNG
//! by the file's extension. Tested by the doctest below and by `tests/fit.rs`, which
//! writes a `--plot` figure through the CLI.

use crate::error::Result;
use crate::report::figure::{Figure, Panel, Role, Series};

/// What the two panels show.
///
/// ```
/// use granshear::fit::plot::{two_panels, FitFigure};
/// let f = FitFigure { title: "t".into(), x_label: "x".into(), y_label: "y".into(),
///     data: vec![(0.0, 1.0), (1.0, 2.1)], fit: vec![(0.0, 1.0), (1.0, 2.0)],
///     residuals: vec![(0.0, 0.0), (1.0, 0.1)] };
/// let svg = two_panels(&f)?;
/// assert!(svg.starts_with("<svg") && svg.contains("<circle"));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FitFigure {
    /// The title over both panels, in the figure writer's label markup.
    pub title: String,
    /// The x-axis label, in the label markup.
    pub x_label: String,
    /// The fitted quantity's label, in the label markup.
    pub y_label: String,
    /// The data points.
    pub data: Vec<(f64, f64)>,
    /// The best-fit curve.
    pub fit: Vec<(f64, f64)>,
    /// Data − fit at the data points.
    pub residuals: Vec<(f64, f64)>,
}

impl FitFigure {
    /// The figure as data: two panels side by side, the data as unjoined dots.
    ///
    /// ```
    /// use granshear::fit::plot::FitFigure;
    /// let f = FitFigure { title: "t".into(), x_label: "x".into(), y_label: "y".into(),
    ///     data: vec![(0.0, 1.0)], fit: vec![(0.0, 1.0)], residuals: vec![(0.0, 0.0)] };
    /// let figure = f.figure();
    /// assert_eq!(figure.panels.len(), 2);
    /// assert!(figure.panels[0].series[0].marked && !figure.panels[0].series[0].joined);
    /// ```
    pub fn figure(&self) -> Figure {
        // The zero line spans the data's x range, so that it adds nothing to the axis.
        let (low, high) = self
            .residuals
            .iter()
            .map(|p| p.0)
            .filter(|x| x.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
        let mut residual_series =
            vec![Series::new("data − fit", self.residuals.clone()).with_role(Role::Data)];
        if low <= high {
            residual_series.push(Series::new("zero", vec![(low, 0.0), (high, 0.0)]).with_role(Role::Law));
        }
        Figure::new(
            self.title.clone(),
            vec![
                Panel::new(
                    self.x_label.clone(),
                    self.y_label.clone(),
                    vec![
                        Series::new("data", self.data.clone()).with_role(Role::Data),
                        Series::new("best fit", self.fit.clone()).with_role(Role::Fit),
                    ],
                ),
                Panel::new(self.x_label.clone(), format!("data − fit, {}", self.y_label), residual_series),
            ],
        )
    }
}

/// The SVG of a [`FitFigure`], two panels side by side at page width (17 cm); for a PDF
/// or a PNG, [`FitFigure::figure`] and [`Figure::render`].
///
/// Errors if no point is finite ([`crate::Error::Render`], from the figure writer).
pub fn two_panels(figure: &FitFigure) -> Result<String> {
    figure.figure().to_svg()
}
