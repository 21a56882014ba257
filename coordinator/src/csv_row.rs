//! A CSV log's columns as one table of names and formatters, so that its header and its rows
//! cannot drift apart.

/// One column: its header name and how a row shows it.
pub struct Column<T> {
    /// The header's name.
    pub name: &'static str,
    /// The row's field (no commas or newlines).
    pub value: fn(&T) -> String,
}

/// The header line of `columns` (no newline).
pub fn header<T>(columns: &[Column<T>]) -> String {
    columns.iter().map(|c| c.name).collect::<Vec<_>>().join(",")
}

/// The line of `item` under `columns` (no newline).
pub fn row<T>(columns: &[Column<T>], item: &T) -> String {
    let mut line = String::new();
    for (i, column) in columns.iter().enumerate() {
        if i > 0 {
            line.push(',');
        }
        line.push_str(&(column.value)(item));
    }
    line
}

/// Where `name` sits in `columns`.
pub fn position<T>(columns: &[Column<T>], name: &str) -> Option<usize> {
    columns.iter().position(|c| c.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_and_row_line_up() {
        let columns: &[Column<(u32, f64)>] = &[
            Column {
                name: "a",
                value: |r| r.0.to_string(),
            },
            Column {
                name: "b",
                value: |r| format!("{:.3}", r.1),
            },
        ];
        assert_eq!(header(columns), "a,b");
        assert_eq!(row(columns, &(7, 0.5)), "7,0.500");
        assert_eq!(position(columns, "b"), Some(1));
    }
}
