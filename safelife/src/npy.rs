//! Generic NumPy `.npy` / `.npz` reading and writing (little-endian, C order, format 1.0–3.0).
//!
//! Depends only on std, `thiserror` and `zip`, so it can be dropped into another crate.
//! Reading never trusts sizes from the input: every allocation is bounded by bytes that
//! are actually present, and every malformed input returns an [`NpyError`].

use std::fmt;
use std::io::{Cursor, Read, Write};
use std::path::{Path, PathBuf};

/// The six magic bytes every `.npy` file starts with.
pub const MAGIC: &[u8; 6] = b"\x93NUMPY";

/// Largest uncompressed `.npz` member accepted (guards against zip bombs); a reader that
/// knows its members' sizes passes tighter limits to [`read_npz_raw_within`].
pub const MAX_MEMBER_BYTES: u64 = 1 << 28;

/// Deepest nesting of brackets accepted in a header (guards the recursive parser's stack).
pub const MAX_NESTING: usize = 32;

// numpy pads the preamble + header to this alignment so the data can be memory-mapped.
const ARRAY_ALIGN: usize = 64;

/// Everything that can go wrong reading or writing `.npy` / `.npz` data.
#[derive(Debug, thiserror::Error)]
pub enum NpyError {
    /// The first six bytes are not `\x93NUMPY`.
    #[error("not a .npy file: bad magic bytes {0:02x?}")]
    BadMagic(Vec<u8>),
    /// A format version other than 1.0, 2.0 or 3.0.
    #[error("unsupported .npy format version {major}.{minor}")]
    UnsupportedVersion {
        /// Major version byte.
        major: u8,
        /// Minor version byte.
        minor: u8,
    },
    /// The input ends before a part of the file it announces.
    #[error("truncated .npy: {what} needs {needed} bytes, only {available} present")]
    Truncated {
        /// Which part is cut off.
        what: &'static str,
        /// Bytes the part needs.
        needed: u64,
        /// Bytes present.
        available: u64,
    },
    /// A version 3.0 header is not UTF-8.
    #[error("header is not valid UTF-8 (format version 3.0)")]
    HeaderEncoding,
    /// The header is not a well-formed Python literal.
    #[error("malformed header at character {pos}: {msg}")]
    HeaderSyntax {
        /// Character offset inside the header text.
        pos: usize,
        /// What the parser expected.
        msg: String,
    },
    /// The header is a literal but not a dict.
    #[error("header is not a dict literal")]
    HeaderNotDict,
    /// A required header key is absent.
    #[error("header lacks key '{0}'")]
    MissingHeaderKey(&'static str),
    /// The header has a key numpy does not write (numpy rejects these too).
    #[error("header has unexpected key '{0}'")]
    UnexpectedHeaderKey(String),
    /// A header key appears twice.
    #[error("header repeats key '{0}'")]
    DuplicateHeaderKey(String),
    /// A header value has the wrong Python type.
    #[error("header key '{key}' must be {expected}")]
    HeaderValue {
        /// The offending key.
        key: &'static str,
        /// What it should hold.
        expected: &'static str,
    },
    /// `fortran_order` is True.
    #[error("Fortran-ordered arrays are not supported")]
    FortranOrder,
    /// A big-endian type string.
    #[error("big-endian dtype '{0}' is not supported")]
    BigEndian(String),
    /// A type string outside the supported set.
    #[error("unsupported dtype '{0}'")]
    UnsupportedDtype(String),
    /// A structured dtype that is malformed or uses unsupported features.
    #[error("bad structured dtype: {0}")]
    BadRecordDtype(String),
    /// shape × itemsize does not fit in usize.
    #[error("array size overflows: shape {shape:?} with item size {itemsize}")]
    SizeOverflow {
        /// The declared shape.
        shape: Vec<usize>,
        /// Bytes per element.
        itemsize: usize,
    },
    /// The data section is not exactly product(shape) × itemsize bytes.
    #[error("data length mismatch: shape {shape:?} x {itemsize} bytes needs {expected} bytes, found {found}")]
    DataLength {
        /// The declared shape.
        shape: Vec<usize>,
        /// Bytes per element.
        itemsize: usize,
        /// Bytes needed.
        expected: usize,
        /// Bytes present.
        found: usize,
    },
    /// A UTF-32 unit that is not a Unicode scalar value.
    #[error("invalid UTF-32 code unit {0:#x} in unicode string")]
    InvalidUnicode(u32),
    /// A bool byte other than 0 or 1.
    #[error("invalid bool byte {0:#04x} (expected 0 or 1)")]
    InvalidBool(u8),
    /// An error inside one field of a structured array.
    #[error("field '{field}': {source}")]
    InField {
        /// Field name.
        field: String,
        /// The underlying error.
        #[source]
        source: Box<NpyError>,
    },
    /// An in-memory array whose data disagrees with its dtype or shape (writing).
    #[error("inconsistent array: {0}")]
    InvalidArray(String),
    /// The zip container is unreadable.
    #[error("zip archive: {0}")]
    Zip(#[from] zip::result::ZipError),
    /// An error inside one `.npz` member.
    #[error("member '{member}': {source}")]
    Member {
        /// Member name as stored in the zip.
        member: String,
        /// The underlying error.
        #[source]
        source: Box<NpyError>,
    },
    /// Two `.npz` members map to the same key.
    #[error("duplicate member '{0}'")]
    DuplicateMember(String),
    /// A member whose uncompressed size is over its limit.
    #[error("member size {found} bytes is over its limit of {limit} bytes (a zip bomb, or not a file of this kind)")]
    MemberTooLarge {
        /// Size declared in the zip directory.
        found: u64,
        /// The limit.
        limit: u64,
    },
    /// A member not matching its declared size.
    #[error("member size {found} bytes: {msg}")]
    MemberSize {
        /// Size seen.
        found: u64,
        /// What is wrong with it.
        msg: &'static str,
    },
    /// An I/O error without a file path (in-memory streams).
    #[error("I/O error: {0}")]
    Io(#[from] std::io::Error),
    /// An I/O error on a file.
    #[error("{path}: {source}")]
    File {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
}

type Result<T> = std::result::Result<T, NpyError>;

fn in_member(member: &str) -> impl FnOnce(NpyError) -> NpyError + '_ {
    move |e| NpyError::Member {
        member: member.to_string(),
        source: Box::new(e),
    }
}

fn in_field(field: &str) -> impl FnOnce(NpyError) -> NpyError + '_ {
    move |e| NpyError::InField {
        field: field.to_string(),
        source: Box::new(e),
    }
}

// ---------------------------------------------------------------------------------------
// dtypes

/// Element type of an array (always little-endian on disk).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Dtype {
    /// `|u1`
    U8,
    /// `<u2`
    U16,
    /// `<i4`
    I32,
    /// `<i8`
    I64,
    /// `<f4`
    F32,
    /// `<f8`
    F64,
    /// `|b1`
    Bool,
    /// `<U{n}`: fixed-width UTF-32LE string of `n` code points, NUL padded.
    Unicode(usize),
    /// Packed structured dtype (numpy's list-of-tuples descr).
    Record(Vec<Field>),
}

/// One field of a structured dtype.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Field {
    /// Field name.
    pub name: String,
    /// Element type of the field.
    pub dtype: Dtype,
    /// Per-record shape of the field; empty for a scalar field.
    pub subshape: Vec<usize>,
}

impl Field {
    /// Number of elements the field holds per record (`None` on overflow).
    pub fn count(&self) -> Option<usize> {
        checked_product(&self.subshape)
    }

    /// Bytes the field takes per record (`None` on overflow).
    pub fn itemsize(&self) -> Option<usize> {
        self.count()?.checked_mul(self.dtype.itemsize()?)
    }
}

impl Dtype {
    /// Bytes per element (`None` if it overflows usize).
    pub fn itemsize(&self) -> Option<usize> {
        match self {
            Dtype::U8 | Dtype::Bool => Some(1),
            Dtype::U16 => Some(2),
            Dtype::I32 | Dtype::F32 => Some(4),
            Dtype::I64 | Dtype::F64 => Some(8),
            Dtype::Unicode(n) => n.checked_mul(4),
            Dtype::Record(fields) => fields
                .iter()
                .try_fold(0usize, |acc, f| acc.checked_add(f.itemsize()?)),
        }
    }

    /// The descr as numpy writes it in a header: a quoted type string or a list of tuples.
    pub fn descr(&self) -> String {
        match self {
            Dtype::Record(fields) => {
                let parts: Vec<String> = fields
                    .iter()
                    .map(|f| {
                        if f.subshape.is_empty() {
                            format!("({}, {})", py_repr_str(&f.name), f.dtype.descr())
                        } else {
                            format!(
                                "({}, {}, {})",
                                py_repr_str(&f.name),
                                f.dtype.descr(),
                                shape_repr(&f.subshape)
                            )
                        }
                    })
                    .collect();
                format!("[{}]", parts.join(", "))
            }
            other => format!("'{}'", other.type_str()),
        }
    }

    /// Parse a descr given as Python literal text, e.g. `'<u2'` or `[('a', '<i8', (2,))]`.
    pub fn parse_descr(text: &str) -> Result<Dtype> {
        let value = PyParser::new(text).parse_all()?;
        Dtype::from_py(&value)
    }

    // Type string for non-record dtypes; records are never asked for one.
    fn type_str(&self) -> String {
        match self {
            Dtype::U8 => "|u1".into(),
            Dtype::U16 => "<u2".into(),
            Dtype::I32 => "<i4".into(),
            Dtype::I64 => "<i8".into(),
            Dtype::F32 => "<f4".into(),
            Dtype::F64 => "<f8".into(),
            Dtype::Bool => "|b1".into(),
            Dtype::Unicode(n) => format!("<U{n}"),
            Dtype::Record(_) => self.descr(),
        }
    }

