//! Figures as data (panels of labelled series) and their SVG and CSV renderings; the one
//! figure writer of the reports and the benches.
//!
//! A figure is computed first and drawn second, so that the same numbers go to the SVG and
//! the CSV, and nothing is written before everything has been computed.
//!
//! **SVG** ([`Figure::to_svg`], `svg.rs`): coordinates in fractions of a pixel (curves do
//! not stair-step), ticks at round values with one number format per axis (`axis.rs`),
//! the legend where it covers no curve or else below the axes, labels in a small markup
//! (`^{…}`, `_{…}`, `markup.rs`) drawn as raised and lowered `<tspan>`s, exact zeros on a
//! log axis drawn at the axis floor as open triangles with a legend note, and vertical
//! [`Marker`] lines. A reader renders it to PNG with
//! `python3 -c "import cairosvg; cairosvg.svg2png(url='f.svg', write_to='f.png')"`.
//!
//! **CSV** ([`Figure::to_csv`], `table.rs`): long form, one row per point, RFC 4180
//! quoting by the `csv` crate, numbers as the shortest text that reads back to the same
//! double ([`crate::format::shortest`]), labels as plain text (`h^(5/2)`, `Q_heap`). The
//! columns:
//!
//! | column | holds |
//! |---|---|
//! | `panel` | the panel, 1-based, left to right and row by row |
//! | `x_axis`, `y_axis` | the panel's axis labels, with units: what `x` and `y` are |
//! | `series` | the series' legend label |
//! | `parameter`, `parameter_value` | the swept input, name with unit, and its value (empty when not swept) |
//! | `x`, `y` | the point |
//!
//! so that `pandas.read_csv("fig2-heap-profiles.csv")` loads a figure in one line and
//! `df[df.panel == 1].pivot(columns="series", index="x", values="y")` gives one panel.
//!
//! Tested by the doctests here and by `tests/figures.rs`, which reads every committed
//! `reports/*.svg` and `reports/*.csv`: curves at fractional coordinates, CSVs that a CSV
//! parser loads with consistent rows and numeric x and y, labels with commas quoted.

pub mod axis;
pub mod markup;
mod svg;
pub mod table;

use crate::error::{Error, Result};

/// One curve.
///
/// ```
/// use granshear::report::figure::Series;
/// let s = Series::new("fit, θ = 25°", vec![(0.0, 1.0)]).dashed().with_parameter("θ (deg)", 25.0);
/// assert!(s.dashed);
/// assert_eq!(s.parameter, Some(("θ (deg)".to_string(), 25.0)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend entry, in the label markup (`^{…}`, `_{…}`).
    pub label: String,
    /// (x, y) points, in drawing order; a non-finite point breaks the curve.
    pub points: Vec<(f64, f64)>,
    /// Drawn dashed (the paper's fits are dashed).
    pub dashed: bool,
    /// A dot at every point as well as the line.
    pub marked: bool,
    /// Consecutive points joined by a line (false for data drawn as dots only).
    pub joined: bool,
    /// The swept input this series belongs to: its name with unit, and its value.
    pub parameter: Option<(String, f64)>,
    /// Takes the next colour even when dashed (a dashed curve otherwise shares the colour
    /// of the curve before it, as a fit shares its exact curve's).
    pub own_colour: bool,
}

impl Series {
    /// A solid, unmarked curve with no swept parameter.
    ///
    /// ```
    /// let s = granshear::report::figure::Series::new("V", vec![(0.0, 1.0), (1.0, 0.5)]);
    /// assert!(!s.dashed && s.parameter.is_none());
    /// ```
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            dashed: false,
            marked: false,
            joined: true,
            parameter: None,
            own_colour: false,
        }
    }

    /// The same curve, dashed.
    ///
    /// ```
    /// assert!(granshear::report::figure::Series::new("fit", vec![]).dashed().dashed);
    /// ```
    pub fn dashed(self) -> Series {
        Series { dashed: true, ..self }
    }

    /// The same curve with a dot at every point.
    ///
    /// ```
    /// assert!(granshear::report::figure::Series::new("a", vec![]).marked().marked);
    /// ```
    pub fn marked(self) -> Series {
        Series { marked: true, ..self }
    }

    /// The same curve in a colour of its own, dashed or not (another model beside the
    /// first, rather than its fit).
    ///
    /// ```
    /// assert!(granshear::report::figure::Series::new("μ(I)", vec![]).dashed().in_own_colour().own_colour);
    /// ```
    pub fn in_own_colour(self) -> Series {
        Series { own_colour: true, ..self }
    }

    /// The same points as dots only, not joined (measured data, residuals).
    ///
    /// ```
    /// let s = granshear::report::figure::Series::new("data", vec![]).points_only();
    /// assert!(s.marked && !s.joined);
    /// ```
    pub fn points_only(self) -> Series {
        Series { marked: true, joined: false, ..self }
    }

    /// The same curve, tagged with the swept input `name` (with its unit) at `value`.
    ///
    /// ```
    /// let s = granshear::report::figure::Series::new("a", vec![]).with_parameter("S/(ρgD)", 2.0);
    /// assert_eq!(s.parameter.unwrap().1, 2.0);
    /// ```
    pub fn with_parameter(self, name: impl Into<String>, value: f64) -> Series {
        Series { parameter: Some((name.into(), value)), ..self }
    }
}

