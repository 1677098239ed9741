//! The committed figures and tables as a reader gets them, checked from the files: every
//! `reports/*.svg` declares its print size in cm (one column ≤ 8.9 cm for one panel, a
//! page ≤ 18 cm for several) on a canvas of ≥ 100 units per point; at that size its text is
//! ≥ 7 pt, its axis labels ≥ 8 pt, its scripts ≥ 5 pt and its lines ≥ 0.5 pt; every pair of
//! its series colours is ≥ 12 ΔE*ab apart for deuteranopes and protanopes (Machado 2009,
//! CIE76, ported below and checked against `shared/tools/colours.py`); legends sit inside
//! or beside the axes, never below, and cover no curve; no LaTeX equation label shows.
//! Every figure has a CSV that loads with a CSV parser (rows of one length, numeric x and
//! y, quoted labels read back whole) and a JSON sidecar; tick labels are round numbers.

use granshear::format::shortest;
use granshear::report::figure::axis::Axis;
use granshear::report::figure::table::HEADER;
use granshear::report::figure::{Figure, Panel, Series};
use std::collections::BTreeSet;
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

/// The text of an attribute `name="…"` of the first element in `element`.
fn text_attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    Some(&element[start..start + element[start..].find('"')?])
}

/// The print size of an SVG in cm and its canvas units per point.
struct Size {
    width_cm: f64,
    height_cm: f64,
    units_per_pt: f64,
}

fn size(svg: &str) -> Size {
    let head = &svg[..svg.find('>').unwrap()];
    let cm = |name| {
        text_attribute(head, name).and_then(|v| v.strip_suffix("cm")).map(|v| v.parse::<f64>().unwrap())
    };
    let (width_cm, height_cm) = (cm("width").expect("width in cm"), cm("height").expect("height in cm"));
    let view: Vec<f64> =
        text_attribute(head, "viewBox").unwrap().split(' ').map(|v| v.parse().unwrap()).collect();
    let units_per_pt = view[2] / (width_cm / 2.54 * 72.0);
    assert!(((view[3] / view[2]) / (height_cm / width_cm) - 1.0).abs() < 1e-3, "aspect of {head}");
    Size { width_cm, height_cm, units_per_pt }
}

#[test]
fn every_committed_svg_declares_its_print_size() {
    for path in reports("svg") {
        let svg = std::fs::read_to_string(&path).unwrap();
        let s = size(&svg);
        let panels = svg.matches("<g class=\"panel\"").count();
        let limit = if panels == 1 { 8.9 } else { 18.0 };
        assert!(
            panels >= 1 && s.width_cm <= limit,
            "{}: {} cm for {panels} panels",
            path.display(),
            s.width_cm
        );
        assert!(s.height_cm > 3.0 && s.height_cm < 24.0, "{}: {} cm high", path.display(), s.height_cm);
        // Whole canvas units 0.01 pt apart: curves do not stair-step at any print size.
        assert!(s.units_per_pt >= 99.9, "{}: {} units per pt", path.display(), s.units_per_pt);
        let curves = polylines(&svg);
        assert!(!curves.is_empty(), "{} draws no curve", path.display());
        if panels > 1 {
            for letter in (0..panels).map(|i| format!(">({})</text>", char::from(b'a' + i as u8))) {
                assert!(svg.contains(&letter), "{}: no panel letter {letter}", path.display());
            }
        }
    }
}

#[test]
fn committed_text_and_lines_are_large_enough_at_print_size() {
    for path in reports("svg") {
        let svg = std::fs::read_to_string(&path).unwrap();
        let per_pt = size(&svg).units_per_pt;
        let mut texts = 0;
        for element in svg.split("<text").skip(1) {
            let open = &element[..element.find('>').unwrap()];
            let pt = text_attribute(open, "font-size").unwrap().parse::<f64>().unwrap() / per_pt;
            let floor = if open.contains("class=\"axis-label\"") { 8.0 } else { 7.0 };
            assert!(pt >= floor - 1e-3, "{}: {pt} pt text in <text{open}>", path.display());
            let body = &element[..element.find("</text>").unwrap()];
            for script in body.split("<tspan").skip(1) {
                if let Some(size) = text_attribute(script, "font-size") {
                    let pt = size.parse::<f64>().unwrap() / per_pt;
                    assert!(pt >= 5.0 - 1e-3, "{}: a {pt} pt script in {body}", path.display());
                }
            }
            texts += 1;
        }
        assert!(texts > 0);
        for element in svg.split('<').filter(|e| e.contains(" stroke-width=\"")) {
            if text_attribute(element, "stroke") == Some("none") {
                continue;
            }
            let pt = text_attribute(element, "stroke-width").unwrap().parse::<f64>().unwrap() / per_pt;
            assert!(pt >= 0.5 - 1e-4, "{}: a {pt} pt line: <{element}", path.display());
        }
    }
}

