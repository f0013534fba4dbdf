//! Identifiers as a page reads them: a JSON or scenario key such as `length_m` or
//! `block_weight_N` in words (`length`, `block weight`), its unit left to the value beside
//! it.

/// Unit words a key ends with (`_m`, `_N`, `_kg_per_m`, `_Hz`, …), dropped from its words.
const UNIT_WORDS: [&str; 12] = [
    "m", "n", "kg", "per", "hz", "pa", "s", "m3", "w", "rad", "deg", "nm",
];

/// `key` in words: underscores as spaces, trailing unit words dropped
/// (`placement_from_bit_m` → `placement from bit`, `trip_in` → `trip in`).
pub fn key_in_words(key: &str) -> String {
    let mut words: Vec<&str> = key.split('_').filter(|w| !w.is_empty()).collect();
    while words.len() > 1
        && words
            .last()
            .is_some_and(|w| UNIT_WORDS.contains(&w.to_ascii_lowercase().as_str()))
    {
        words.pop();
    }
    words.join(" ")
}

#[cfg(test)]
mod tests {
    use super::key_in_words;

    #[test]
    fn keys_read_as_words() {
        assert_eq!(key_in_words("length_m"), "length");
        assert_eq!(key_in_words("linear_mass_kg_per_m"), "linear mass");
        assert_eq!(key_in_words("placement_from_bit_m"), "placement from bit");
        assert_eq!(key_in_words("block_weight_N"), "block weight");
        assert_eq!(key_in_words("trip_in"), "trip in");
        assert_eq!(key_in_words("friction_factor"), "friction factor");
        assert_eq!(key_in_words("m"), "m");
    }
}
