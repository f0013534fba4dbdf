//! Which search the plan and the optimizer run (issue 33): the fast search by default, or
//! the full one, the reference it is checked against (docs/performance.md).

use serde::Serialize;

/// The search a plan (or an optimization) runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SearchMode {
    /// The fewer runs of docs/performance.md "The fast search": the plan's search at the
    /// section's two ends only, its runs there reused by the verification, and the
    /// uncertainty band only on the advice (the plan's top recommendation: the whole band
    /// at the depth of its lowest DR and at TD, the two extreme corners elsewhere; the
    /// optimizer's first recommendation, unless `--robust` ranks on every band).
    #[default]
    Fast,
    /// The reference search: every stage at its full count of runs.
    Full,
}

impl SearchMode {
    /// `fast` or `full`, the flag's and the JSON's word.
    pub fn name(self) -> &'static str {
        match self {
            SearchMode::Fast => "fast",
            SearchMode::Full => "full",
        }
    }

    /// The mode a `--search` word names, `None` for any other word.
    pub fn parse(text: &str) -> Option<SearchMode> {
        match text {
            "fast" => Some(SearchMode::Fast),
            "full" => Some(SearchMode::Full),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_words_round_trip_and_others_are_refused() {
        for mode in [SearchMode::Fast, SearchMode::Full] {
            assert_eq!(SearchMode::parse(mode.name()), Some(mode));
        }
        assert_eq!(SearchMode::parse("quick"), None);
        assert_eq!(SearchMode::default(), SearchMode::Fast);
    }
}
