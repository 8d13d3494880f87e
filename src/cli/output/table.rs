//! Rows of typed columns, written as aligned text or CSV one row at a time.

use super::{number, Format};
use std::io::{self, Write};

/// How a float column prints in text (CSV and JSON always carry every digit, [`number`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Every digit ([`number`]).
    Exact,
    /// Scientific with this many digits after the point.
    Sci(usize),
    /// Fixed with this many digits after the point.
    Fixed(usize),
}

/// A column: its name, its unit (`""` for none), its text width and style.
#[derive(Debug, Clone, Copy)]
pub struct Column {
    /// The name (a CSV header without spaces, as the JSON key).
    pub name: &'static str,
    /// The unit: `rad/s`, `m`, `deg`, ... or `""`.
    pub unit: &'static str,
    /// The text width (right-aligned); headers wider than this widen the column.
    pub width: usize,
    /// How a float prints in text.
    pub style: Style,
}

impl Column {
    /// A column.
    pub const fn new(name: &'static str, unit: &'static str, width: usize, style: Style) -> Self {
        Column {
            name,
            unit,
            width,
            style,
        }
    }

    /// The header: `name [unit]`, or `name`.
    pub fn header(&self) -> String {
        if self.unit.is_empty() {
            self.name.to_string()
        } else {
            format!("{} [{}]", self.name, self.unit)
        }
    }

    fn text_width(&self) -> usize {
        self.width.max(self.header().len())
    }
}

/// One value of a row.
#[derive(Debug, Clone)]
pub enum Cell {
    /// A float.
    Float(f64),
    /// A whole number.
    Int(usize),
    /// A word.
    Text(String),
}

impl From<f64> for Cell {
    fn from(x: f64) -> Self {
        Cell::Float(x)
    }
}

impl From<usize> for Cell {
    fn from(n: usize) -> Self {
        Cell::Int(n)
    }
}

impl From<&str> for Cell {
    fn from(s: &str) -> Self {
        Cell::Text(s.to_string())
    }
}

impl From<String> for Cell {
    fn from(s: String) -> Self {
        Cell::Text(s)
    }
}

/// A table written row by row in text or CSV.
pub struct Table {
    columns: Vec<Column>,
    format: Format,
}

/// CSV quoting of one field (only when it needs it).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl Table {
    /// A table of `columns` in `format` (Text or Csv; Json tables are written by the
    /// subcommands through [`super::JsonWriter`]).
    pub fn new(columns: &[Column], format: Format) -> Self {
        Table {
            columns: columns.to_vec(),
            format,
        }
    }

    /// The format: text or CSV.
    pub fn format(&self) -> Format {
        self.format
    }

    /// The header line.
    pub fn header(&self, out: &mut impl Write) -> io::Result<()> {
        let cells: Vec<String> = self.columns.iter().map(Column::header).collect();
        match self.format {
            Format::Csv => {
                let line: Vec<String> = cells.iter().map(|c| csv_field(c)).collect();
                writeln!(out, "{}", line.join(","))
            }
            _ => {
                let line: Vec<String> = self
                    .columns
                    .iter()
                    .zip(&cells)
                    .map(|(c, h)| format!("{h:>w$}", w = c.text_width()))
                    .collect();
                writeln!(out, "{}", line.join("  "))
            }
        }
    }

    /// One row (one cell a column).
    pub fn row(&self, out: &mut impl Write, cells: &[Cell]) -> io::Result<()> {
        debug_assert_eq!(cells.len(), self.columns.len());
        let csv = self.format == Format::Csv;
        let mut line = String::with_capacity(16 * cells.len());
        for (k, (c, v)) in self.columns.iter().zip(cells).enumerate() {
            if k > 0 {
                line.push_str(if csv { "," } else { "  " });
            }
            let s = match v {
                Cell::Float(x) if csv => number(*x),
                Cell::Float(x) => match c.style {
                    Style::Exact => number(*x),
                    Style::Sci(p) => format!("{x:.p$e}"),
                    Style::Fixed(p) => format!("{x:.p$}"),
                },
                Cell::Int(n) => n.to_string(),
                Cell::Text(t) if csv => csv_field(t),
                Cell::Text(t) => t.clone(),
            };
            if csv {
                line.push_str(&s);
            } else {
                line.push_str(&format!("{s:>w$}", w = c.text_width()));
            }
        }
        line.push('\n');
        out.write_all(line.as_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const COLS: [Column; 3] = [
        Column::new("speed", "rad/s", 10, Style::Exact),
        Column::new("a", "m", 12, Style::Sci(3)),
        Column::new("whirl", "", 8, Style::Exact),
    ];

    #[test]
    fn text_and_csv_say_the_unit() {
        let mut out = Vec::new();
        let t = Table::new(&COLS, Format::Csv);
        t.header(&mut out).unwrap();
        t.row(&mut out, &[0.1.into(), 1.25e-5.into(), "forward".into()])
            .unwrap();
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "speed [rad/s],a [m],whirl\n0.1,0.0000125,forward\n"
        );
        let mut out = Vec::new();
        let t = Table::new(&COLS, Format::Text);
        t.header(&mut out).unwrap();
        t.row(&mut out, &[0.1.into(), 1.25e-5.into(), "forward".into()])
            .unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(
            text.starts_with("speed [rad/s]         a [m]     whirl\n"),
            "{text}"
        );
        assert!(text.contains("1.250e-5"));
    }
}