/// A vertical line across a panel at `x`, labelled above the frame (e.g. the depth where
/// a shear band ends).
///
/// ```
/// use granshear::report::figure::{Figure, Marker, Panel, Series};
/// let panel = Panel::new("z/D", "V", vec![Series::new("V", vec![(0.0, 1.0), (10.0, 0.0)])])
///     .with_marker(Marker { x: 3.19, label: "z_{c}".into() });
/// let svg = Figure::new("t", vec![panel]).to_svg()?;
/// assert!(svg.contains("stroke-dasharray=\"2 3\""));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Where the line stands, in data units of the x axis.
    pub x: f64,
    /// Its label, in the label markup.
    pub label: String,
}

/// One set of axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The x-axis label, with symbol and unit, in the label markup.
    pub x_label: String,
    /// The y-axis label, with symbol and unit, in the label markup.
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis (exact zeros are drawn at its floor).
    pub log_y: bool,
    /// The curves.
    pub series: Vec<Series>,
    /// Vertical marker lines.
    pub markers: Vec<Marker>,
}

impl Panel {
    /// Linear axes, no markers.
    ///
    /// ```
    /// let p = granshear::report::figure::Panel::new("z/D", "φ", vec![]).log_y();
    /// assert!(p.log_y && !p.log_x);
    /// ```
    pub fn new(x_label: impl Into<String>, y_label: impl Into<String>, series: Vec<Series>) -> Panel {
        Panel {
            x_label: x_label.into(),
            y_label: y_label.into(),
            log_x: false,
            log_y: false,
            series,
            markers: vec![],
        }
    }

    /// The same panel with a logarithmic x axis.
    ///
    /// ```
    /// assert!(granshear::report::figure::Panel::new("h", "Q", vec![]).log_x().log_x);
    /// ```
    pub fn log_x(self) -> Panel {
        Panel { log_x: true, ..self }
    }

    /// The same panel with a logarithmic y axis.
    ///
    /// ```
    /// assert!(granshear::report::figure::Panel::new("h", "Q", vec![]).log_y().log_y);
    /// ```
    pub fn log_y(self) -> Panel {
        Panel { log_y: true, ..self }
    }

    /// The same panel with one more vertical marker line.
    ///
    /// ```
    /// use granshear::report::figure::{Marker, Panel};
    /// let p = Panel::new("z", "V", vec![]).with_marker(Marker { x: 1.0, label: "a".into() });
    /// assert_eq!(p.markers.len(), 1);
    /// ```
    pub fn with_marker(mut self, marker: Marker) -> Panel {
        self.markers.push(marker);
        self
    }
}

/// A titled grid of panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The title drawn above the panels, in the label markup.
    pub title: String,
    /// The panels, left to right and row by row.
    pub panels: Vec<Panel>,
    /// Panels per row; 0 puts them all in one row.
    pub columns: usize,
}

impl Figure {
    /// All panels in one row.
    ///
    /// ```
    /// let f = granshear::report::figure::Figure::new("t", vec![]);
    /// assert_eq!(f.columns, 0);
    /// ```
    pub fn new(title: impl Into<String>, panels: Vec<Panel>) -> Figure {
        Figure { title: title.into(), panels, columns: 0 }
    }

    /// The same figure with `columns` panels per row (e.g. one row per case).
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let panel = || Panel::new("z", "V", vec![Series::new("V", vec![(0.0, 1.0), (1.0, 0.0)])]);
    /// let svg = Figure::new("t", vec![panel(), panel(), panel(), panel()]).in_columns(2).to_svg()?;
    /// assert!(svg.contains("width=\"1280\""));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn in_columns(self, columns: usize) -> Figure {
        Figure { columns, ..self }
    }

    /// The figure as CSV in long form, one row per point, with the columns of the module
    /// documentation.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let s = Series::new("exact, P = 0.5", vec![(0.0, 1e-20)]).with_parameter("P/(ρgDF_{0})", 0.5);
    /// let f = Figure::new("t", vec![Panel::new("x (D)", "y", vec![s])]);
    /// assert_eq!(f.to_csv(), "panel,x_axis,y_axis,series,parameter,parameter_value,x,y\n\
    ///                         1,x (D),y,\"exact, P = 0.5\",P/(ρgDF_0),0.5,0,1e-20\n");
    /// ```
    pub fn to_csv(&self) -> String {
        table::figure_csv(self)
    }

    /// The figure as an SVG document, 640 × 440 px per panel below a title band.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let curve = Series::new("Q_{heap}", vec![(0.0, 1.0), (0.3, 2.0), (1.0, 0.0)]).dashed();
    /// let svg = Figure::new("t", vec![Panel::new("x", "y", vec![curve]).log_y()]).to_svg()?;
    /// assert!(svg.starts_with("<svg") && svg.contains("<tspan"));
    /// assert!(svg.contains("exact (0)")); // the zero at x = 1 on the log axis
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn to_svg(&self) -> Result<String> {
        if self.panels.is_empty() {
            return Err(Error::Render { what: self.title.clone(), message: "no panels".to_string() });
        }
        svg::render(self)
    }
}
