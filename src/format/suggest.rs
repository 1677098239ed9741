//! Names close to a mistyped one, for the "did you mean" of every unknown-name error
//! (quantities, flows, parameters, inputs, data and profile columns).
//!
//! Why: a user who types `heap-fluxx`, `heap_flux` or `gravity-localisation-depth` should
//! be told the name they meant, not a list of 47 names cut at 200 characters.
//!
//! What: both names are first put in one spelling — lower case, `_` and spaces as `-`,
//! British spellings as American ones (`-isation` → `-ization`, `-ise` → `-ize`,
//! `colour` → `color`, `centre` → `center`, …) — and then compared by the
//! Damerau–Levenshtein distance (insertions, deletions, substitutions and transpositions of
//! adjacent characters each cost 1), so that a doubled, dropped, wrong or swapped letter is
//! one edit. The distance is [`strsim::damerau_levenshtein`]: a small, dependency-free,
//! well-tested crate that clap already uses for its own flag suggestions, so it costs the
//! CLI build nothing and is not hand-rolled here.
//!
//! How tested: the doctests below and the unit tests (the issue's three cases, ranking,
//! symmetry of the spelling map, no suggestion for an unrelated name).

/// Candidates within this many edits per three characters of the given name are offered
/// (at least one edit): close enough to be a typo, far enough to skip unrelated names.
const CHARS_PER_EDIT: usize = 3;

/// British (and other) spellings mapped to the American spelling the names use, applied
/// to whole hyphen-separated words.
const WORDS: &[(&str, &str)] = &[
    ("colour", "color"),
    ("behaviour", "behavior"),
    ("centre", "center"),
    ("metre", "meter"),
    ("fibre", "fiber"),
    ("grey", "gray"),
    ("modelling", "modeling"),
    ("analyse", "analyze"),
];

/// British word endings and their American forms (the longest first).
const ENDINGS: &[(&str, &str)] = &[
    ("isations", "izations"),
    ("isation", "ization"),
    ("ising", "izing"),
    ("ised", "ized"),
    ("ises", "izes"),
    ("ise", "ize"),
    ("yse", "yze"),
];

/// `name` in the one spelling names are compared in: lower case, `_` and spaces as `-`,
/// each word's British spelling as the American one.
///
/// ```
/// use granshear::format::suggest::normalize;
/// assert_eq!(normalize("Gravity_Localisation depth"), "gravity-localization-depth");
/// assert_eq!(normalize("colour-centre"), "color-center");
/// ```
pub fn normalize(name: &str) -> String {
    let lower = name.trim().to_lowercase().replace(['_', ' '], "-");
    lower.split('-').map(american).collect::<Vec<_>>().join("-")
}

/// One word in its American spelling (words of four letters or fewer are kept: `rise`).
fn american(word: &str) -> String {
    if let Some(&(_, us)) = WORDS.iter().find(|(uk, _)| *uk == word) {
        return us.to_string();
    }
    if word.len() > 4 {
        for (uk, us) in ENDINGS {
            if let Some(stem) = word.strip_suffix(uk) {
                return format!("{stem}{us}");
            }
        }
    }
    word.to_string()
}

