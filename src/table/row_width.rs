//! The one rule every table reader applies (issue 14): a data row has exactly as many fields
//! as its header. A decimal comma in a comma-separated file (`2880,5`) splits a number in two
//! and shifts every later column, so such a row is an error naming its line, never read.

/// A data row whose field count differs from its header's.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RowWidth {
    /// Fields on the data row.
    pub fields: usize,
    /// Fields on the header.
    pub header_fields: usize,
    /// 1-based line of the header.
    pub header_line: u64,
}

impl RowWidth {
    /// `Ok` when a row of `fields` fields fits a header of `header_fields` fields on
    /// `header_line`; otherwise the mismatch, for the reader's error.
    pub fn check(fields: usize, header_fields: usize, header_line: u64) -> Result<(), RowWidth> {
        if fields == header_fields {
            return Ok(());
        }
        Err(RowWidth {
            fields,
            header_fields,
            header_line,
        })
    }
}

impl std::fmt::Display for RowWidth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let plural = if self.fields == 1 { "" } else { "s" };
        write!(
            f,
            "the row has {} field{plural} but the header (line {}) has {}: ",
            self.fields, self.header_line, self.header_fields
        )?;
        if self.fields > self.header_fields {
            f.write_str("a decimal comma in a comma-separated file (write 12.5, not 12,5, or separate fields with `;`) or a stray separator?")
        } else {
            f.write_str("a value is missing; give every column a value on every row")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_widths_pass_and_others_say_which_way() {
        assert!(RowWidth::check(3, 3, 1).is_ok());
        let more = RowWidth::check(6, 3, 2).unwrap_err().to_string();
        assert!(
            more.starts_with("the row has 6 fields but the header (line 2) has 3")
                && more.contains("decimal comma"),
            "{more}"
        );
        let fewer = RowWidth::check(2, 3, 1).unwrap_err().to_string();
        assert!(fewer.contains("a value is missing"), "{fewer}");
    }
}
