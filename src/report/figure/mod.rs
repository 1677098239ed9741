//! Figures as data (panels of labelled series) and their SVG, CSV and JSON renderings; the
//! one figure writer of the reports, the scenes, the fit plot and the benches.
//!
//! A figure is computed first and drawn second, so that the same numbers go to the SVG and
//! the CSV, and nothing is written before everything has been computed.
//!
//! **Why it looks the way it does.** A figure is set beside the paper: it is laid out at
//! its print width ([`PrintWidth`]: one column of 8.5 cm for one panel, a page of 17 cm
//! for several), and every size is in points at that width — tick labels and legends 7 pt,
//! axis labels 8 pt, sub- and superscripts 5.25 pt, curves 0.75 pt, frames and ticks 0.5 pt.
//! Colours come from the Okabe–Ito palette, which stays apart (ΔE*ab ≥ 17, CIE76) for
//! deuteranopes and protanopes; a case (one value of a swept input) keeps its colour and
//! marker in every panel; where three or more series share a panel each also carries a
//! marker shape, so the figure reads in grayscale. Curves that coincide at print size are
//! drawn once with one legend entry that says so.
//!
//! **SVG** ([`Figure::to_svg`], `draw.rs`): drawn through `plotters`' SVG backend on a
//! canvas of 100 units per point, so its whole-unit coordinates are 0.01 pt apart, and
//! written with `width`/`height` in cm, so that the file's natural size is its print size.
//! On top of it the crate's own elements: rich-text labels (`^{…}`, `_{…}`, `markup.rs`)
//! as raised and lowered `<tspan>`s, measured with the shipped font (`font.rs`); ticks at
//! round values with a true minus (`axis.rs`); the legend inside the axes where it covers
//! no curve, else beside the panel, never below (`legend.rs`); panel letters (a), (b), …;
//! exact zeros on a log axis drawn at the axis floor as open triangles; vertical
//! [`Marker`] lines. The colours, dashes and markers are chosen in `style.rs`.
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
//! | `role` | what the series is: `exact`, `fit`, `law` or `data` ([`Role`]) |
//! | `parameter`, `parameter_value` | the swept input, name with unit, and its value (empty when not swept) |
//! | `x`, `y` | the point |
//!
//! so that `pandas.read_csv("fig2-heap-profiles.csv")` loads a figure in one line and
//! `df[df.panel == 1].pivot(columns="series", index="x", values="y")` gives one panel.
//! **JSON** ([`Figure::to_json`], `sidecar.rs`): the `<stem>.json` beside it holds what a
//! reader needs to re-plot: the print size, the model parameters and closure, each axis's
//! label and scale (linear or log), each series' role, colour, dash and marker.
//!
//! Tested by the doctests here and by `tests/figures.rs`, which reads every committed
//! `reports/*.svg`, `*.csv` and `*.json`: declared print sizes, font sizes and line widths
//! at print size, colour distances under simulated deuteranopia and protanopia, legends
//! inside or beside the axes and clear of the curves, no LaTeX labels, CSVs that a CSV
//! parser loads with consistent rows and numeric x and y.

pub mod axis;
mod draw;
#[cfg(feature = "export")]
pub mod export;
pub mod font;
mod legend;
pub mod markup;
mod sidecar;
pub mod style;
pub mod table;

use crate::error::{Error, Result};
use crate::model::Params;

/// What a series is, for a reader who re-plots it: the legend says it in words, the CSV
/// and the JSON sidecar say it in one of these.
///
/// ```
/// use granshear::report::figure::{Role, Series};
/// assert_eq!(Series::new("V", vec![]).role, Role::Exact);
/// assert_eq!(Role::Law.name(), "law");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Role {
    /// A solution of a model to full accuracy (closed form, quadrature, ODE).
    Exact,
    /// An approximate fit (the paper's fits, a least-squares fit), or its error.
    Fit,
    /// An analytic or asymptotic law, drawn as a line and labelled as a law.
    Law,
    /// Measured or tabulated points, drawn as markers only.
    Data,
}

impl Role {
    /// The name in the CSV and the JSON sidecar.
    ///
    /// ```
    /// assert_eq!(granshear::report::figure::Role::Data.name(), "data");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Role::Exact => "exact",
            Role::Fit => "fit",
            Role::Law => "law",
            Role::Data => "data",
        }
    }
}

/// A file format a figure is written in.
///
/// ```
/// use granshear::report::figure::Format;
/// assert_eq!(Format::from_name("pdf")?, Format::Pdf);
/// assert_eq!(Format::from_path(std::path::Path::new("fit.PNG"))?, Format::Png);
/// assert!(Format::from_name("jpg").is_err());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Format {
    /// SVG at print size, text as text (the committed reports).
    Svg,
    /// PDF, vector, the font embedded (needs the `export` feature).
    Pdf,
    /// PNG at [`export::PNG_DPI`](crate::report::figure) dots per inch of the print size
    /// (needs the `export` feature).
    Png,
}

