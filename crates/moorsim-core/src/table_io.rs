//! Numeric tables in text form (CSV, whitespace- or semicolon-separated).
//!
//! The format is deliberately small: `#` starts a comment (whole line or the
//! rest of a line), blank lines are skipped, values are separated by commas,
//! semicolons or whitespace, and the first non-comment line may be a header
//! of column names. A header holds names only: a first line mixing numbers and
//! other words is an error (a data row with a typo), never a header. Every row
//! must have the same number of values; every value must be a finite number of
//! magnitude at most [`MAX_ABS_VALUE`]. Errors name the source (a file path)
//! and the 1-based line.

use crate::error::{Error, Result};

/// The largest magnitude a table value may have, 1e100. No quantity of
/// moorsim's tables comes near it in SI units (a drift-force spectrum of a
/// VLCC is ~1e14 N²·s); a larger one is a typo whose squares and products
/// overflow downstream (1e308 in a spectrum table once made a quadrature
/// run for ever).
pub const MAX_ABS_VALUE: f64 = 1e100;

/// A rectangular numeric table read from text.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NumericTable {
    /// Column names from a header line, if the table had one.
    pub header: Option<Vec<String>>,
    /// Rows of values, all of the same length.
    pub rows: Vec<Vec<f64>>,
    /// 1-based source line of each row (for error messages downstream).
    pub lines: Vec<usize>,
    /// The source name given to [`parse_numeric_table`].
    pub source_name: String,
}

impl NumericTable {
    /// Number of columns (0 for an empty table).
    pub fn ncols(&self) -> usize {
        self.rows.first().map_or(0, Vec::len)
    }

    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.rows.len()
    }

    /// Column `i` as a vector.
    pub fn column(&self, i: usize) -> Vec<f64> {
        self.rows.iter().map(|r| r[i]).collect()
    }

    /// Index of a column by header name (case-insensitive).
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.header
            .as_ref()?
            .iter()
            .position(|h| h.eq_ignore_ascii_case(name))
    }

    /// Error unless the table has exactly `n` columns, with a message that
    /// lists what the columns should be.
    pub fn require_columns(&self, n: usize, meaning: &str) -> Result<()> {
        if self.ncols() == n {
            Ok(())
        } else {
            Err(Error::table(
                &self.source_name,
                self.lines.first().copied(),
                format!("expected {n} columns ({meaning}), found {}", self.ncols()),
            ))
        }
    }

    /// Error unless the table has at least `n` rows.
    pub fn require_rows(&self, n: usize) -> Result<()> {
        if self.nrows() >= n {
            Ok(())
        } else {
            Err(Error::table(
                &self.source_name,
                None,
                format!("expected at least {n} data rows, found {}", self.nrows()),
            ))
        }
    }
}

fn split_fields(line: &str) -> impl Iterator<Item = &str> {
    line.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|s| !s.is_empty())
}

/// A number in a table field (Fortran `D` exponents accepted), or `None`.
fn parse_value(field: &str) -> Option<f64> {
    field
        .parse::<f64>()
        .ok()
        .or_else(|| field.replace(['D', 'd'], "E").parse::<f64>().ok())
}

/// The values of a data line, or the reason it is not one.
fn checked_row(
    fields: &[&str],
    parsed: &[Option<f64>],
    first_line: bool,
) -> std::result::Result<Vec<f64>, String> {
    let mut row = Vec::with_capacity(fields.len());
    for (field, value) in fields.iter().zip(parsed) {
        match value {
            Some(v) if v.is_finite() && v.abs() <= MAX_ABS_VALUE => row.push(*v),
            Some(v) if v.is_finite() => {
                return Err(format!(
                    "`{field}` is out of range: table values must be at most {MAX_ABS_VALUE:e} in magnitude"
                ));
            }
            _ if first_line => {
                return Err(format!(
                    "`{field}` is not a finite number (a header line holds only column names; \
                     this first line also has numbers, so it is read as data)"
                ));
            }
            _ => return Err(format!("`{field}` is not a finite number")),
        }
    }
    Ok(row)
}

