//! The label markup: `^{…}` and `_{…}` (or `^` / `_` before a run of letters and digits,
//! as in `Q_heap`, `x^2`, `10^-17`) raise or lower the text they enclose. The SVG draws the
//! runs as shifted `<tspan>`s; tables get [`plain`] text, in which a script run of letters
//! and digits stays `Q_heap` and any other is parenthesised: `h^{5/2}` → `h^(5/2)`.

/// Where a run of text sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shift {
    /// On the baseline.
    Base,
    /// Raised (superscript).
    Super,
    /// Lowered (subscript).
    Sub,
}

/// A label cut into runs of text on, above or below the baseline.
///
/// ```
/// use granshear::report::figure::markup::{runs, Shift};
/// assert_eq!(runs("h^{5/2} law"), vec![("h".to_string(), Shift::Base),
///     ("5/2".to_string(), Shift::Super), (" law".to_string(), Shift::Base)]);
/// assert_eq!(runs("Q_heap/Q")[1], ("heap".to_string(), Shift::Sub));
/// ```
pub fn runs(label: &str) -> Vec<(String, Shift)> {
    let chars: Vec<char> = label.chars().collect();
    let mut out: Vec<(String, Shift)> = Vec::new();
    let mut base = String::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let shift = match c {
            '^' => Shift::Super,
            '_' => Shift::Sub,
            _ => Shift::Base,
        };
        if shift == Shift::Base || i + 1 == chars.len() {
            base.push(c);
            i += 1;
            continue;
        }
        let (script, next) = if chars[i + 1] == '{' {
            match chars[i + 2..].iter().position(|&c| c == '}') {
                Some(end) => (chars[i + 2..i + 2 + end].iter().collect::<String>(), i + 3 + end),
                // An unclosed brace is text, not markup.
                None => {
                    base.push(c);
                    i += 1;
                    continue;
                }
            }
        } else {
            let sign = usize::from(matches!(chars[i + 1], '-' | '−' | '+'));
            let len = chars[i + 1 + sign..].iter().take_while(|c| c.is_alphanumeric()).count();
            if len == 0 {
                base.push(c);
                i += 1;
                continue;
            }
            (chars[i + 1..i + 1 + sign + len].iter().collect::<String>(), i + 1 + sign + len)
        };
        if !base.is_empty() {
            out.push((std::mem::take(&mut base), Shift::Base));
        }
        out.push((script, shift));
        i = next;
    }
    if !base.is_empty() {
        out.push((base, Shift::Base));
    }
    out
}

/// The label as plain text for tables: markup braces dropped around runs of letters and
/// digits, parentheses around anything else.
///
/// ```
/// use granshear::report::figure::markup::plain;
/// assert_eq!(plain("h^{5/2} law"), "h^(5/2) law");
/// assert_eq!(plain("Q_{heap}, 10^{-3}"), "Q_heap, 10^-3");
/// ```
pub fn plain(label: &str) -> String {
    runs(label)
        .into_iter()
        .map(|(text, shift)| {
            let mark = match shift {
                Shift::Base => return text,
                Shift::Super => '^',
                Shift::Sub => '_',
            };
            let body = text.strip_prefix(['-', '−', '+']).unwrap_or(&text);
            if !body.is_empty() && body.chars().all(char::is_alphanumeric) {
                format!("{mark}{text}")
            } else {
                format!("{mark}({text})")
            }
        })
        .collect()
}

/// The drawn width of a label at `size` (in the unit of `size`), from the advance widths
/// of the shipped font ([`super::font`]), scripts at [`SCRIPT_SCALE`]; for laying out
/// legends and margins and for placing labels that hold scripts (see `svg_text`, which draws them).
///
/// ```
/// use granshear::report::figure::markup::width;
/// assert!(width("Q_{heap}", 7.0) < width("Qheap", 7.0));
/// ```
pub fn width(label: &str, size: f64) -> f64 {
    runs(label)
        .iter()
        .map(|(text, shift)| {
            let scale = if *shift == Shift::Base { 1.0 } else { SCRIPT_SCALE };
            super::font::advance(text, size * scale)
        })
        .sum()
}

/// The size of a script run relative to the text around it: 7 pt text has 5.25 pt scripts.
pub const SCRIPT_SCALE: f64 = 0.75;

/// Where a label's anchor point sits along it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Anchor {
    Start,
    Middle,
    End,
}

/// A `<text>` element at (x, y) of `size` px holding `label`, escaped, each script run a
/// `<tspan>` at 75 % size shifted by `dy` in px (which every viewer honours, unlike
/// `baseline-shift`) with the baseline restored after it. A label holding scripts is
/// placed by its estimated [`width`] rather than by `text-anchor`, because renderers such
/// as cairosvg anchor each `<tspan>` on its own and scatter a centred label.
pub(crate) fn svg_text(x: f64, y: f64, size: f64, anchor: Anchor, label: &str, attributes: &str) -> String {
    let pieces = runs(label);
    let scripted = pieces.iter().any(|(_, shift)| *shift != Shift::Base);
    let (x, anchor_attribute) = match (scripted, anchor) {
        (_, Anchor::Start) => (x, ""),
        (false, Anchor::Middle) => (x, " text-anchor=\"middle\""),
        (false, Anchor::End) => (x, " text-anchor=\"end\""),
        (true, Anchor::Middle) => (x - width(label, size) / 2.0, ""),
        (true, Anchor::End) => (x - width(label, size), ""),
    };
    let mut out = format!(
        "<text x=\"{}\" y=\"{}\" font-size=\"{}\"{anchor_attribute}{attributes}>",
        number(x),
        number(y),
        number(size)
    );
    let mut offset = 0.0f64; // how far the pen is below the baseline, px
    for (text, shift) in pieces {
        let target = match shift {
            Shift::Base => 0.0,
            Shift::Super => -0.38 * size,
            Shift::Sub => 0.22 * size,
        };
        let dy = target - offset;
        offset = target;
        let text = escape(&text);
        match (shift, dy == 0.0) {
            (Shift::Base, true) => out.push_str(&text),
            (Shift::Base, false) => out.push_str(&format!("<tspan dy=\"{}\">{text}</tspan>", number(dy))),
            _ => out.push_str(&format!(
                "<tspan dy=\"{}\" font-size=\"{}\">{text}</tspan>",
                number(dy),
                number(size * SCRIPT_SCALE)
            )),
        }
    }
    out.push_str("</text>");
    out
}

/// XML-escapes text.
pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// A coordinate or length as SVG text, to 0.01 px, without trailing zeros.
pub(crate) fn number(v: f64) -> String {
    let text = format!("{v:.2}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}
