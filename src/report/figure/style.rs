//! How each series is drawn: its colour, dash and marker shape, chosen once per figure.
//!
//! **Colour** from the Okabe–Ito palette (Okabe & Ito 2008, "Color Universal Design"),
//! yellow left out (it vanishes on white): every pair of its seven colours is at least
//! 17 ΔE*ab (CIE76) apart as a deuteranope or a protanope sees it (Machado, Oliveira &
//! Fernandes 2009, severity 1), where matplotlib's tab10 falls to 5.7. A figure's colours
//! are keyed by the case: when a figure sweeps an input (two or more values of one
//! [`Series::parameter`]), a series of the value P takes P's colour in every panel; a
//! series in a colour of its own ([`Series::in_own_colour`]) and the series of a figure
//! with one case are keyed by their label, a dashed one sharing the colour of the curve
//! before it (a fit beside its exact curve).
//!
//! **Second cue**: where three or more series share a panel, every series of the figure
//! also carries the marker shape of its colour (seven shapes for seven colours), so the
//! cases stay apart in grayscale and for any reader; a dashed series that shares its
//! colour with a solid one carries the marker too, and is told from it by the dash.
//! A series with a [`Series::key`] keeps its colour across panels by that key.
//!
//! Tested by the doctests here and by `tests/figures.rs`, which recomputes the colour
//! distances from the committed SVGs.

use super::{Figure, Series};

/// The palette, in the order the keys take it: blue, vermillion, bluish green, orange,
/// sky blue, reddish purple, black.
pub const PALETTE: [&str; 7] = ["#0072B2", "#D55E00", "#009E73", "#E69F00", "#56B4E9", "#CC79A7", "#000000"];

/// A marker shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// A filled circle.
    Circle,
    /// A filled square.
    Square,
    /// A filled triangle, point up.
    TriangleUp,
    /// A filled diamond.
    Diamond,
    /// A filled triangle, point down.
    TriangleDown,
    /// An open circle.
    OpenCircle,
    /// An open square.
    OpenSquare,
}

impl Shape {
    /// The shape of palette index `i` (the same index as its colour).
    ///
    /// ```
    /// use granshear::report::figure::style::Shape;
    /// assert_eq!(Shape::of(0), Shape::Circle);
    /// assert_ne!(Shape::of(1), Shape::of(2));
    /// ```
    pub fn of(i: usize) -> Shape {
        const SHAPES: [Shape; 7] = [
            Shape::Circle,
            Shape::Square,
            Shape::TriangleUp,
            Shape::Diamond,
            Shape::TriangleDown,
            Shape::OpenCircle,
            Shape::OpenSquare,
        ];
        SHAPES[i % SHAPES.len()]
    }

    /// Its name in the JSON sidecar.
    ///
    /// ```
    /// assert_eq!(granshear::report::figure::style::Shape::Diamond.name(), "diamond");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Shape::Circle => "circle",
            Shape::Square => "square",
            Shape::TriangleUp => "triangle-up",
            Shape::Diamond => "diamond",
            Shape::TriangleDown => "triangle-down",
            Shape::OpenCircle => "open-circle",
            Shape::OpenSquare => "open-square",
        }
    }
}

/// How one series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Style {
    /// The index into [`PALETTE`] (and of the marker shape).
    pub colour: usize,
    /// Drawn dashed.
    pub dashed: bool,
    /// The marker at a few points along a line (the second cue), or at every point of a
    /// marked series; `None` for a plain line.
    pub marker: Option<Shape>,
    /// A marker at every point (data, marked series), not only a few along the line.
    pub every_point: bool,
}

impl Style {
    /// The colour as `#RRGGBB`.
    ///
    /// ```
    /// use granshear::report::figure::style::Style;
    /// let s = Style { colour: 1, dashed: false, marker: None, every_point: false };
    /// assert_eq!(s.hex(), "#D55E00");
    /// ```
    pub fn hex(&self) -> &'static str {
        PALETTE[self.colour % PALETTE.len()]
    }
}

/// The key a series' colour follows.
fn case_key(series: &Series, swept: bool) -> Option<String> {
    match (&series.parameter, swept && !series.own_colour) {
        (Some((name, value)), true) => Some(format!("{name}={value}")),
        _ => None,
    }
}

/// The style of every series of `figure`, panel by panel.
///
/// ```
/// use granshear::report::figure::{style::styles, Figure, Panel, Series};
/// let case = |p: f64| Series::new(format!("P = {p}"), vec![(0.0, p)]).with_parameter("P", p);
/// let f = Figure::new("t", vec![
///     Panel::new("x", "y", vec![case(1.0), case(2.0)]),
///     Panel::new("x", "y", vec![case(2.0), case(1.0), case(4.0)]),
/// ]);
/// let s = styles(&f);
/// assert_eq!(s[0][0].colour, s[1][1].colour); // P = 1 keeps its colour
/// assert_eq!(s[0][1].colour, s[1][0].colour);
/// assert!(s.iter().flatten().all(|x| x.marker.is_some())); // three series share panel (b)
/// ```
pub fn styles(figure: &Figure) -> Vec<Vec<Style>> {
    let mut values: Vec<f64> = figure
        .panels
        .iter()
        .flat_map(|p| p.series.iter().filter_map(|s| s.parameter.as_ref().map(|x| x.1)))
        .collect();
    values.sort_by(f64::total_cmp);
    values.dedup();
    let swept = values.len() > 1;
    let mut keys: Vec<String> = Vec::new();
    let mut index_of = |key: String| match keys.iter().position(|k| *k == key) {
        Some(i) => i,
        None => {
            keys.push(key);
            keys.len() - 1
        }
    };
    let cue = figure.panels.iter().any(|p| p.series.len() >= 3);
    figure
        .panels
        .iter()
        .map(|panel| {
            let mut previous: Option<usize> = None;
            let colours: Vec<usize> = panel
                .series
                .iter()
                .map(|s| {
                    let colour = match (case_key(s, swept), &s.key) {
                        (Some(key), _) => index_of(key),
                        (None, Some(key)) => index_of(format!("key={key}")),
                        (None, None) if s.dashed && !s.own_colour && previous.is_some() => {
                            previous.unwrap_or(0)
                        }
                        (None, None) => index_of(format!("label={}", s.label)),
                    };
                    previous = Some(colour);
                    colour
                })
                .collect();
            panel
                .series
                .iter()
                .zip(&colours)
                .map(|(s, &colour)| {
                    let every_point = s.marked || !s.joined;
                    // Where three or more series share a panel every series carries its
                    // colour's marker, a dashed one too: its dash tells it from the solid
                    // curve of its colour, its marker from the other dashed curves (four
                    // dashed laws of four cases differ in grayscale by nothing else).
                    let marker = (every_point || cue).then(|| Shape::of(colour));
                    Style { colour, dashed: s.dashed, marker, every_point }
                })
                .collect()
        })
        .collect()
}
