//! The committed figures and tables as a reader gets them: every `reports/*.svg` draws its
//! curves at fractional pixel coordinates (no stair-steps), every `reports/*.csv` loads
//! with a CSV parser with rows of one length and numeric x and y, labels holding commas
//! are quoted and read back whole; tick labels are round numbers, never rounding noise.

use granshear::format::shortest;
use granshear::report::figure::axis::Axis;
use granshear::report::figure::table::HEADER;
use granshear::report::figure::{Figure, Panel, Series};
use std::path::{Path, PathBuf};

fn reports(ext: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("reports");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no reports/*.{ext}");
    files
}

/// The coordinates of every `<polyline points="…">` of an SVG, one list per polyline.
fn polylines(svg: &str) -> Vec<Vec<f64>> {
    svg.split("<polyline")
        .skip(1)
        .map(|tail| {
            let start = tail.find("points=\"").expect("a polyline has points") + 8;
            let end = start + tail[start..].find('"').unwrap();
            tail[start..end]
                .split([' ', ','])
                .filter(|t| !t.is_empty())
                .map(|t| t.parse::<f64>().unwrap())
                .collect()
        })
        .collect()
}

#[test]
fn no_committed_svg_has_integer_only_curves() {
    for path in reports("svg") {
        let svg = std::fs::read_to_string(&path).unwrap();
        let curves = polylines(&svg);
        assert!(!curves.is_empty(), "{} draws no curve", path.display());
        for coordinates in curves.iter().filter(|c| c.len() >= 10) {
            let whole = coordinates.iter().filter(|v| v.fract() == 0.0).count();
            // Fractional positions are the rule; a stair-stepped curve is all whole pixels.
            assert!(
                whole * 2 < coordinates.len(),
                "{}: {whole} of {} coordinates are whole pixels",
                path.display(),
                coordinates.len()
            );
        }
    }
}

#[test]
fn no_committed_svg_shows_raw_markup() {
    for path in reports("svg") {
        let svg = std::fs::read_to_string(&path).unwrap();
        for text in svg.split("<text").skip(1).map(|t| &t[..t.find("</text>").unwrap()]) {
            assert!(!text.contains("^{") && !text.contains("_{"), "{}: raw markup in {text}", path.display());
        }
    }
}

#[test]
fn every_committed_csv_loads_with_numeric_x_and_y() {
    for path in reports("csv") {
        let mut reader = csv::Reader::from_path(&path).unwrap();
        let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
        assert_eq!(header, HEADER, "{}", path.display());
        let (x, y, value) = (6, 7, 5);
        let mut rows = 0;
        for record in reader.records() {
            // A ragged row is an error of the reader (it is not flexible).
            let record = record.unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(
                record[x].parse::<f64>().is_ok() && record[y].parse::<f64>().is_ok(),
                "{}: {record:?}",
                path.display()
            );
            assert!(record[value].is_empty() || record[value].parse::<f64>().is_ok());
            assert!(
                record.iter().all(|cell| cell.len() < 80),
                "{}: a cell of {record:?} is too long",
                path.display()
            );
            rows += 1;
        }
        assert!(rows > 0, "{} is empty", path.display());
    }
}

#[test]
fn labels_with_commas_are_quoted_and_read_back() {
    let label = "exact, P/(ρgDF_{0}) = 0.5, \"quoted\"";
    let series = Series::new(label, vec![(0.0, 1.0), (1.0, 4.9e-19)]).with_parameter("P/(ρgDF_{0})", 0.5);
    let text = Figure::new("t", vec![Panel::new("z (D), from the wall", "y", vec![series])]).to_csv();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 2);
    assert_eq!(&rows[0][1], "z (D), from the wall");
    assert_eq!(&rows[0][3], "exact, P/(ρgDF_0) = 0.5, \"quoted\"");
    assert_eq!((&rows[0][4], &rows[0][5]), ("P/(ρgDF_0)", "0.5"));
    assert_eq!(&rows[1][7], "4.9e-19");
}

#[test]
fn profile_csv_loads_with_short_cells() {
    use granshear::eval::{Inputs, Options};
    use granshear::report::profile::{flow_profile, Flow};
    let inputs = Inputs { theta: Some(0.45), ..Inputs::default() };
    let profile = flow_profile(
        Flow::from_name("heap").unwrap(),
        &granshear::Params::default(),
        &Options::default(),
        &inputs,
        201,
        600.0,
    )
    .unwrap();
    let text = profile.to_csv();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    assert_eq!(reader.headers().unwrap().len(), 6);
    for record in reader.records() {
        let record = record.unwrap();
        for cell in record.iter() {
            assert!(cell.parse::<f64>().is_ok() && cell.len() <= 24, "cell {cell}");
        }
    }
}

#[test]
fn shortest_reads_back_bit_for_bit() {
    // Deterministic pseudo-random bit patterns over every exponent (xorshift64).
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    for _ in 0..200_000 {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let v = f64::from_bits(state);
        if !v.is_finite() {
            continue;
        }
        let text = shortest(v);
        assert_eq!(text.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{v:e} printed as {text}");
        assert!(text.len() <= format!("{v}").len() && text.len() <= format!("{v:e}").len());
    }
}

#[test]
fn tick_labels_are_round_numbers_with_zero_as_0() {
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    let mut uniform = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..20_000 {
        let scale = 10f64.powf(uniform() * 12.0 - 8.0);
        let (a, b) = ((uniform() - 0.6) * scale, (uniform() + 0.05) * scale);
        let axis = Axis { low: a.min(b), high: a.max(b), log: false };
        let ticks = axis.ticks();
        assert!((3..=12).contains(&ticks.len()), "{axis:?}: {} ticks", ticks.len());
        let step = ticks[1].value - ticks[0].value;
        for t in &ticks {
            if t.value.abs() < 0.5 * step {
                assert_eq!(t.label, "0", "{axis:?}");
                continue;
            }
            // The label is the tick's value to the step's digits, in one format per axis.
            let text = t.label.replace('−', "-");
            let read = match text.split_once("×10^{") {
                Some((m, e)) => {
                    m.parse::<f64>().unwrap() * 10f64.powi(e.trim_end_matches('}').parse().unwrap())
                }
                None => text.parse::<f64>().unwrap(),
            };
            assert!((read - t.value).abs() <= 1e-9 * step, "{axis:?}: {} labelled {}", t.value, t.label);
            assert!(!text.contains('e') && text.len() <= 16, "{axis:?}: {}", t.label);
        }
        let scientific = ticks.iter().filter(|t| t.label.contains('×')).count();
        let zero = ticks.iter().filter(|t| t.label == "0").count();
        assert!(scientific == 0 || scientific + zero == ticks.len(), "{axis:?}: mixed formats");
    }
    // Log axes: powers of ten as 10^{n}, nothing else labelled when two decades or more.
    let axis = Axis { low: 3e-9, high: 2e5, log: true };
    for t in axis.ticks().iter().filter(|t| !t.label.is_empty()) {
        let n: i32 = t.label.strip_prefix("10^{").unwrap().trim_end_matches('}').parse().unwrap();
        assert_eq!(t.value, format!("1e{n}").parse::<f64>().unwrap());
    }
}

/// The value of `name="…"` in an element's attribute text.
fn attribute(element: &str, name: &str) -> f64 {
    let key = format!(" {name}=\"");
    let start = element.find(&key).unwrap_or_else(|| panic!("no {name} in {element}")) + key.len();
    element[start..start + element[start..].find('"').unwrap()].parse().unwrap()
}

#[test]
fn no_committed_legend_covers_a_curve() {
    for path in reports("svg") {
        let svg = std::fs::read_to_string(&path).unwrap();
        // Each panel is one group; its legend box is the translucent white rectangle.
        for panel in svg.split("<g transform=").skip(1) {
            let panel = &panel[..panel.find("</g>").unwrap()];
            let legend =
                panel.split("<rect").find(|r| r.contains("fill-opacity=\"0.92\"")).expect("a legend");
            let (x, y) = (attribute(legend, "x"), attribute(legend, "y"));
            let (w, h) = (attribute(legend, "width"), attribute(legend, "height"));
            for curve in polylines(panel) {
                let points: Vec<(f64, f64)> = curve.chunks(2).map(|p| (p[0], p[1])).collect();
                for pair in points.windows(2) {
                    for k in 0..=20 {
                        let t = f64::from(k) / 20.0;
                        let (px, py) = (
                            pair[0].0 + t * (pair[1].0 - pair[0].0),
                            pair[0].1 + t * (pair[1].1 - pair[0].1),
                        );
                        let inside = (x..=x + w).contains(&px) && (y..=y + h).contains(&py);
                        assert!(
                            !inside,
                            "{}: the legend at ({x}, {y}) covers the curve at ({px}, {py})",
                            path.display()
                        );
                    }
                }
            }
        }
    }
}