impl Format {
    /// Every format, in the order of their names.
    pub const ALL: [Format; 3] = [Format::Svg, Format::Pdf, Format::Png];

    /// The file extension and the name on the command line.
    ///
    /// ```
    /// assert_eq!(granshear::report::figure::Format::Svg.extension(), "svg");
    /// ```
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Pdf => "pdf",
            Format::Png => "png",
        }
    }

    /// The format named `name` (`svg`, `pdf` or `png`, any case).
    ///
    /// ```
    /// assert!(granshear::report::figure::Format::from_name("SVG").is_ok());
    /// ```
    pub fn from_name(name: &str) -> Result<Format> {
        Format::ALL.into_iter().find(|f| f.extension().eq_ignore_ascii_case(name.trim())).ok_or_else(|| {
            Error::InvalidInput { name: "format", reason: format!("`{name}` is not one of svg, pdf, png") }
        })
    }

    /// The format of a file, from its extension.
    ///
    /// ```
    /// use granshear::report::figure::Format;
    /// assert!(Format::from_path(std::path::Path::new("plot")).is_err());
    /// ```
    pub fn from_path(path: &std::path::Path) -> Result<Format> {
        let ext = path.extension().map(|e| e.to_string_lossy().to_string()).unwrap_or_default();
        Format::from_name(&ext).map_err(|_| Error::InvalidInput {
            name: "format",
            reason: format!("{}: the file's extension must be .svg, .pdf or .png", path.display()),
        })
    }
}

/// The width a figure is printed at.
///
/// ```
/// use granshear::report::figure::PrintWidth;
/// assert!(PrintWidth::Column.cm() <= 8.9 && PrintWidth::Page.cm() <= 18.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PrintWidth {
    /// One journal column, 8.5 cm: a figure of one panel.
    Column,
    /// A page's text width, 17 cm: a figure of several panels.
    Page,
}

impl PrintWidth {
    /// The width in cm.
    ///
    /// ```
    /// assert_eq!(granshear::report::figure::PrintWidth::Page.cm(), 17.0);
    /// ```
    pub fn cm(self) -> f64 {
        match self {
            PrintWidth::Column => 8.5,
            PrintWidth::Page => 17.0,
        }
    }

    /// The width in points (1 pt = 1/72 in).
    ///
    /// ```
    /// let pt = granshear::report::figure::PrintWidth::Column.points();
    /// assert!((pt - 240.94).abs() < 0.01);
    /// ```
    pub fn points(self) -> f64 {
        self.cm() / 2.54 * 72.0
    }
}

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
    /// Takes a colour of its own even when dashed (a dashed curve otherwise shares the
    /// colour of its case, or of the curve before it, as a fit shares its exact curve's).
    pub own_colour: bool,
    /// What the series is (exact, fit, law, data).
    pub role: Role,
    /// The key its colour follows where no swept input decides it: series with the same
    /// key share a colour and marker in every panel (one model across panels that plot
    /// different quantities of it); None keys it by its label.
    pub key: Option<String>,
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
            role: Role::Exact,
            key: None,
        }
    }

    /// The same series with the key its colour follows (see [`Series::key`]).
    ///
    /// ```
    /// use granshear::report::figure::{style::styles, Figure, Panel, Series};
    /// let f = Figure::new("t", vec![
    ///     Panel::new("P", "z*", vec![Series::new("model: z*", vec![]).keyed("model"),
    ///                                Series::new("μ(I): x*", vec![]).keyed("mu_i")]),
    ///     Panel::new("P", "width", vec![Series::new("μ(I): W − x*", vec![]).keyed("mu_i"),
    ///                                   Series::new("model: zw − z*", vec![]).keyed("model")]),
    /// ]);
    /// let s = styles(&f);
    /// assert_eq!((s[0][0].colour, s[0][1].colour), (s[1][1].colour, s[1][0].colour));
    /// ```
    pub fn keyed(self, key: impl Into<String>) -> Series {
        Series { key: Some(key.into()), ..self }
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

    /// The same series with its role: a [`Role::Data`] series is drawn as markers only.
    ///
    /// ```
    /// use granshear::report::figure::{Role, Series};
    /// let s = Series::new("h^{5/2} law", vec![]).with_role(Role::Law);
    /// assert_eq!(s.role, Role::Law);
    /// assert!(!Series::new("data", vec![]).with_role(Role::Data).joined);
    /// ```
    pub fn with_role(self, role: Role) -> Series {
        let series = Series { role, ..self };
        if role == Role::Data {
            series.points_only()
        } else {
            series
        }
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
/// assert!(svg.contains(">c</tspan>")); // its label z_c, above the frame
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

/// The model a figure was computed with, for the JSON sidecar.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelNote {
    /// The parameters.
    pub params: Params,
    /// The closure, as named in a scene's `[closure]` table (`paper`, `linear-friction`).
    pub closure: String,
}

/// A titled grid of panels, laid out at its print width.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The title, in the label markup: the SVG's `<title>` (a journal sets it in the
    /// caption, so it is not drawn).
    pub title: String,
    /// The panels, left to right and row by row; with two or more, each gets a letter.
    pub panels: Vec<Panel>,
    /// Panels per row; 0 puts them all in one row.
    pub columns: usize,
    /// The print width: a column for one panel, a page for several, unless set.
    pub width: PrintWidth,
    /// The parameters and closure, when a model computed the figure.
    pub model: Option<ModelNote>,
}