/// The candidates close to `given`, closest first: those within one Damerau–Levenshtein
/// edit per three characters of `given` after [`normalize`] (ties in the candidates'
/// order), then those that contain `given` as whole words (`flux` → `heap-flux`).
///
/// $$ d(a, b) \le \max\left(1, \lfloor |a| / 3 \rfloor\right) $$
///
/// ```
/// use granshear::format::suggest::suggest;
/// let names = ["heap-flux", "heap-thickness", "heap-phi", "gravity-localization-depth"];
/// assert_eq!(suggest("heap-fluxx", names), ["heap-flux"]);
/// assert_eq!(suggest("heap_flux", names), ["heap-flux"]);
/// assert_eq!(suggest("gravity-localisation-depth", names), ["gravity-localization-depth"]);
/// assert!(suggest("silo", names).is_empty());
/// ```
pub fn suggest<'a>(given: &str, candidates: impl IntoIterator<Item = &'a str>) -> Vec<&'a str> {
    let wanted = normalize(given);
    if wanted.is_empty() {
        return Vec::new();
    }
    let limit = (wanted.chars().count() / CHARS_PER_EDIT).max(1);
    let mut close = Vec::new();
    let mut containing = Vec::new();
    for candidate in candidates {
        let spelled = normalize(candidate);
        let distance = strsim::damerau_levenshtein(&wanted, &spelled);
        if distance <= limit {
            close.push((distance, candidate));
        } else if wanted.chars().count() >= 3 && contains_words(&spelled, &wanted) {
            containing.push(candidate);
        }
    }
    // A stable sort keeps the candidates' own order among equal distances.
    close.sort_by_key(|&(distance, _)| distance);
    close.into_iter().map(|(_, c)| c).chain(containing).collect()
}

/// Whether the words of `part` appear, in order and whole, among the words of `name`.
fn contains_words(name: &str, part: &str) -> bool {
    format!("-{name}-").contains(&format!("-{part}-"))
}

/// How many suggestions a message offers.
pub const MESSAGE_SUGGESTIONS: usize = 3;

/// `"; did you mean heap-flux?"` for the closest (at most [`MESSAGE_SUGGESTIONS`])
/// candidates, or `""` when none is close: the one wording of every unknown-name error.
///
/// ```
/// use granshear::format::suggest::did_you_mean;
/// assert_eq!(did_you_mean("mux", ["mu", "f0"]), "; did you mean mu?");
/// assert_eq!(did_you_mean("zzz", ["mu", "f0"]), "");
/// ```
pub fn did_you_mean<'a>(given: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    let near = suggest(given, candidates);
    match near.len() {
        0 => String::new(),
        _ => format!(
            "; did you mean {}?",
            near.into_iter().take(MESSAGE_SUGGESTIONS).collect::<Vec<_>>().join(" or ")
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NAMES: [&str; 6] =
        ["heap-flux", "heap-thickness", "heap-phi", "plate-flux", "theta-max", "gravity-localization-depth"];

    #[test]
    fn the_issue_cases_find_the_meant_name_first() {
        assert_eq!(suggest("heap-fluxx", NAMES).first(), Some(&"heap-flux"));
        assert_eq!(suggest("heap_flux", NAMES).first(), Some(&"heap-flux"));
        assert_eq!(suggest("HEAP-FLUX", NAMES).first(), Some(&"heap-flux"));
        assert_eq!(suggest("gravity-localisation-depth", NAMES).first(), Some(&"gravity-localization-depth"));
        assert_eq!(suggest("gravity_localisation_depth", NAMES).first(), Some(&"gravity-localization-depth"));
    }

    #[test]
    fn transpositions_cost_one_edit() {
        assert_eq!(suggest("theta-mxa", NAMES), ["theta-max"]);
        assert_eq!(suggest("haep-phi", NAMES), ["heap-phi"]);
    }

    #[test]
    fn closer_names_rank_first_and_words_follow() {
        // `heap-flu` is one edit from heap-flux; plate-flux only contains no word of it.
        assert_eq!(suggest("heap-flu", NAMES), ["heap-flux"]);
        // `flux` is four edits from every name but a whole word of two.
        assert_eq!(suggest("flux", NAMES), ["heap-flux", "plate-flux"]);
    }

    #[test]
    fn the_spelling_map_works_both_ways() {
        // Candidates in British spelling are found from American input too.
        assert_eq!(suggest("color_map", ["colour-map"]), ["colour-map"]);
        assert_eq!(normalize("rise"), "rise");
        assert_eq!(normalize("localise"), "localize");
    }

    #[test]
    fn unrelated_and_empty_names_get_nothing() {
        assert!(suggest("silo", NAMES).is_empty());
        assert!(suggest("", NAMES).is_empty());
        assert!(suggest("  ", NAMES).is_empty());
    }
}