    fn from_type_str(s: &str) -> Result<Dtype> {
        let unsupported = || NpyError::UnsupportedDtype(s.to_string());
        let mut chars = s.chars();
        let order = chars.next().ok_or_else(unsupported)?;
        let code = chars.as_str();
        if order == '>' {
            return Err(NpyError::BigEndian(s.to_string()));
        }
        let one_byte = match code {
            "u1" => Some(Dtype::U8),
            "b1" => Some(Dtype::Bool),
            _ => None,
        };
        if let Some(dt) = one_byte {
            // numpy writes '|' for single-byte types; '<' is harmless and accepted.
            return if order == '|' || order == '<' {
                Ok(dt)
            } else {
                Err(unsupported())
            };
        }
        if order != '<' {
            return Err(unsupported());
        }
        match code {
            "u2" => Ok(Dtype::U16),
            "i4" => Ok(Dtype::I32),
            "i8" => Ok(Dtype::I64),
            "f4" => Ok(Dtype::F32),
            "f8" => Ok(Dtype::F64),
            _ => {
                let digits = code.strip_prefix('U').ok_or_else(unsupported)?;
                if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
                    return Err(unsupported());
                }
                let n: usize = digits.parse().map_err(|_| unsupported())?;
                // A zero-width string has itemsize 0, which would let a tiny file declare
                // an enormous element count.
                if n == 0 {
                    return Err(unsupported());
                }
                Ok(Dtype::Unicode(n))
            }
        }
    }

    fn from_py(value: &Py) -> Result<Dtype> {
        let dtype = match value {
            Py::Str(s) => Dtype::from_type_str(s)?,
            Py::List(items) => {
                if items.is_empty() {
                    return Err(NpyError::BadRecordDtype("no fields".into()));
                }
                let mut fields: Vec<Field> = Vec::with_capacity(items.len());
                for item in items {
                    let field = Field::from_py(item)?;
                    if fields.iter().any(|f| f.name == field.name) {
                        return Err(NpyError::BadRecordDtype(format!(
                            "duplicate field name '{}'",
                            field.name
                        )));
                    }
                    fields.push(field);
                }
                Dtype::Record(fields)
            }
            _ => {
                return Err(NpyError::HeaderValue {
                    key: "descr",
                    expected: "a type string or a list of field tuples",
                })
            }
        };
        match dtype.itemsize() {
            Some(n) if n > 0 => Ok(dtype),
            Some(_) => Err(NpyError::BadRecordDtype("item size is zero".into())),
            None => Err(NpyError::BadRecordDtype("item size overflows".into())),
        }
    }

    // How many NpyArray values decoding one element creates; bounds memory per input byte.
    fn arrays_per_item(&self) -> Option<usize> {
        match self {
            Dtype::Record(fields) => fields.iter().try_fold(0usize, |acc, f| {
                let inner = f.count()?.checked_mul(f.dtype.arrays_per_item()?)?;
                acc.checked_add(1)?.checked_add(inner)
            }),
            _ => Some(0),
        }
    }
}

impl fmt::Display for Dtype {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.type_str())
    }
}

impl Field {
    fn from_py(item: &Py) -> Result<Field> {
        let bad = |msg: &str| NpyError::BadRecordDtype(msg.to_string());
        let (name_py, dtype_py, shape_py) = match item {
            Py::Tuple(parts) => match &parts[..] {
                [n, d] => (n, d, None),
                [n, d, s] => (n, d, Some(s)),
                _ => return Err(bad("each field must be a (name, dtype[, shape]) tuple")),
            },
            _ => return Err(bad("each field must be a (name, dtype[, shape]) tuple")),
        };
        let name = match name_py {
            Py::Str(s) if !s.is_empty() => s.clone(),
            Py::Str(_) => return Err(bad("empty field name (padding fields are unsupported)")),
            Py::Tuple(_) => return Err(bad("field titles are unsupported")),
            _ => return Err(bad("field name must be a string")),
        };
        let dtype = Dtype::from_py(dtype_py).map_err(in_field(&name))?;
        let subshape = match shape_py {
            None => Vec::new(),
            Some(Py::Int(n)) => vec![to_dim(*n).map_err(in_field(&name))?],
            Some(Py::Tuple(dims)) => dims
                .iter()
                .map(|d| match d {
                    Py::Int(n) => to_dim(*n),
                    _ => Err(bad("subshape entries must be integers")),
                })
                .collect::<Result<Vec<usize>>>()
                .map_err(in_field(&name))?,
            Some(_) => return Err(bad("subshape must be a tuple of integers")),
        };
        // Zero-size fields would let records multiply into arrays with no bytes behind them.
        if subshape.contains(&0) {
            return Err(NpyError::BadRecordDtype(format!(
                "field '{name}' has zero-size subshape {subshape:?}"
            )));
        }
        Ok(Field {
            name,
            dtype,
            subshape,
        })
    }
}

fn to_dim(n: i64) -> Result<usize> {
    usize::try_from(n).map_err(|_| NpyError::HeaderValue {
        key: "shape",
        expected: "a tuple of non-negative integers",
    })
}

fn checked_product(dims: &[usize]) -> Option<usize> {
    dims.iter().try_fold(1usize, |acc, &d| acc.checked_mul(d))
}

/// Python repr of a shape tuple: `()`, `(2,)`, `(26, 26)`.
pub fn shape_repr(shape: &[usize]) -> String {
    match shape {
        [] => "()".into(),
        [n] => format!("({n},)"),
        _ => {
            let parts: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
            format!("({})", parts.join(", "))
        }
    }
}

// Mirrors Python 3's str.__repr__ closely enough for field names: quote choice and escapes.
fn py_repr_str(s: &str) -> String {
    let quote = if s.contains('\'') && !s.contains('"') {
        '"'
    } else {
        '\''
    };
    let mut out = String::with_capacity(s.len() + 2);
    out.push(quote);
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if c == quote => {
                out.push('\\');
                out.push(c);
            }
            // Python escapes C0/C1 controls, NBSP and soft hyphen as \xNN.
            c if (c as u32) < 0x20 || (0x7f..=0xa0).contains(&(c as u32)) || c == '\u{ad}' => {
                out.push_str(&format!("\\x{:02x}", c as u32));
            }
            c => out.push(c),
        }
    }
    out.push(quote);
    out
}

// ---------------------------------------------------------------------------------------
// Python literal parser (the subset numpy headers use)

#[derive(Debug, Clone, PartialEq)]
enum Py {
    Str(String),
    Int(i64),
    Bool(bool),
    None,
    Tuple(Vec<Py>),
    List(Vec<Py>),
    Dict(Vec<(String, Py)>),
}

struct PyParser {
    chars: Vec<char>,
    pos: usize,
}

impl PyParser {
    fn new(text: &str) -> Self {
        PyParser {
            chars: text.chars().collect(),
            pos: 0,
        }
    }

