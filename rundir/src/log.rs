//! A CSV log of typed rows: its header comes from the row type's fields, an older log (its
//! header a prefix of the current one) is upgraded in place with the new columns empty or
//! zero, and a half-written last line left by a crash is cut off before anything is appended.

use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::RunDirError;

/// A log open for appending rows of `T`.
pub struct CsvLog<T> {
    path: PathBuf,
    /// The csv crate's writer buffers the rows itself.
    out: csv::Writer<File>,
    row: PhantomData<T>,
}

impl<T: Serialize + DeserializeOwned + Default> CsvLog<T> {
    /// Opens (creating with a header) the log at `path` and returns it with the rows it
    /// already holds. A torn last line is cut, and an older log gets the new columns.
    pub fn open(path: &Path) -> Result<(Self, Vec<T>), RunDirError> {
        let mut rows = Vec::new();
        let mut fresh = true;
        if path.exists() {
            let text = fs::read_to_string(path).map_err(io(path))?;
            let complete = complete_lines(&text);
            if complete.len() != text.len() {
                tracing::warn!(path = %path.display(), "cutting a half-written last line");
                fs::write(path, complete).map_err(io(path))?;
            }
            if !complete.is_empty() {
                fresh = false;
                let have = complete.lines().next().unwrap_or("");
                let full = header::<T>();
                if have != full {
                    if !full.starts_with(&format!("{have},")) {
                        return Err(RunDirError::Header {
                            path: path.to_path_buf(),
                            why: format!("expected {full:?}, found {have:?}"),
                        });
                    }
                    rows = parse(path, complete)?;
                    write_atomic(path, render(&rows))?;
                    tracing::info!(path = %path.display(), columns = full.split(',').count() - have.split(',').count(), "added the new columns to an older log");
                } else {
                    rows = parse(path, complete)?;
                }
            }
        }
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(io(path))?;
        let mut log = CsvLog {
            path: path.to_path_buf(),
            out: appender(file),
            row: PhantomData,
        };
        if fresh {
            let header = header::<T>();
            log.out
                .write_record(header.split(','))
                .map_err(|e| io(path)(e.into()))?;
            log.flush()?;
        }
        Ok((log, rows))
    }

    /// Appends one row (buffered until [`CsvLog::flush`]).
    pub fn append(&mut self, row: &T) -> Result<(), RunDirError> {
        self.out
            .serialize(row)
            .map_err(|e| io(&self.path)(e.into()))
    }

    /// Pushes the appended rows to the OS (after each report, so a crash loses nothing
    /// acknowledged).
    pub fn flush(&mut self) -> Result<(), RunDirError> {
        self.out.flush().map_err(io(&self.path))
    }

    /// Flushes and makes the appended rows durable.
    pub fn sync(&mut self) -> Result<(), RunDirError> {
        self.flush()?;
        self.out.get_ref().sync_data().map_err(io(&self.path))
    }

    /// Replaces the whole log with `rows`, atomically, and goes on appending after them.
    pub fn replace(&mut self, rows: &[T]) -> Result<(), RunDirError> {
        self.flush()?;
        write_atomic(&self.path, render(rows))?;
        let file = OpenOptions::new()
            .append(true)
            .open(&self.path)
            .map_err(io(&self.path))?;
        self.out = appender(file);
        Ok(())
    }

    /// The log's file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// A writer of rows (no header) at the end of `file`.
fn appender(file: File) -> csv::Writer<File> {
    csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(file)
}

/// The rows of the log at `path`, read only (an older log is read with the new columns at
/// their defaults, without rewriting it). Any log whose header holds the columns `T` needs
/// reads, whatever else it has: the report reads the release's logs this way.
pub fn read<T: DeserializeOwned>(path: &Path) -> Result<Vec<T>, RunDirError> {
    let text = fs::read_to_string(path).map_err(io(path))?;
    parse(path, complete_lines(&text))
}

/// The header line of a log of `T` (no newline).
pub fn header<T: Serialize + Default>() -> String {
    let mut out = csv::WriterBuilder::new().from_writer(Vec::new());
    out.serialize(T::default()).expect("a row serialises");
    let bytes = out.into_inner().expect("writing to memory");
    let text = String::from_utf8(bytes).expect("a header is UTF-8");
    text.lines().next().unwrap_or("").to_string()
}

/// The line of `row` (no newline).
pub fn line<T: Serialize>(row: &T) -> String {
    let mut out = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    out.serialize(row).expect("a row serialises");
    let bytes = out.into_inner().expect("writing to memory");
    let text = String::from_utf8(bytes).expect("a row is UTF-8");
    text.trim_end_matches('\n').to_string()
}

/// `row`'s numeric cells by column name (empty and text cells left out).
pub fn numbers<T: Serialize + Default>(row: &T) -> Vec<(String, f64)> {
    let line = line(row);
    header::<T>()
        .split(',')
        .zip(line.split(','))
        .filter_map(|(name, cell)| Some((name.to_string(), cell.parse().ok()?)))
        .collect()
}

/// `text` up to and including its last newline.
fn complete_lines(text: &str) -> &str {
    match text.rfind('\n') {
        Some(end) => &text[..=end],
        None => "",
    }
}

fn parse<T: DeserializeOwned>(path: &Path, text: &str) -> Result<Vec<T>, RunDirError> {
    let mut reader = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    reader
        .deserialize()
        .map(|row| {
            row.map_err(|e| RunDirError::Corrupt {
                path: path.to_path_buf(),
                line: e.position().map_or(0, |p| p.line()),
                why: match e.kind() {
                    csv::ErrorKind::Deserialize { err, .. } => err.to_string(),
                    _ => e.to_string(),
                },
            })
        })
        .collect()
}

fn render<T: Serialize + Default>(rows: &[T]) -> String {
    let mut text = format!("{}\n", header::<T>());
    for row in rows {
        text.push_str(&line(row));
        text.push('\n');
    }
    text
}

/// Writes a file (any of the run directory's) by writing a temporary one beside it, syncing
/// it and renaming it over, so that a reader never sees half of it.
pub fn write_atomic(path: &Path, bytes: impl AsRef<[u8]>) -> Result<(), RunDirError> {
    let tmp = path.with_extension("tmp");
    let mut file = File::create(&tmp).map_err(io(&tmp))?;
    file.write_all(bytes.as_ref()).map_err(io(&tmp))?;
    file.sync_all().map_err(io(&tmp))?;
    fs::rename(&tmp, path).map_err(io(path))
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> RunDirError + '_ {
    move |source| RunDirError::Io {
        path: path.to_path_buf(),
        source,
    }
}