/// Parse a numeric table from `text`; `source_name` (usually the file path)
/// is used in error messages. Fortran `D` exponents are accepted.
pub fn parse_numeric_table(text: &str, source_name: &str) -> Result<NumericTable> {
    let mut table = NumericTable {
        source_name: source_name.to_string(),
        ..NumericTable::default()
    };
    for (index, raw) in text.lines().enumerate() {
        let line_no = index + 1;
        let content = raw.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let fields: Vec<&str> = split_fields(content).collect();
        let parsed: Vec<Option<f64>> = fields.iter().map(|f| parse_value(f)).collect();
        if table.rows.is_empty() && table.header.is_none() && parsed.iter().all(Option::is_none) {
            table.header = Some(fields.iter().map(|s| s.to_string()).collect());
            continue;
        }
        let first_line = table.rows.is_empty() && table.header.is_none();
        let row = checked_row(&fields, &parsed, first_line)
            .map_err(|r| Error::table(source_name, Some(line_no), r))?;
        let expected = table
            .rows
            .first()
            .map(Vec::len)
            .or(table.header.as_ref().map(Vec::len));
        if let Some(n) = expected {
            if row.len() != n {
                return Err(Error::table(
                    source_name,
                    Some(line_no),
                    format!("{} values on this line, but {n} columns", row.len()),
                ));
            }
        }
        table.rows.push(row);
        table.lines.push(line_no);
    }
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_header_comments_and_separators() {
        let text = "# a comment\nomega_rad_s, s_m2_s\n0.1, 1.0\n0.2;2.0 # trailing\n\n0.3 3.0D-1\n";
        let t = parse_numeric_table(text, "spec.csv").unwrap();
        assert_eq!(t.header.as_ref().unwrap()[1], "s_m2_s");
        assert_eq!(t.column(0), vec![0.1, 0.2, 0.3]);
        assert_eq!(t.column(1), vec![1.0, 2.0, 0.3]);
        assert_eq!(t.lines, vec![3, 4, 6]);
        assert_eq!(t.column_index("S_M2_S"), Some(1));
    }

    #[test]
    fn errors_name_file_and_line() {
        let e = parse_numeric_table("1,2\n3,x\n", "qtf.csv")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "qtf.csv:2: `x` is not a finite number");
        let e = parse_numeric_table("a,b\n1,2\n3\n", "qtf.csv")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "qtf.csv:3: 1 values on this line, but 2 columns");
        let t = parse_numeric_table("1,2\n", "d.csv").unwrap();
        let e = t.require_columns(3, "omega, a, b").unwrap_err().to_string();
        assert!(e.starts_with("d.csv:1: expected 3 columns"), "{e}");
    }

    /// A headerless table whose first row has a typo is an error at line 1
    /// (it used to be taken as a header and silently dropped).
    #[test]
    fn first_row_with_a_typo_is_an_error_not_a_header() {
        let e = parse_numeric_table("# spectrum\n0.1, 1.O\n0.2, 2.0\n", "s.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("s.csv:2: `1.O` is not a finite number (a header line holds only column names"),
            "{e}"
        );
        // A header of names only is still a header.
        let t = parse_numeric_table("omega_rad_s damping_n_s_m3\n0.5 1.0\n", "d.csv").unwrap();
        assert_eq!(t.header.unwrap().len(), 2);
        assert_eq!(t.rows, vec![vec![0.5, 1.0]]);
    }

    /// NaN, infinities, overflowing literals and absurd magnitudes are refused with the line.
    #[test]
    fn non_finite_and_absurd_values_are_refused() {
        for (text, bad) in [
            ("w,s\n0.1,NaN\n", "`NaN` is not a finite number"),
            ("w,s\n0.1,inf\n", "`inf` is not a finite number"),
            ("w,s\n0.1,1e999\n", "`1e999` is not a finite number"),
            ("w,s\n0.1,1e308\n", "`1e308` is out of range"),
            ("w,s\n0.1,-1.5D200\n", "`-1.5D200` is out of range"),
        ] {
            let e = parse_numeric_table(text, "t.csv").unwrap_err().to_string();
            assert!(e.starts_with(&format!("t.csv:2: {bad}")), "{text:?}: {e}");
        }
        let t = parse_numeric_table("1e100,-1e100\n", "t.csv").unwrap();
        assert_eq!(t.rows[0], vec![1e100, -1e100]);
    }
}