    fn err(&self, msg: impl Into<String>) -> NpyError {
        NpyError::HeaderSyntax {
            pos: self.pos,
            msg: msg.into(),
        }
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn skip_ws(&mut self) {
        while matches!(self.peek(), Some(' ' | '\t' | '\n' | '\r')) {
            self.pos += 1;
        }
    }

    fn parse_all(mut self) -> Result<Py> {
        let value = self.value(0)?;
        self.skip_ws();
        match self.peek() {
            None => Ok(value),
            Some(c) => Err(self.err(format!("unexpected '{c}' after the literal"))),
        }
    }

    fn value(&mut self, depth: usize) -> Result<Py> {
        if depth > MAX_NESTING {
            return Err(self.err("nesting too deep"));
        }
        self.skip_ws();
        let c = self
            .peek()
            .ok_or_else(|| self.err("unexpected end of header"))?;
        match c {
            '{' => self.dict(depth),
            '[' => {
                self.pos += 1;
                let (items, _) = self.sequence(']', depth)?;
                Ok(Py::List(items))
            }
            '(' => {
                self.pos += 1;
                let (mut items, had_comma) = self.sequence(')', depth)?;
                // Python: "(x)" is just x; only a comma makes a one-element tuple.
                if items.len() == 1 && !had_comma {
                    Ok(items.remove(0))
                } else {
                    Ok(Py::Tuple(items))
                }
            }
            '\'' | '"' => self.string(),
            'u' | 'U' if matches!(self.chars.get(self.pos + 1), Some('\'' | '"')) => {
                // Python 2 era headers may carry u'' prefixes.
                self.pos += 1;
                self.string()
            }
            '-' | '+' | '0'..='9' => self.int(),
            c if c.is_ascii_alphabetic() || c == '_' => self.ident(),
            c => Err(self.err(format!("unexpected '{c}'"))),
        }
    }

    // Parses items up to `close` (already past the opener); reports whether any comma was seen.
    fn sequence(&mut self, close: char, depth: usize) -> Result<(Vec<Py>, bool)> {
        let mut items = Vec::new();
        let mut had_comma = false;
        loop {
            self.skip_ws();
            match self.peek() {
                None => return Err(self.err(format!("missing '{close}'"))),
                Some(c) if c == close => {
                    self.pos += 1;
                    return Ok((items, had_comma));
                }
                Some(_) => {}
            }
            items.push(self.value(depth + 1)?);
            self.skip_ws();
            match self.peek() {
                Some(',') => {
                    self.pos += 1;
                    had_comma = true;
                }
                Some(c) if c == close => {}
                None => return Err(self.err(format!("missing '{close}'"))),
                Some(c) => return Err(self.err(format!("expected ',' or '{close}', found '{c}'"))),
            }
        }
    }

    fn dict(&mut self, depth: usize) -> Result<Py> {
        self.pos += 1;
        let mut entries = Vec::new();
        loop {
            self.skip_ws();
            match self.peek() {
                None => return Err(self.err("missing '}'")),
                Some('}') => {
                    self.pos += 1;
                    return Ok(Py::Dict(entries));
                }
                Some(_) => {}
            }
            let key = match self.value(depth + 1)? {
                Py::Str(s) => s,
                _ => return Err(self.err("dict keys must be strings")),
            };
            self.skip_ws();
            if self.peek() != Some(':') {
                return Err(self.err("expected ':' after dict key"));
            }
            self.pos += 1;
            let value = self.value(depth + 1)?;
            entries.push((key, value));
            self.skip_ws();
            match self.peek() {
                Some(',') => self.pos += 1,
                Some('}') => {}
                None => return Err(self.err("missing '}'")),
                Some(c) => return Err(self.err(format!("expected ',' or '}}', found '{c}'"))),
            }
        }
    }

    fn string(&mut self) -> Result<Py> {
        let quote = self.peek().ok_or_else(|| self.err("expected a string"))?;
        self.pos += 1;
        let mut out = String::new();
        loop {
            let c = self.peek().ok_or_else(|| self.err("unterminated string"))?;
            self.pos += 1;
            if c == quote {
                return Ok(Py::Str(out));
            }
            if c == '\n' {
                return Err(self.err("newline inside string"));
            }
            if c != '\\' {
                out.push(c);
                continue;
            }
            let e = self.peek().ok_or_else(|| self.err("unterminated escape"))?;
            self.pos += 1;
            match e {
                '\\' | '\'' | '"' => out.push(e),
                'n' => out.push('\n'),
                'r' => out.push('\r'),
                't' => out.push('\t'),
                'a' => out.push('\x07'),
                'b' => out.push('\x08'),
                'f' => out.push('\x0c'),
                'v' => out.push('\x0b'),
                '\n' => {}
                'x' => out.push(self.hex_escape(2)?),
                'u' => out.push(self.hex_escape(4)?),
                'U' => out.push(self.hex_escape(8)?),
                '0'..='7' => {
                    let mut v = e.to_digit(8).unwrap_or(0);
                    for _ in 0..2 {
                        match self.peek().and_then(|c| c.to_digit(8)) {
                            Some(d) => {
                                v = v * 8 + d;
                                self.pos += 1;
                            }
                            None => break,
                        }
                    }
                    out.push(char::from_u32(v).ok_or_else(|| self.err("bad octal escape"))?);
                }
                // Python keeps unknown escapes verbatim.
                other => {
                    out.push('\\');
                    out.push(other);
                }
            }
        }
    }

    fn hex_escape(&mut self, digits: usize) -> Result<char> {
        let mut v: u32 = 0;
        for _ in 0..digits {
            let d = self
                .peek()
                .and_then(|c| c.to_digit(16))
                .ok_or_else(|| self.err("bad hex escape"))?;
            v = (v << 4) | d;
            self.pos += 1;
        }
        char::from_u32(v).ok_or_else(|| self.err("escape is not a Unicode scalar value"))
    }

    fn int(&mut self) -> Result<Py> {
        let start = self.pos;
        if matches!(self.peek(), Some('-' | '+')) {
            self.pos += 1;
        }
        let digits_start = self.pos;
        while matches!(self.peek(), Some('0'..='9')) {
            self.pos += 1;
        }
        if self.pos == digits_start {
            return Err(self.err("expected digits"));
        }
        let text: String = self.chars[start..self.pos].iter().collect();
        // Python 2 wrote longs as e.g. 10L.
        if matches!(self.peek(), Some('L' | 'l')) {
            self.pos += 1;
        }
        text.parse::<i64>()
            .map(Py::Int)
            .map_err(|_| self.err(format!("integer '{text}' out of range")))
    }

    fn ident(&mut self) -> Result<Py> {
        let start = self.pos;
        while matches!(self.peek(), Some(c) if c.is_ascii_alphanumeric() || c == '_') {
            self.pos += 1;
        }
        let word: String = self.chars[start..self.pos].iter().collect();
        match word.as_str() {
            "True" => Ok(Py::Bool(true)),
            "False" => Ok(Py::Bool(false)),
            "None" => Ok(Py::None),
            _ => {
                self.pos = start;
                Err(self.err(format!("unknown name '{word}'")))
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// header

/// A parsed `.npy` header.
#[derive(Debug, Clone, PartialEq)]
pub struct NpyHeader {
    /// Format version (major, minor).
    pub version: (u8, u8),
    /// Element type.
    pub dtype: Dtype,
    /// Always false for headers this module accepts.
    pub fortran_order: bool,
    /// Array shape.
    pub shape: Vec<usize>,
}

/// Parse the header dict text (the part between the length field and the data).
pub fn parse_header_dict(text: &str) -> Result<(Dtype, bool, Vec<usize>)> {
    let entries = match PyParser::new(text).parse_all()? {
        Py::Dict(entries) => entries,
        _ => return Err(NpyError::HeaderNotDict),
    };
    let mut descr = None;
    let mut fortran = None;
    let mut shape = None;
    for (key, value) in entries {
        let slot = match key.as_str() {
            "descr" => &mut descr,
            "fortran_order" => &mut fortran,
            "shape" => &mut shape,
            _ => return Err(NpyError::UnexpectedHeaderKey(key)),
        };
        if slot.is_some() {
            return Err(NpyError::DuplicateHeaderKey(key));
        }
        *slot = Some(value);
    }
    let descr = descr.ok_or(NpyError::MissingHeaderKey("descr"))?;
    let fortran = match fortran.ok_or(NpyError::MissingHeaderKey("fortran_order"))? {
        Py::Bool(b) => b,
        _ => {
            return Err(NpyError::HeaderValue {
                key: "fortran_order",
                expected: "True or False",
            })
        }
    };
    let shape = match shape.ok_or(NpyError::MissingHeaderKey("shape"))? {
        Py::Tuple(dims) => dims
            .iter()
            .map(|d| match d {
                Py::Int(n) => to_dim(*n),
                _ => Err(NpyError::HeaderValue {
                    key: "shape",
                    expected: "a tuple of non-negative integers",
                }),
            })
            .collect::<Result<Vec<usize>>>()?,
        _ => {
            return Err(NpyError::HeaderValue {
                key: "shape",
                expected: "a tuple of non-negative integers",
            })
        }
    };
    let dtype = Dtype::from_py(&descr)?;
    Ok((dtype, fortran, shape))
}

/// Parse the preamble and header of a `.npy` byte string; returns the header and data offset.
pub fn read_npy_header(bytes: &[u8]) -> Result<(NpyHeader, usize)> {
    let truncated = |what, needed: usize| NpyError::Truncated {
        what,
        needed: needed as u64,
        available: bytes.len() as u64,
    };
    let magic = bytes.get(..6).ok_or_else(|| {
        if MAGIC.starts_with(bytes) {
            truncated("magic", 6)
        } else {
            NpyError::BadMagic(bytes.to_vec())
        }
    })?;
    if magic != MAGIC {
        return Err(NpyError::BadMagic(magic.to_vec()));
    }
    let (major, minor) = match bytes.get(6..8) {
        Some(&[a, b]) => (a, b),
        _ => return Err(truncated("version", 8)),
    };
    let len_size = match (major, minor) {
        (1, 0) => 2,
        (2, 0) | (3, 0) => 4,
        _ => return Err(NpyError::UnsupportedVersion { major, minor }),
    };
    let len_field = bytes
        .get(8..8 + len_size)
        .ok_or_else(|| truncated("header length", 8 + len_size))?;
    let header_len = len_field
        .iter()
        .rev()
        .fold(0usize, |acc, &b| (acc << 8) | b as usize);
    let start = 8 + len_size;
    let end = start
        .checked_add(header_len)
        .ok_or_else(|| truncated("header", usize::MAX))?;
    let raw = bytes
        .get(start..end)
        .ok_or_else(|| truncated("header", end))?;
    let text: String = if major == 3 {
        std::str::from_utf8(raw)
            .map_err(|_| NpyError::HeaderEncoding)?
            .to_string()
    } else {
        // Versions 1 and 2 are latin-1, where every byte is the code point of the same value.
        raw.iter().map(|&b| b as char).collect()
    };
    let (dtype, fortran_order, shape) = parse_header_dict(&text)?;
    Ok((
        NpyHeader {
            version: (major, minor),
            dtype,
            fortran_order,
            shape,
        },
        end,
    ))
}

/// The complete header bytes numpy would write for `dtype` and `shape` (C order).
///
/// Matches `numpy.lib.format` as used for the shipped SafeLife files: version 1.0 unless
/// the header needs more than 65535 bytes (2.0) or non-latin-1 text (3.0), padded with
/// spaces and a final `'\n'` to a multiple of 64 bytes. (numpy >= 1.24 additionally
/// reserves spaces for growing the first axis; those files still read fine.)
pub fn header_bytes(dtype: &Dtype, shape: &[usize]) -> Vec<u8> {
    let text = format!(
        "{{'descr': {}, 'fortran_order': False, 'shape': {}, }}",
        dtype.descr(),
        shape_repr(shape)
    );
    // Header length including spaces and '\n' for a given preamble size.
    let padded = |body_len: usize, prefix: usize| {
        let hlen = body_len + 1;
        hlen + ARRAY_ALIGN - (prefix + hlen) % ARRAY_ALIGN
    };
    let latin1: Option<Vec<u8>> = text.chars().map(|c| u8::try_from(c as u32).ok()).collect();
    let (version, body, len_size) = match latin1 {
        Some(body) if padded(body.len(), 10) <= u16::MAX as usize => (1u8, body, 2),
        Some(body) => (2u8, body, 4),
        None => (3u8, text.into_bytes(), 4),
    };
    let prefix = MAGIC.len() + 2 + len_size;
    let total_header = padded(body.len(), prefix);
    let padlen = total_header - body.len() - 1;
    let mut out = Vec::with_capacity(prefix + total_header);
    out.extend_from_slice(MAGIC);
    out.push(version);
    out.push(0);
    if len_size == 2 {
        // The match above guarantees the v1 header length fits in u16.
        out.extend_from_slice(&(total_header as u16).to_le_bytes());
    } else {
        out.extend_from_slice(&(total_header as u32).to_le_bytes());
    }
    out.extend_from_slice(&body);
    out.resize(out.len() + padlen, b' ');
    out.push(b'\n');
    out
}

// ---------------------------------------------------------------------------------------
// arrays

/// Decoded array elements, one variant per dtype family, flattened in C order.
#[derive(Debug, Clone, PartialEq)]
pub enum ArrayData {
    /// `|u1`
    U8(Vec<u8>),
    /// `<u2`
    U16(Vec<u16>),
    /// `<i4`
    I32(Vec<i32>),
    /// `<i8`
    I64(Vec<i64>),
    /// `<f4`
    F32(Vec<f32>),
    /// `<f8`
    F64(Vec<f64>),
    /// `|b1`
    Bool(Vec<bool>),
    /// `<U{n}`, trailing NULs stripped (as numpy does).
    Unicode(Vec<String>),
    /// Structured: one Vec per record, holding one array per field (shape = field subshape).
    Records(Vec<Vec<NpyArray>>),
}

impl ArrayData {
    /// Number of elements.
    pub fn len(&self) -> usize {
        match self {
            ArrayData::U8(v) => v.len(),
            ArrayData::U16(v) => v.len(),
            ArrayData::I32(v) => v.len(),
            ArrayData::I64(v) => v.len(),
            ArrayData::F32(v) => v.len(),
            ArrayData::F64(v) => v.len(),
            ArrayData::Bool(v) => v.len(),
            ArrayData::Unicode(v) => v.len(),
            ArrayData::Records(v) => v.len(),
        }
    }

    /// True when there are no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// An n-dimensional array with its dtype, shape and C-order data.
#[derive(Debug, Clone, PartialEq)]
pub struct NpyArray {
    /// Element type.
    pub dtype: Dtype,
    /// Shape; `[]` for a 0-d (scalar) array.
    pub shape: Vec<usize>,
    /// Elements, `product(shape)` of them.
    pub data: ArrayData,
}

impl NpyArray {
    /// Build an array, checking that data, dtype and shape agree.
    pub fn new(dtype: Dtype, shape: Vec<usize>, data: ArrayData) -> Result<NpyArray> {
        let arr = NpyArray { dtype, shape, data };
        arr.validate()?;
        Ok(arr)
    }

    /// A 0-d array holding one element.
    pub fn scalar(dtype: Dtype, data: ArrayData) -> Result<NpyArray> {
        NpyArray::new(dtype, Vec::new(), data)
    }

    /// Number of elements held (equals `product(shape)` for a valid array).
    pub fn len(&self) -> usize {
        self.data.len()
    }

    /// True when the array has no elements.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Elements as `u16` if the dtype is `<u2`.
    pub fn as_u16(&self) -> Option<&[u16]> {
        match &self.data {
            ArrayData::U16(v) => Some(v),
            _ => None,
        }
    }

    /// Elements as `i64` if the dtype is `<i8`.
    pub fn as_i64(&self) -> Option<&[i64]> {
        match &self.data {
            ArrayData::I64(v) => Some(v),
            _ => None,
        }
    }

    /// Elements as `f64` if the dtype is `<f8`.
    pub fn as_f64(&self) -> Option<&[f64]> {
        match &self.data {
            ArrayData::F64(v) => Some(v),
            _ => None,
        }
    }

    /// Elements as strings if the dtype is `<U{n}`.
    pub fn as_strings(&self) -> Option<&[String]> {
        match &self.data {
            ArrayData::Unicode(v) => Some(v),
            _ => None,
        }
    }

    /// Records (each a Vec of field arrays) if the dtype is structured.
    pub fn as_records(&self) -> Option<&[Vec<NpyArray>]> {
        match &self.data {
            ArrayData::Records(v) => Some(v),
            _ => None,
        }
    }

    /// Check that data, dtype and shape agree (what the writer relies on).
    pub fn validate(&self) -> Result<()> {
        let bad = |msg: String| Err(NpyError::InvalidArray(msg));
        let count = match checked_product(&self.shape) {
            Some(c) => c,
            None => return bad(format!("shape {:?} overflows", self.shape)),
        };
        if self.data.len() != count {
            return bad(format!(
                "shape {:?} needs {count} elements, data has {}",
                self.shape,
                self.data.len()
            ));
        }
        if self.dtype.itemsize().is_none_or(|n| n == 0) {
            return bad(format!("dtype {} has no usable item size", self.dtype));
        }
        match (&self.dtype, &self.data) {
            (Dtype::U8, ArrayData::U8(_))
            | (Dtype::U16, ArrayData::U16(_))
            | (Dtype::I32, ArrayData::I32(_))
            | (Dtype::I64, ArrayData::I64(_))
            | (Dtype::F32, ArrayData::F32(_))
            | (Dtype::F64, ArrayData::F64(_))
            | (Dtype::Bool, ArrayData::Bool(_)) => Ok(()),
            (Dtype::Unicode(width), ArrayData::Unicode(strings)) => {
                for s in strings {
                    let n = s.chars().count();
                    if n > *width {
                        return bad(format!("string {s:?} has {n} chars, dtype <U{width}"));
                    }
                    // numpy strips trailing NULs on read, so they could not round-trip.
                    if s.ends_with('\0') {
                        return bad(format!("string {s:?} ends with NUL"));
                    }
                }
                Ok(())
            }
            (Dtype::Record(fields), ArrayData::Records(records)) => {
                for (i, rec) in records.iter().enumerate() {
                    if rec.len() != fields.len() {
                        return bad(format!(
                            "record {i} has {} fields, dtype has {}",
                            rec.len(),
                            fields.len()
                        ));
                    }
                    for (field, arr) in fields.iter().zip(rec) {
                        if arr.dtype != field.dtype || arr.shape != field.subshape {
                            return bad(format!(
                                "record {i} field '{}' is {} {:?}, dtype says {} {:?}",
                                field.name, arr.dtype, arr.shape, field.dtype, field.subshape
                            ));
                        }
                        arr.validate().map_err(in_field(&field.name))?;
                    }
                }
                Ok(())
            }
            (dtype, _) => bad(format!("data variant does not match dtype {dtype}")),
        }
    }
}

fn le_chunks<const N: usize>(bytes: &[u8]) -> impl Iterator<Item = [u8; N]> + '_ {
    bytes.chunks_exact(N).map(|c| {
        let mut a = [0u8; N];
        a.copy_from_slice(c);
        a
    })
}

// Precondition: bytes.len() == count * dtype.itemsize() (checked by the caller).
fn decode(dtype: &Dtype, count: usize, bytes: &[u8]) -> Result<ArrayData> {
    Ok(match dtype {
        Dtype::U8 => ArrayData::U8(bytes.to_vec()),
        Dtype::Bool => ArrayData::Bool(
            bytes
                .iter()
                .map(|&b| match b {
                    0 => Ok(false),
                    1 => Ok(true),
                    other => Err(NpyError::InvalidBool(other)),
                })
                .collect::<Result<_>>()?,
        ),
        Dtype::U16 => ArrayData::U16(le_chunks(bytes).map(u16::from_le_bytes).collect()),
        Dtype::I32 => ArrayData::I32(le_chunks(bytes).map(i32::from_le_bytes).collect()),
        Dtype::I64 => ArrayData::I64(le_chunks(bytes).map(i64::from_le_bytes).collect()),
        Dtype::F32 => ArrayData::F32(le_chunks(bytes).map(f32::from_le_bytes).collect()),
        Dtype::F64 => ArrayData::F64(le_chunks(bytes).map(f64::from_le_bytes).collect()),
        Dtype::Unicode(width) => {
            let mut out = Vec::with_capacity(count);
            for chunk in bytes.chunks_exact(width * 4) {
                let units: Vec<u32> = le_chunks(chunk).map(u32::from_le_bytes).collect();
                let used = units.iter().rposition(|&u| u != 0).map_or(0, |p| p + 1);
                let s = units[..used]
                    .iter()
                    .map(|&u| char::from_u32(u).ok_or(NpyError::InvalidUnicode(u)))
                    .collect::<Result<String>>()?;
                out.push(s);
            }
            ArrayData::Unicode(out)
        }
        Dtype::Record(fields) => {
            let itemsize = dtype
                .itemsize()
                .ok_or_else(|| NpyError::BadRecordDtype("item size overflows".into()))?;
            let mut records = Vec::with_capacity(count);
            for chunk in bytes.chunks_exact(itemsize) {
                let mut offset = 0usize;
                let mut rec = Vec::with_capacity(fields.len());
                for field in fields {
                    let (n, size) = match (field.count(), field.itemsize()) {
                        (Some(n), Some(size)) => (n, size),
                        _ => return Err(NpyError::BadRecordDtype("item size overflows".into())),
                    };
                    let part = chunk.get(offset..offset + size).ok_or_else(|| {
                        NpyError::BadRecordDtype("field extends past record".into())
                    })?;
                    offset += size;
                    let data = decode(&field.dtype, n, part).map_err(in_field(&field.name))?;
                    rec.push(NpyArray {
                        dtype: field.dtype.clone(),
                        shape: field.subshape.clone(),
                        data,
                    });
                }
                records.push(rec);
            }
            ArrayData::Records(records)
        }
    })
}

// Precondition: the array is valid for its dtype (see NpyArray::validate).
fn encode(dtype: &Dtype, data: &ArrayData, out: &mut Vec<u8>) -> Result<()> {
    match (dtype, data) {
        (Dtype::U8, ArrayData::U8(v)) => out.extend_from_slice(v),
        (Dtype::Bool, ArrayData::Bool(v)) => out.extend(v.iter().map(|&b| b as u8)),
        (Dtype::U16, ArrayData::U16(v)) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
        (Dtype::I32, ArrayData::I32(v)) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
        (Dtype::I64, ArrayData::I64(v)) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
        (Dtype::F32, ArrayData::F32(v)) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
        (Dtype::F64, ArrayData::F64(v)) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
        (Dtype::Unicode(width), ArrayData::Unicode(v)) => {
            for s in v {
                let mut n = 0;
                for c in s.chars() {
                    out.extend((c as u32).to_le_bytes());
                    n += 1;
                }
                let pad = width.checked_sub(n).ok_or_else(|| {
                    NpyError::InvalidArray(format!("string {s:?} longer than <U{width}"))
                })?;
                out.resize(out.len() + pad * 4, 0);
            }
        }
        (Dtype::Record(fields), ArrayData::Records(records)) => {
            for rec in records {
                for (field, arr) in fields.iter().zip(rec) {
                    encode(&field.dtype, &arr.data, out).map_err(in_field(&field.name))?;
                }
            }
        }
        (dtype, _) => {
            return Err(NpyError::InvalidArray(format!(
                "data variant does not match dtype {dtype}"
            )))
        }
    }
    Ok(())
}

/// Decode a complete `.npy` byte string.
pub fn read_npy(bytes: &[u8]) -> Result<NpyArray> {
    let (header, offset) = read_npy_header(bytes)?;
    if header.fortran_order {
        return Err(NpyError::FortranOrder);
    }
    let NpyHeader { dtype, shape, .. } = header;
    let itemsize = dtype
        .itemsize()
        .ok_or_else(|| NpyError::BadRecordDtype("item size overflows".into()))?;
    let overflow = || NpyError::SizeOverflow {
        shape: shape.clone(),
        itemsize,
    };
    let count = checked_product(&shape).ok_or_else(overflow)?;
    let expected = count.checked_mul(itemsize).ok_or_else(overflow)?;
    let data = bytes.get(offset..).unwrap_or(&[]);
    if data.len() != expected {
        return Err(NpyError::DataLength {
            shape,
            itemsize,
            expected,
            found: data.len(),
        });
    }
    // Every field of a parsed dtype has at least one byte, so this only trips for dtypes
    // nested so deeply that decoding would allocate far more than the input.
    let arrays = dtype
        .arrays_per_item()
        .and_then(|a| a.checked_mul(count))
        .ok_or_else(overflow)?;
    if arrays > data.len().saturating_mul(MAX_NESTING) {
        return Err(NpyError::BadRecordDtype(format!(
            "{arrays} field arrays from {} data bytes",
            data.len()
        )));
    }
    let decoded = decode(&dtype, count, data)?;
    Ok(NpyArray {
        dtype,
        shape,
        data: decoded,
    })
}

/// Encode an array as `.npy` bytes, header exactly as numpy writes it.
pub fn write_npy(arr: &NpyArray) -> Result<Vec<u8>> {
    arr.validate()?;
    let mut out = header_bytes(&arr.dtype, &arr.shape);
    encode(&arr.dtype, &arr.data, &mut out)?;
    Ok(out)
}

// ---------------------------------------------------------------------------------------
// npz

/// How `.npz` members are stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NpzCompression {
    /// Uncompressed, like `np.savez`.
    Stored,
    /// Deflate, like `np.savez_compressed`.
    Deflated,
}

/// Raw member bytes of a zip archive in archive order, names as stored.
pub fn read_npz_raw(bytes: &[u8]) -> Result<Vec<(String, Vec<u8>)>> {
    read_npz_raw_within(bytes, &|_| MAX_MEMBER_BYTES)
}

/// [`read_npz_raw`] with a size limit per member name, checked before anything of the member
/// is decompressed (and again on its actual size).
pub fn read_npz_raw_within(
    bytes: &[u8],
    limit: &dyn Fn(&str) -> u64,
) -> Result<Vec<(String, Vec<u8>)>> {
    let mut archive = zip::ZipArchive::new(Cursor::new(bytes))?;
    let mut out = Vec::new();
    for index in 0..archive.len() {
        let mut file = archive.by_index(index)?;
        let name = file.name().to_string();
        let declared = file.size();
        let limit = limit(&name).min(MAX_MEMBER_BYTES);
        if declared > limit {
            return Err(in_member(&name)(NpyError::MemberTooLarge {
                found: declared,
                limit,
            }));
        }
        // Capacity follows the input size, not the (untrusted) declared size.
        let mut buf = Vec::with_capacity((declared as usize).min(bytes.len().saturating_mul(4)));
        (&mut file)
            .take(declared + 1)
            .read_to_end(&mut buf)
            .map_err(|e| in_member(&name)(NpyError::Io(e)))?;
        if buf.len() as u64 != declared {
            return Err(in_member(&name)(NpyError::MemberSize {
                found: buf.len() as u64,
                msg: "differs from the size in the zip directory",
            }));
        }
        if out.iter().any(|(n, _): &(String, Vec<u8>)| *n == name) {
            return Err(NpyError::DuplicateMember(name));
        }
        out.push((name, buf));
    }
    Ok(out)
}

/// Decode an `.npz` archive into `(key, array)` pairs in archive order (`.npy` suffix removed).
pub fn read_npz(bytes: &[u8]) -> Result<Vec<(String, NpyArray)>> {
    let raw = read_npz_raw(bytes)?;
    let mut out: Vec<(String, NpyArray)> = Vec::with_capacity(raw.len());
    for (name, data) in raw {
        let arr = read_npy(&data).map_err(in_member(&name))?;
        let key = name.strip_suffix(".npy").unwrap_or(&name).to_string();
        if out.iter().any(|(k, _)| *k == key) {
            return Err(NpyError::DuplicateMember(name));
        }
        out.push((key, arr));
    }
    Ok(out)
}

/// Build a zip archive from raw member bytes (names used as given).
pub fn write_npz_raw(
    members: &[(String, Vec<u8>)],
    compression: NpzCompression,
) -> Result<Vec<u8>> {
    let method = match compression {
        NpzCompression::Stored => zip::CompressionMethod::Stored,
        NpzCompression::Deflated => zip::CompressionMethod::Deflated,
    };
    // Fixed timestamp and 0o600 like Python's zipfile.writestr, so output is reproducible.
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(method)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o600)
        .large_file(
            members
                .iter()
                .any(|(_, d)| d.len() as u64 >= u32::MAX as u64),
        );
    let mut writer = zip::ZipWriter::new(Cursor::new(Vec::new()));
    for (name, data) in members {
        writer
            .start_file(name.as_str(), options)
            .map_err(|e| in_member(name)(NpyError::Zip(e)))?;
        writer
            .write_all(data)
            .map_err(|e| in_member(name)(NpyError::Io(e)))?;
    }
    Ok(writer.finish()?.into_inner())
}

/// Encode `(key, array)` pairs as an `.npz` archive (members named `key.npy`).
pub fn write_npz(members: &[(String, NpyArray)], compression: NpzCompression) -> Result<Vec<u8>> {
    let mut raw = Vec::with_capacity(members.len());
    for (key, arr) in members {
        let name = format!("{key}.npy");
        if raw.iter().any(|(n, _): &(String, Vec<u8>)| *n == name) {
            return Err(NpyError::DuplicateMember(name));
        }
        let bytes = write_npy(arr).map_err(in_member(&name))?;
        raw.push((name, bytes));
    }
    write_npz_raw(&raw, compression)
}

/// Read an `.npz` file from disk.
pub fn read_npz_file(path: &Path) -> Result<Vec<(String, NpyArray)>> {
    let bytes = std::fs::read(path).map_err(|source| NpyError::File {
        path: path.to_path_buf(),
        source,
    })?;
    read_npz(&bytes)
}

/// Write an `.npz` file to disk.
pub fn write_npz_file(
    path: &Path,
    members: &[(String, NpyArray)],
    compression: NpzCompression,
) -> Result<()> {
    let bytes = write_npz(members, compression)?;
    std::fs::write(path, bytes).map_err(|source| NpyError::File {
        path: path.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn header(text: &str) -> Result<(Dtype, bool, Vec<usize>)> {
        parse_header_dict(text)
    }

    // Wraps a dict text in a v1.0 preamble the way numpy pads it.
    fn npy_v1(text: &str, data: &[u8]) -> Vec<u8> {
        let mut out = MAGIC.to_vec();
        out.extend([1, 0]);
        out.extend((text.len() as u16).to_le_bytes());
        out.extend(text.as_bytes());
        out.extend(data);
        out
    }

    #[test]
    fn header_simple_forms() {
        let (dt, f, shape) =
            header("{'descr': '<u2', 'fortran_order': False, 'shape': (26, 26), }").unwrap();
        assert_eq!((dt, f, shape), (Dtype::U16, false, vec![26, 26]));
        let (dt, _, shape) = header(r#"{"descr":"<f8","fortran_order":False,"shape":()}"#).unwrap();
        assert_eq!((dt, shape), (Dtype::F64, vec![]));
        let (dt, _, shape) =
            header("{ 'descr' : '|u1' ,\n 'fortran_order' : False , 'shape' : ( 2 , ) , }   \n")
                .unwrap();
        assert_eq!((dt, shape), (Dtype::U8, vec![2]));
        // Python 2 longs and u'' strings.
        let (dt, _, shape) =
            header("{u'descr': u'<U6', 'fortran_order': False, 'shape': (10L, 3L)}").unwrap();
        assert_eq!((dt, shape), (Dtype::Unicode(6), vec![10, 3]));
        let (_, f, _) = header("{'descr': '<i4', 'fortran_order': True, 'shape': (1,)}").unwrap();
        assert!(f);
        for (text, dt) in [
            ("'<i8'", Dtype::I64),
            ("'<i4'", Dtype::I32),
            ("'<f4'", Dtype::F32),
            ("'|b1'", Dtype::Bool),
            ("'<u1'", Dtype::U8),
            ("'<U22'", Dtype::Unicode(22)),
        ] {
            assert_eq!(Dtype::parse_descr(text).unwrap(), dt, "{text}");
        }
    }

    #[test]
    fn header_structured_descr() {
        let text = "[('spawn_prob', '<f8'), ('agent_locs', '<i8', (1, 2)), \
                    ('agent_names', '<U6', (1,)), ('board', '<u2', (26, 26)), \
                    ('class', '<U35'), ('points_table', '<i8', (1, 8, 9)), ('m', '<i8', 3)]";
        let Dtype::Record(fields) = Dtype::parse_descr(text).unwrap() else {
            panic!("not a record")
        };
        let summary: Vec<(&str, &Dtype, &[usize])> = fields
            .iter()
            .map(|f| (f.name.as_str(), &f.dtype, f.subshape.as_slice()))
            .collect();
        assert_eq!(
            summary,
            vec![
                ("spawn_prob", &Dtype::F64, &[][..]),
                ("agent_locs", &Dtype::I64, &[1, 2][..]),
                ("agent_names", &Dtype::Unicode(6), &[1][..]),
                ("board", &Dtype::U16, &[26, 26][..]),
                ("class", &Dtype::Unicode(35), &[][..]),
                ("points_table", &Dtype::I64, &[1, 8, 9][..]),
                ("m", &Dtype::I64, &[3][..]),
            ]
        );
        let nested = "[('a', [('x', '<i4'), ('y', '<U3', (2,))], (2, 3)), ('b', '|b1', ())]";
        let dt = Dtype::parse_descr(nested).unwrap();
        let inner = Dtype::Record(vec![
            Field {
                name: "x".into(),
                dtype: Dtype::I32,
                subshape: vec![],
            },
            Field {
                name: "y".into(),
                dtype: Dtype::Unicode(3),
                subshape: vec![2],
            },
        ]);
        assert_eq!(
            dt,
            Dtype::Record(vec![
                Field {
                    name: "a".into(),
                    dtype: inner,
                    subshape: vec![2, 3]
                },
                Field {
                    name: "b".into(),
                    dtype: Dtype::Bool,
                    subshape: vec![]
                },
            ])
        );
        assert_eq!(dt.itemsize(), Some(6 * (4 + 24) + 1));
        // descr() is numpy's canonical form, so it parses back to the same dtype.
        assert_eq!(
            dt.descr(),
            "[('a', [('x', '<i4'), ('y', '<U3', (2,))], (2, 3)), ('b', '|b1')]"
        );
        assert_eq!(Dtype::parse_descr(&dt.descr()).unwrap(), dt);
        // Escapes and quote styles in field names.
        let dt = Dtype::parse_descr(r#"[("it's", '<u2'), ('a\\b\x41\u00e9', '<u2')]"#).unwrap();
        let Dtype::Record(fields) = &dt else {
            panic!("not a record")
        };
        assert_eq!(fields[0].name, "it's");
        assert_eq!(fields[1].name, "a\\bAé");
        assert_eq!(dt.descr(), r#"[("it's", '<u2'), ('a\\bAé', '<u2')]"#);
    }

    #[test]
    fn header_errors() {
        let dict = |descr: &str, shape: &str| {
            format!("{{'descr': {descr}, 'fortran_order': False, 'shape': {shape}, }}")
        };
        let cases: Vec<(String, &str)> = vec![
            (
                "{'descr': '<u2', 'fortran_order': False, 'shape': (2,)".into(),
                "syntax",
            ),
            (
                "{'descr': '<u2', 'fortran_order': False, 'shape': (2,), }}".into(),
                "syntax",
            ),
            (
                "{'descr': '<u2' 'fortran_order': False, 'shape': (2,)}".into(),
                "syntax",
            ),
            (
                "{'descr': '<u2, 'fortran_order': False, 'shape': (2,)}".into(),
                "syntax",
            ),
            (
                "{'descr': '<u2', 'fortran_order': false, 'shape': (2,)}".into(),
                "syntax",
            ),
            (
                "{'descr': '<u2', 'fortran_order': False, 'shape': (2,,)}".into(),
                "syntax",
            ),
            ("{1: '<u2'}".into(), "syntax"),
            (dict("'<u2'", "(99999999999999999999,)"), "syntax"),
            (format!("{}{}", "[".repeat(100), "]".repeat(100)), "syntax"),
            ("['a']".into(), "notdict"),
            ("{'descr': '<u2', 'fortran_order': False}".into(), "missing"),
            ("{'fortran_order': False, 'shape': ()}".into(), "missing"),
            (
                "{'descr': '<u2', 'fortran_order': False, 'shape': (), 'x': 1}".into(),
                "unexpected",
            ),
            (
                "{'descr': '<u2', 'descr': '<u2', 'fortran_order': False, 'shape': ()}".into(),
                "duplicate",
            ),
            (
                "{'descr': '<u2', 'fortran_order': 0, 'shape': ()}".into(),
                "value",
            ),
            (dict("'<u2'", "(-1,)"), "value"),
            (dict("'<u2'", "(2)"), "value"),
            (dict("'<u2'", "[2]"), "value"),
            (dict("'<u2'", "('a',)"), "value"),
            (dict("3", "()"), "value"),
            (dict("'>u2'", "()"), "bigendian"),
            (dict("'>U3'", "()"), "bigendian"),
            (dict("'<c16'", "()"), "dtype"),
            (dict("'|u2'", "()"), "dtype"),
            (dict("'<U0'", "()"), "dtype"),
            (dict("'<U'", "()"), "dtype"),
            (dict("'O'", "()"), "dtype"),
            (dict("''", "()"), "dtype"),
            (dict("'|V4'", "()"), "dtype"),
            (dict("[]", "()"), "record"),
            (dict("[('a', '<u2'), ('a', '<u2')]", "()"), "record"),
            (dict("[('a', '<u2', (0,))]", "()"), "record"),
            (dict("[('', '<u2')]", "()"), "record"),
            (dict("[(('t', 'a'), '<u2')]", "()"), "record"),
            (dict("[('a',)]", "()"), "record"),
            (dict("[('a', '<u2', (2,), 1)]", "()"), "record"),
            (dict("[('a', '<u2', (1 << 62, 1 << 62))]", "()"), "syntax"),
            (
                dict(
                    "[('a', '<u2', (4611686018427387904, 4611686018427387904))]",
                    "()",
                ),
                "record",
            ),
        ];
        for (text, kind) in cases {
            let err = header(&text).expect_err(&text);
            let ok = match kind {
                "syntax" => matches!(err, NpyError::HeaderSyntax { .. }),
                "notdict" => matches!(err, NpyError::HeaderNotDict),
                "missing" => matches!(err, NpyError::MissingHeaderKey(_)),
                "unexpected" => matches!(err, NpyError::UnexpectedHeaderKey(_)),
                "duplicate" => matches!(err, NpyError::DuplicateHeaderKey(_)),
                "value" => matches!(err, NpyError::HeaderValue { .. }),
                "bigendian" => matches!(err, NpyError::BigEndian(_)),
                "dtype" => matches!(err, NpyError::UnsupportedDtype(_)),
                "record" => matches!(&err, NpyError::BadRecordDtype(_) | NpyError::InField { .. }),
                _ => false,
            };
            assert!(ok, "{text}: expected {kind}, got {err:?}");
            // Messages are meant for people; make sure they render.
            assert!(!err.to_string().is_empty());
        }
    }

    #[test]
    fn fortran_order_is_rejected() {
        let bytes = npy_v1(
            "{'descr': '<u2', 'fortran_order': True, 'shape': (2,)}",
            &[0; 4],
        );
        assert!(matches!(read_npy(&bytes), Err(NpyError::FortranOrder)));
    }

    // Header bytes as found in the shipped SafeLife files (numpy pads to 64 bytes, no growth
    // padding): total header length 128 for scalars/short shapes, 320 for the archives.
    #[test]
    fn header_bytes_match_numpy() {
        let expect = |text: &str, total: usize| {
            let mut v = MAGIC.to_vec();
            v.extend([1, 0]);
            v.extend(((total - 10) as u16).to_le_bytes());
            v.extend(text.as_bytes());
            v.resize(total - 1, b' ');
            v.push(b'\n');
            v
        };
        let scalar = "{'descr': '<f8', 'fortran_order': False, 'shape': (), }";
        assert_eq!(header_bytes(&Dtype::F64, &[]), expect(scalar, 128));
        let loc = "{'descr': '<i8', 'fortran_order': False, 'shape': (2,), }";
        assert_eq!(header_bytes(&Dtype::I64, &[2]), expect(loc, 128));
        let board = "{'descr': '<u2', 'fortran_order': False, 'shape': (25, 25), }";
        assert_eq!(header_bytes(&Dtype::U16, &[25, 25]), expect(board, 128));
        let class = "{'descr': '<U34', 'fortran_order': False, 'shape': (), }";
        assert_eq!(header_bytes(&Dtype::Unicode(34), &[]), expect(class, 128));
        let descr = "[('spawn_prob', '<f8'), ('agent_locs', '<i8', (1, 2)), \
                     ('agent_names', '<U6', (1,)), ('board', '<u2', (26, 26)), \
                     ('class', '<U35'), ('goals', '<u2', (26, 26)), \
                     ('points_table', '<i8', (1, 8, 9)), ('min_performance', '<i8'), \
                     ('name', '<U20')]";
        let dt = Dtype::parse_descr(descr).unwrap();
        let text = format!("{{'descr': {descr}, 'fortran_order': False, 'shape': (10000,), }}");
        assert_eq!(header_bytes(&dt, &[10000]), expect(&text, 320));
        // A header whose unpadded size is already 64-aligned still gets 64 spaces, like numpy.
        for n in 1..200 {
            let h = header_bytes(&Dtype::U16, &[n]);
            assert_eq!(h.len() % 64, 0);
            assert_eq!(h.last(), Some(&b'\n'));
            let (hdr, off) = read_npy_header(&h).unwrap();
            assert_eq!((hdr.shape, off), (vec![n], h.len()));
        }
    }

    #[test]
    fn versions_2_and_3() {
        // Hand-built v2 and v3 preambles.
        for major in [2u8, 3] {
            let text = "{'descr': '<u2', 'fortran_order': False, 'shape': (1,), }\n";
            let mut bytes = MAGIC.to_vec();
            bytes.extend([major, 0]);
            bytes.extend((text.len() as u32).to_le_bytes());
            bytes.extend(text.as_bytes());
            bytes.extend([7, 0]);
            let arr = read_npy(&bytes).unwrap();
            assert_eq!(arr.data, ArrayData::U16(vec![7]));
        }
        // Non-latin-1 field name: numpy switches to 3.0 (UTF-8).
        let dt = Dtype::Record(vec![Field {
            name: "Ωmega".into(),
            dtype: Dtype::U8,
            subshape: vec![],
        }]);
        let rec = vec![NpyArray::scalar(Dtype::U8, ArrayData::U8(vec![5])).unwrap()];
        let arr = NpyArray::new(dt.clone(), vec![1], ArrayData::Records(vec![rec])).unwrap();
        let bytes = write_npy(&arr).unwrap();
        assert_eq!(&bytes[6..8], &[3, 0]);
        assert_eq!(read_npy(&bytes).unwrap(), arr);
        // A latin-1 but non-ASCII name stays at 1.0, encoded as latin-1.
        let dt = Dtype::Record(vec![Field {
            name: "é".into(),
            dtype: Dtype::U8,
            subshape: vec![],
        }]);
        let arr = NpyArray::new(dt, vec![0], ArrayData::Records(vec![])).unwrap();
        let bytes = write_npy(&arr).unwrap();
        assert_eq!(&bytes[6..8], &[1, 0]);
        assert_eq!(read_npy(&bytes).unwrap(), arr);
        // A header over 64 KiB needs 2.0.
        let fields: Vec<Field> = (0..4000)
            .map(|i| Field {
                name: format!("field_{i:05}"),
                dtype: Dtype::U8,
                subshape: vec![],
            })
            .collect();
        let dt = Dtype::Record(fields);
        let arr = NpyArray::new(dt, vec![0], ArrayData::Records(vec![])).unwrap();
        let bytes = write_npy(&arr).unwrap();
        assert_eq!(&bytes[6..8], &[2, 0]);
        assert_eq!(bytes.len() % 64, 0);
        assert_eq!(read_npy(&bytes).unwrap(), arr);
    }

    #[test]
    fn preamble_errors() {
        let good =
            write_npy(&NpyArray::new(Dtype::U16, vec![2], ArrayData::U16(vec![1, 2])).unwrap())
                .unwrap();
        for cut in 0..good.len() {
            let err = read_npy(&good[..cut]).expect_err("truncated input must fail");
            assert!(
                matches!(
                    err,
                    NpyError::Truncated { .. } | NpyError::DataLength { .. }
                ),
                "cut {cut}: {err:?}"
            );
        }
        let mut bad = good.clone();
        bad[1] = b'X';
        assert!(matches!(read_npy(&bad), Err(NpyError::BadMagic(_))));
        assert!(matches!(read_npy(b"PK\x03"), Err(NpyError::BadMagic(_))));
        for (major, minor) in [(1, 1), (4, 0), (0, 0)] {
            let mut bad = good.clone();
            bad[6] = major;
            bad[7] = minor;
            assert!(matches!(
                read_npy(&bad),
                Err(NpyError::UnsupportedVersion { .. })
            ));
        }
        // Every single-byte flip inside the header is caught.
        let header_len = header_bytes(&Dtype::U16, &[2]).len();
        for i in 0..header_len {
            let mut bad = good.clone();
            bad[i] ^= 0xff;
            assert!(read_npy(&bad).is_err(), "flip at {i} accepted");
        }
        let mut v3 = good.clone();
        v3[6] = 3;
        v3[8..12].copy_from_slice(&[0xff, 0xfe, 0, 0]);
        assert!(read_npy(&v3).is_err());
        let invalid_utf8 = {
            let text = b"{'descr': '<u2', 'fortran_order': False, 'shape': (), '\xff': 1}\n";
            let mut b = MAGIC.to_vec();
            b.extend([3, 0]);
            b.extend((text.len() as u32).to_le_bytes());
            b.extend(text);
            b
        };
        assert!(matches!(
            read_npy(&invalid_utf8),
            Err(NpyError::HeaderEncoding)
        ));
    }

    #[test]
    fn data_length_checks() {
        let text = "{'descr': '<u2', 'fortran_order': False, 'shape': (3,), }";
        assert!(read_npy(&npy_v1(text, &[1, 0, 2, 0, 3, 0])).is_ok());
        assert!(matches!(
            read_npy(&npy_v1(text, &[1, 0, 2, 0, 3])),
            Err(NpyError::DataLength {
                expected: 6,
                found: 5,
                ..
            })
        ));
        assert!(matches!(
            read_npy(&npy_v1(text, &[1, 0, 2, 0, 3, 0, 0])),
            Err(NpyError::DataLength { found: 7, .. })
        ));
        // A huge but representable shape is rejected by comparing with the bytes present.
        let huge = "{'descr': '<u2', 'fortran_order': False, 'shape': (1099511627776, 4096), }";
        assert!(matches!(
            read_npy(&npy_v1(huge, &[0; 8])),
            Err(NpyError::DataLength { .. })
        ));
        let overflow =
            "{'descr': '<i8', 'fortran_order': False, 'shape': (4294967296, 4294967296), }";
        assert!(matches!(
            read_npy(&npy_v1(overflow, &[])),
            Err(NpyError::SizeOverflow { .. })
        ));
        let zero = "{'descr': '<u2', 'fortran_order': False, 'shape': (0, 1099511627776), }";
        let arr = read_npy(&npy_v1(zero, &[])).unwrap();
        assert!(arr.is_empty());
    }

    #[test]
    fn unicode_and_bool_decoding() {
        let units = |s: &[u32]| s.iter().flat_map(|u| u.to_le_bytes()).collect::<Vec<u8>>();
        let text = "{'descr': '<U4', 'fortran_order': False, 'shape': (2,), }";
        let data = units(&[
            b'a' as u32,
            b'b' as u32,
            0,
            0,
            b'a' as u32,
            0,
            b'b' as u32,
            0,
        ]);
        let arr = read_npy(&npy_v1(text, &data)).unwrap();
        assert_eq!(
            arr.as_strings().unwrap(),
            ["ab".to_string(), "a\0b".to_string()]
        );
        // Re-encoding restores the exact bytes.
        let written = write_npy(&arr).unwrap();
        assert_eq!(
            &written[header_bytes(&arr.dtype, &arr.shape).len()..],
            &data[..]
        );
        for bad in [0xd800u32, 0x110000, 0xffff_ffff] {
            let data = units(&[bad, 0, 0, 0, 0, 0, 0, 0]);
            assert!(matches!(
                read_npy(&npy_v1(text, &data)),
                Err(NpyError::InvalidUnicode(u)) if u == bad
            ));
        }
        let text = "{'descr': '|b1', 'fortran_order': False, 'shape': (3,), }";
        let arr = read_npy(&npy_v1(text, &[0, 1, 0])).unwrap();
        assert_eq!(arr.data, ArrayData::Bool(vec![false, true, false]));
        assert!(matches!(
            read_npy(&npy_v1(text, &[0, 2, 0])),
            Err(NpyError::InvalidBool(2))
        ));
        // Errors inside a record name the field.
        let text =
            "{'descr': [('n', '<i8'), ('name', '<U1')], 'fortran_order': False, 'shape': (), }";
        let mut data = vec![0u8; 8];
        data.extend(0xd800u32.to_le_bytes());
        let err = read_npy(&npy_v1(text, &data)).unwrap_err();
        assert!(
            matches!(&err, NpyError::InField { field, .. } if field == "name"),
            "{err:?}"
        );
        assert!(err.to_string().contains("'name'"));
    }

    #[test]
    fn invalid_arrays_are_not_written() {
        let bad = [
            NpyArray {
                dtype: Dtype::U16,
                shape: vec![3],
                data: ArrayData::U16(vec![1, 2]),
            },
            NpyArray {
                dtype: Dtype::U16,
                shape: vec![1],
                data: ArrayData::I64(vec![1]),
            },
            NpyArray {
                dtype: Dtype::Unicode(2),
                shape: vec![1],
                data: ArrayData::Unicode(vec!["abc".into()]),
            },
            NpyArray {
                dtype: Dtype::Unicode(2),
                shape: vec![1],
                data: ArrayData::Unicode(vec!["a\0".into()]),
            },
            NpyArray {
                dtype: Dtype::Unicode(0),
                shape: vec![0],
                data: ArrayData::Unicode(vec![]),
            },
            NpyArray {
                dtype: Dtype::Record(vec![Field {
                    name: "a".into(),
                    dtype: Dtype::U8,
                    subshape: vec![2],
                }]),
                shape: vec![1],
                data: ArrayData::Records(vec![vec![NpyArray {
                    dtype: Dtype::U8,
                    shape: vec![3],
                    data: ArrayData::U8(vec![1, 2, 3]),
                }]]),
            },
        ];
        for arr in bad {
            assert!(
                matches!(write_npy(&arr), Err(NpyError::InvalidArray(_))),
                "{arr:?}"
            );
        }
    }

    fn sample_arrays() -> Vec<(String, NpyArray)> {
        let rec_dtype = Dtype::parse_descr(
            "[('f', '<f8'), ('loc', '<i8', (2,)), ('b', '<u2', (2, 3)), ('s', '<U5'), \
             ('q', [('x', '|u1'), ('y', '<f4', (2,))], (2,)), ('t', '|b1')]",
        )
        .unwrap();
        let Dtype::Record(fields) = &rec_dtype else {
            unreachable!()
        };
        let Dtype::Record(inner) = &fields[4].dtype else {
            unreachable!()
        };
        let inner_dt = fields[4].dtype.clone();
        let make_inner = |x: u8| {
            vec![
                NpyArray::scalar(Dtype::U8, ArrayData::U8(vec![x])).unwrap(),
                NpyArray::new(
                    Dtype::F32,
                    inner[1].subshape.clone(),
                    ArrayData::F32(vec![0.5, -1.0]),
                )
                .unwrap(),
            ]
        };
        let record = |i: i64| {
            vec![
                NpyArray::scalar(Dtype::F64, ArrayData::F64(vec![i as f64 / 3.0])).unwrap(),
                NpyArray::new(Dtype::I64, vec![2], ArrayData::I64(vec![i, -i])).unwrap(),
                NpyArray::new(Dtype::U16, vec![2, 3], ArrayData::U16((0..6).collect())).unwrap(),
                NpyArray::scalar(Dtype::Unicode(5), ArrayData::Unicode(vec![format!("é{i}")]))
                    .unwrap(),
                NpyArray::new(
                    inner_dt.clone(),
                    vec![2],
                    ArrayData::Records(vec![make_inner(1), make_inner(2)]),
                )
                .unwrap(),
                NpyArray::scalar(Dtype::Bool, ArrayData::Bool(vec![i % 2 == 0])).unwrap(),
            ]
        };
        let records = ArrayData::Records((0..3).map(record).collect());
        vec![
            (
                "u8".into(),
                NpyArray::new(Dtype::U8, vec![3], ArrayData::U8(vec![0, 7, 255])).unwrap(),
            ),
            (
                "u16".into(),
                NpyArray::new(
                    Dtype::U16,
                    vec![2, 2],
                    ArrayData::U16(vec![0, 1, 0x8014, 65535]),
                )
                .unwrap(),
            ),
            (
                "i32".into(),
                NpyArray::new(Dtype::I32, vec![2], ArrayData::I32(vec![i32::MIN, -1])).unwrap(),
            ),
            (
                "i64".into(),
                NpyArray::scalar(Dtype::I64, ArrayData::I64(vec![-1])).unwrap(),
            ),
            (
                "f32".into(),
                NpyArray::new(Dtype::F32, vec![1], ArrayData::F32(vec![0.3])).unwrap(),
            ),
            (
                "f64".into(),
                NpyArray::new(
                    Dtype::F64,
                    vec![1, 3],
                    ArrayData::F64(vec![0.3, -0.0, f64::INFINITY]),
                )
                .unwrap(),
            ),
            (
                "bool".into(),
                NpyArray::new(Dtype::Bool, vec![2], ArrayData::Bool(vec![true, false])).unwrap(),
            ),
            (
                "str".into(),
                NpyArray::new(
                    Dtype::Unicode(3),
                    vec![2],
                    ArrayData::Unicode(vec!["abc".into(), "".into()]),
                )
                .unwrap(),
            ),
            (
                "empty".into(),
                NpyArray::new(Dtype::U16, vec![0, 5], ArrayData::U16(vec![])).unwrap(),
            ),
            (
                "rec".into(),
                NpyArray::new(rec_dtype.clone(), vec![3], records).unwrap(),
            ),
        ]
    }

    #[test]
    fn npy_round_trip_every_dtype() {
        for (name, arr) in sample_arrays() {
            let bytes = write_npy(&arr).unwrap();
            assert_eq!(
                bytes.len(),
                header_bytes(&arr.dtype, &arr.shape).len()
                    + arr.len() * arr.dtype.itemsize().unwrap(),
                "{name}"
            );
            let back = read_npy(&bytes).unwrap();
            assert_eq!(back, arr, "{name}");
            assert_eq!(write_npy(&back).unwrap(), bytes, "{name}");
        }
    }

    #[test]
    fn npz_round_trip_and_member_errors() {
        let members = sample_arrays();
        for compression in [NpzCompression::Stored, NpzCompression::Deflated] {
            let bytes = write_npz(&members, compression).unwrap();
            assert_eq!(read_npz(&bytes).unwrap(), members);
            let raw = read_npz_raw(&bytes).unwrap();
            assert_eq!(raw[0].0, "u8.npy");
            assert_eq!(write_npz_raw(&raw, compression).unwrap(), bytes);
        }
        let raw = vec![
            ("good.npy".to_string(), write_npy(&members[0].1).unwrap()),
            (
                "bad.npy".to_string(),
                b"\x93NUMPY\x01\x00\x02\x00{}".to_vec(),
            ),
        ];
        let bytes = write_npz_raw(&raw, NpzCompression::Deflated).unwrap();
        let err = read_npz(&bytes).unwrap_err();
        assert!(
            matches!(&err, NpyError::Member { member, .. } if member == "bad.npy"),
            "{err:?}"
        );
        assert!(err.to_string().contains("bad.npy"));
        let dup = vec![members[0].clone(), members[0].clone()];
        assert!(matches!(
            write_npz(&dup, NpzCompression::Stored),
            Err(NpyError::DuplicateMember(_))
        ));
        let raw = vec![
            ("a.npy".to_string(), write_npy(&members[0].1).unwrap()),
            ("a".to_string(), write_npy(&members[0].1).unwrap()),
        ];
        let bytes = write_npz_raw(&raw, NpzCompression::Stored).unwrap();
        assert!(matches!(
            read_npz(&bytes),
            Err(NpyError::DuplicateMember(_))
        ));
        assert!(matches!(
            read_npz(b"not a zip file at all"),
            Err(NpyError::Zip(_))
        ));
        assert!(matches!(read_npz(&[]), Err(NpyError::Zip(_))));
    }

    #[test]
    fn npz_files_on_disk() {
        let dir = std::env::temp_dir().join(format!("npy-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.npz");
        let members = sample_arrays();
        write_npz_file(&path, &members, NpzCompression::Deflated).unwrap();
        assert_eq!(read_npz_file(&path).unwrap(), members);
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(matches!(read_npz_file(&path), Err(NpyError::File { .. })));
    }

    #[test]
    fn repr_of_names() {
        assert_eq!(py_repr_str("abc"), "'abc'");
        assert_eq!(py_repr_str("it's"), "\"it's\"");
        assert_eq!(py_repr_str("a'\""), "'a\\'\"'");
        assert_eq!(py_repr_str("t\tn\n\x01"), "'t\\tn\\n\\x01'");
        for s in ["abc", "it's", "a'\"", "t\tn\n\x01", "\\", "é\u{a0}"] {
            let parsed = PyParser::new(&py_repr_str(s)).parse_all().unwrap();
            assert_eq!(parsed, Py::Str(s.to_string()));
        }
    }

    fn arb_simple_array() -> impl Strategy<Value = NpyArray> {
        let shape = prop::collection::vec(0usize..4, 0..3);
        (shape, 0u8..8).prop_flat_map(|(shape, kind)| {
            let n: usize = shape.iter().product();
            let data: BoxedStrategy<(Dtype, ArrayData)> = match kind {
                0 => prop::collection::vec(any::<u8>(), n)
                    .prop_map(|v| (Dtype::U8, ArrayData::U8(v)))
                    .boxed(),
                1 => prop::collection::vec(any::<u16>(), n)
                    .prop_map(|v| (Dtype::U16, ArrayData::U16(v)))
                    .boxed(),
                2 => prop::collection::vec(any::<i32>(), n)
                    .prop_map(|v| (Dtype::I32, ArrayData::I32(v)))
                    .boxed(),
                3 => prop::collection::vec(any::<i64>(), n)
                    .prop_map(|v| (Dtype::I64, ArrayData::I64(v)))
                    .boxed(),
                4 => prop::collection::vec(-1e6f32..1e6, n)
                    .prop_map(|v| (Dtype::F32, ArrayData::F32(v)))
                    .boxed(),
                5 => prop::collection::vec(-1e300f64..1e300, n)
                    .prop_map(|v| (Dtype::F64, ArrayData::F64(v)))
                    .boxed(),
                6 => prop::collection::vec(any::<bool>(), n)
                    .prop_map(|v| (Dtype::Bool, ArrayData::Bool(v)))
                    .boxed(),
                _ => prop::collection::vec("[a-zé\u{1F600}\0]{0,3}[a-z]?", n)
                    .prop_map(|v| {
                        let v: Vec<String> = v
                            .into_iter()
                            .map(|s| s.trim_end_matches('\0').to_string())
                            .collect();
                        let w = v
                            .iter()
                            .map(|s| s.chars().count())
                            .max()
                            .unwrap_or(0)
                            .max(1);
                        (Dtype::Unicode(w), ArrayData::Unicode(v))
                    })
                    .boxed(),
            };
            (Just(shape), data).prop_map(|(shape, (dtype, data))| NpyArray { dtype, shape, data })
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        #[test]
        fn prop_npy_round_trip(arr in arb_simple_array()) {
            let bytes = write_npy(&arr).unwrap();
            let back = read_npy(&bytes).unwrap();
            prop_assert_eq!(&back, &arr);
            prop_assert_eq!(write_npy(&back).unwrap(), bytes);
        }

        #[test]
        fn prop_mutated_npy_never_panics(
            pick in 0usize..10,
            edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..6),
            cut in any::<prop::sample::Index>(),
            truncate in any::<bool>(),
        ) {
            let members = sample_arrays();
            let mut bytes = write_npy(&members[pick % members.len()].1).unwrap();
            for (at, value) in edits {
                let i = at.index(bytes.len());
                bytes[i] = value;
            }
            if truncate {
                bytes.truncate(cut.index(bytes.len() + 1));
            }
            let _ = read_npy(&bytes);
        }

        #[test]
        fn prop_random_headers_never_panic(text in "[{}()\\[\\]'\", :0-9a-zA-Z<|>_-]{0,80}") {
            let _ = parse_header_dict(&text);
            let _ = read_npy(&npy_v1(&text, &[0; 16]));
        }
    }
}