/// CIELAB of an sRGB colour as a viewer sees it, Machado, Oliveira & Fernandes (2009)
/// at severity 1 (the port of `shared/tools/colours.py`).
fn seen(rgb: [u8; 3], vision: &str) -> [f64; 3] {
    let m = match vision {
        "normal" => [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "deuteranopia" => {
            [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]]
        }
        "protanopia" => [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ],
        other => panic!("vision {other}"),
    };
    let lin = rgb.map(|c| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    });
    let [r, g, b] =
        [0, 1, 2].map(|i| (m[i][0] * lin[0] + m[i][1] * lin[1] + m[i][2] * lin[2]).clamp(0.0, 1.0));
    let x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
    let f = |t: f64| if t > 0.008856 { t.cbrt() } else { 7.787 * t + 16.0 / 116.0 };
    let (fx, fy, fz) = (f(x / 0.95047), f(y), f(z / 1.08883));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

fn delta_e(a: [u8; 3], b: [u8; 3], vision: &str) -> f64 {
    let (p, q) = (seen(a, vision), seen(b, vision));
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

fn hex(c: &str) -> [u8; 3] {
    let byte = |i: usize| u8::from_str_radix(&c[i..i + 2], 16).unwrap();
    [byte(1), byte(3), byte(5)]
}

#[test]
fn the_colour_distance_matches_the_shared_tool() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/colour_distances.json");
    let data: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let pairs = data["pairs"].as_array().unwrap();
    assert!(pairs.len() >= 12);
    for p in pairs {
        let (a, b, vision) =
            (p["a"].as_str().unwrap(), p["b"].as_str().unwrap(), p["vision"].as_str().unwrap());
        let expected = p["delta_e"].as_f64().unwrap();
        let got = delta_e(hex(a), hex(b), vision);
        assert!((got - expected).abs() < 1e-9 * expected.max(1.0), "{a} {b} {vision}: {got} vs {expected}");
    }
}

#[test]
fn every_pair_of_series_colours_stays_apart_for_colour_blind_readers() {
    for path in reports("svg") {
        let svg = std::fs::read_to_string(&path).unwrap();
        let mut colours = BTreeSet::new();
        for group in svg.split("<g class=\"curves\">").skip(1) {
            let group = &group[..group.find("</g>").unwrap()];
            for element in group.split('<').skip(1) {
                for key in ["stroke", "fill"] {
                    if let Some(c) =
                        text_attribute(element, key).filter(|c| c.len() == 7 && c.starts_with('#'))
                    {
                        if !c.eq_ignore_ascii_case("#FFFFFF") {
                            colours.insert(c.to_uppercase());
                        }
                    }
                }
            }
        }
        assert!(!colours.is_empty(), "{}", path.display());
        let colours: Vec<&String> = colours.iter().collect();
        for (i, a) in colours.iter().enumerate() {
            for b in &colours[i + 1..] {
                for vision in ["deuteranopia", "protanopia"] {
                    let d = delta_e(hex(a), hex(b), vision);
                    assert!(d >= 12.0, "{}: {a} and {b} are {d:.1} apart ({vision})", path.display());
                }
            }
        }
    }
}

/// The LaTeX labels of the paper's equations, from docs/MODEL.md's table.
fn latex_labels() -> Vec<String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/MODEL.md");
    let text = std::fs::read_to_string(path).unwrap();
    let labels: Vec<String> = text
        .lines()
        .filter_map(|l| l.strip_prefix("| `"))
        .filter_map(|l| l.split_once('`'))
        .filter(|(_, rest)| rest.trim_start().starts_with("| ("))
        .map(|(label, _)| label.to_string())
        .collect();
    assert!(labels.len() >= 15 && labels.contains(&"vsimpl".to_string()), "{labels:?}");
    labels
}