impl Figure {
    /// All panels in one row, one column wide for one panel and a page wide for more.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, PrintWidth};
    /// let f = Figure::new("t", vec![]);
    /// assert_eq!((f.columns, f.width), (0, PrintWidth::Column));
    /// ```
    pub fn new(title: impl Into<String>, panels: Vec<Panel>) -> Figure {
        let width = if panels.len() > 1 { PrintWidth::Page } else { PrintWidth::Column };
        Figure { title: title.into(), panels, columns: 0, width, model: None }
    }

    /// The same figure printed at `width`.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, PrintWidth};
    /// assert_eq!(Figure::new("t", vec![]).at_width(PrintWidth::Page).width, PrintWidth::Page);
    /// ```
    pub fn at_width(self, width: PrintWidth) -> Figure {
        Figure { width, ..self }
    }

    /// The same figure, noting the parameters and closure that computed it (in the JSON).
    ///
    /// ```
    /// use granshear::{report::figure::Figure, Params};
    /// let f = Figure::new("t", vec![]).with_model(Params::default(), "paper");
    /// assert_eq!(f.model.unwrap().closure, "paper");
    /// ```
    pub fn with_model(self, params: Params, closure: impl Into<String>) -> Figure {
        Figure { model: Some(ModelNote { params, closure: closure.into() }), ..self }
    }

    /// The same figure with `columns` panels per row (e.g. one row per case).
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let panel = || Panel::new("z", "V", vec![Series::new("V", vec![(0.0, 1.0), (1.0, 0.0)])]);
    /// let svg = Figure::new("t", vec![panel(), panel(), panel(), panel()]).in_columns(2).to_svg()?;
    /// assert!(svg.contains("width=\"17cm\"") && svg.contains(">(d)<"));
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
    /// let f = Figure::new("t", vec![Panel::new("x/D", "y", vec![s])]);
    /// assert_eq!(f.to_csv(), "panel,x_axis,y_axis,series,role,parameter,parameter_value,x,y\n\
    ///                         1,x/D,y,\"exact, P = 0.5\",exact,P/(ρgDF_0),0.5,0,1e-20\n");
    /// ```
    pub fn to_csv(&self) -> String {
        table::figure_csv(self)
    }

    /// The figure as an SVG document at its print size (`width="8.5cm"`), drawn through
    /// plotters on a canvas of 100 units per point.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let curve = Series::new("Q_{heap}", vec![(0.0, 1.0), (0.3, 2.0), (1.0, 0.0)]).dashed();
    /// let svg = Figure::new("t", vec![Panel::new("x", "y", vec![curve]).log_y()]).to_svg()?;
    /// assert!(svg.starts_with("<svg") && svg.contains("width=\"8.5cm\"") && svg.contains("<tspan"));
    /// assert!(svg.contains("exact (0)")); // the zero at x = 1 on the log axis
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn to_svg(&self) -> Result<String> {
        if self.panels.is_empty() {
            return Err(Error::Render { what: self.title.clone(), message: "no panels".to_string() });
        }
        draw::render(self)
    }

    /// The figure as the bytes of a file in `format` ([`Format::Pdf`] and [`Format::Png`]
    /// made from the SVG by [`export`](crate::report::figure), with the `export` feature).
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Format, Panel, Series};
    /// let f = Figure::new("t", vec![Panel::new("x", "y", vec![Series::new("V", vec![(0.0, 1.0), (1.0, 2.0)])])]);
    /// assert!(f.render(Format::Svg)?.starts_with(b"<svg"));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn render(&self, format: Format) -> Result<Vec<u8>> {
        let svg = self.to_svg()?;
        match format {
            Format::Svg => Ok(svg.into_bytes()),
            #[cfg(feature = "export")]
            Format::Pdf => export::pdf(&svg),
            #[cfg(feature = "export")]
            Format::Png => export::png(&svg, export::PNG_DPI),
            #[cfg(not(feature = "export"))]
            _ => Err(Error::Unavailable {
                quantity: format!("a {} figure", format.extension()),
                reason: "granshear was built without the `export` feature".to_string(),
            }),
        }
    }

    /// The JSON sidecar: print size, model, axes' scales, series' roles and styles.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let f = Figure::new("t", vec![Panel::new("x", "y", vec![Series::new("V", vec![(0.0, 1.0)])]).log_y()]);
    /// let json = f.to_json();
    /// assert!(json.contains("\"scale\": \"log\"") && json.contains("\"role\": \"exact\""));
    /// ```
    pub fn to_json(&self) -> String {
        sidecar::figure_json(self)
    }
}
