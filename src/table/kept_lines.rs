//! The text a CSV reader sees, without blank and `#` comment lines, and the way back from the
//! reader's line numbers to the file's: the `csv` crate's own comment handling gives a record
//! that follows a comment the comment's line, so errors would point one line (or more) high.

/// A table's text with blank and comment lines (also indented ones) dropped.
#[derive(Debug, Clone)]
pub struct KeptLines<'a> {
    /// (1-based line in the file, text) of each kept line.
    lines: Vec<(usize, &'a str)>,
    /// The kept lines joined with `\n`, for the CSV reader.
    pub body: String,
}

impl<'a> KeptLines<'a> {
    /// Drop the blank and `#` lines of `text`.
    pub fn new(text: &'a str) -> KeptLines<'a> {
        KeptLines::starting_at(text, 1)
    }

    /// Drop the blank and `#` lines of `text`, whose first line is the file's 1-based line
    /// `first_line` (text appended to a growing file).
    pub fn starting_at(text: &'a str, first_line: usize) -> KeptLines<'a> {
        let lines: Vec<(usize, &str)> = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
            .map(|(i, l)| (i + first_line, l))
            .collect();
        let body = lines.iter().map(|(_, l)| *l).collect::<Vec<_>>().join("\n");
        KeptLines { lines, body }
    }

    /// The file's 1-based line of the reader's 1-based line `reader_line` (0 if unknown).
    pub fn line_in_file(&self, reader_line: u64) -> usize {
        let index = (reader_line as usize).saturating_sub(1);
        self.lines.get(index).map_or(0, |&(line, _)| line)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_and_blanks_keep_the_line_numbers() {
        let kept = KeptLines::new("# head\nmd,inc\n\n  # note\n1,2\n");
        assert_eq!(kept.body, "md,inc\n1,2");
        assert_eq!(kept.line_in_file(1), 2);
        assert_eq!(kept.line_in_file(2), 5);
        assert_eq!(kept.line_in_file(3), 0);
    }
}