#[test]
fn no_committed_figure_shows_a_latex_label() {
    let labels = latex_labels();
    for path in reports("svg").into_iter().chain(reports("json")) {
        let text = std::fs::read_to_string(&path).unwrap();
        for label in &labels {
            for form in [format!("eq. {label}"), format!("eqs. {label}"), format!("({label})")] {
                assert!(!text.contains(&form), "{}: shows `{form}`", path.display());
            }
        }
        // A hyphen never stands for a minus in a label: tick labels and exponents use −.
        for element in text.split("<tspan").skip(1).chain(text.split("<text").skip(1)) {
            let body = &element[element.find('>').unwrap_or(0) + 1..];
            let body = &body[..body.find('<').unwrap_or(body.len())];
            let numeric = body.trim_start_matches('-').chars().all(|c| c.is_ascii_digit() || c == '.');
            assert!(!(body.starts_with('-') && numeric && body.len() > 1), "{}: `{body}`", path.display());
        }
    }
}

#[test]
fn every_committed_figure_has_a_csv_and_a_json_sidecar() {
    for path in reports("svg") {
        for ext in ["csv", "json"] {
            assert!(path.with_extension(ext).is_file(), "{} has no .{ext}", path.display());
        }
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path.with_extension("json")).unwrap()).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert_eq!(json["print_width_cm"].as_f64(), Some(size(&svg).width_cm), "{}", path.display());
        for panel in json["panels"].as_array().unwrap() {
            for axis in ["x_axis", "y_axis"] {
                assert!(["linear", "log"].contains(&panel[axis]["scale"].as_str().unwrap()));
            }
            for series in panel["series"].as_array().unwrap() {
                assert!(["exact", "fit", "law", "data"].contains(&series["role"].as_str().unwrap()));
                // Data are markers only; a law is a line.
                match series["role"].as_str() {
                    Some("data") => assert_eq!(series["joined"], false, "{}", path.display()),
                    Some("law") => assert_eq!(series["joined"], true, "{}", path.display()),
                    _ => {}
                }
            }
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
        let (x, y, value) = (7, 8, 6);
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
    assert_eq!(&rows[0][4], "exact");
    assert_eq!((&rows[0][5], &rows[0][6]), ("P/(ρgDF_0)", "0.5"));
    assert_eq!(&rows[1][8], "4.9e-19");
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
        let n: i32 =
            t.label.strip_prefix("10^{").unwrap().trim_end_matches('}').replace('−', "-").parse().unwrap();
        assert_eq!(t.value, format!("1e{n}").parse::<f64>().unwrap());
    }
}

#[test]
fn no_committed_legend_covers_a_curve_or_sits_below_its_axes() {
    for path in reports("svg") {
        let svg = std::fs::read_to_string(&path).unwrap();
        for panel in svg.split("<g class=\"panel\"").skip(1) {
            let group = |class: &str| {
                let start = panel.find(&format!("<g class=\"{class}\"")).map(|i| &panel[i..]);
                start.map(|g| &g[..g.find("</g>").unwrap()])
            };
            let frame = polylines(group("frame").expect("a frame"))[0].clone();
            let frame_bottom = frame.iter().skip(1).step_by(2).fold(f64::MIN, |a, &b| a.max(b));
            let frame_right = frame.iter().step_by(2).fold(f64::MIN, |a, &b| a.max(b));
            let Some(legend) = group("legend") else { continue };
            let b: Vec<f64> =
                text_attribute(legend, "data-box").unwrap().split(' ').map(|v| v.parse().unwrap()).collect();
            let (x, y, w, h) = (b[0], b[1], b[2], b[3]);
            assert!(y + h <= frame_bottom, "{}: a legend below the axes", path.display());
            let beside = x >= frame_right;
            for curve in polylines(group("curves").unwrap()) {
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
                            beside || !inside,
                            "{}: the legend at ({x}, {y}) covers the curve at ({px}, {py})",
                            path.display()
                        );
                    }
                }
            }
        }
    }
}
