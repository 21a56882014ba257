//! How a column's value is spelled: numbers as Rust's `Display` writes them (the shortest text
//! that reads back to the same value; the `csv` crate's own float format would add `.0`), wall
//! seconds to the millisecond, flags as `0`/`1`, the phase by its short name, side effects by
//! key as `key=value;...`. Values a log from before a column lacks read as empty.

use std::collections::BTreeMap;
use std::fmt::Display;

use aup_proto::v1::RunPhase;
use aup_proto::Phase;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serializer};

/// A number as `Display` writes it.
pub fn display<S: Serializer, T: Display>(value: &T, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(value)
}

/// A number as `Display` writes it, empty for none.
pub fn display_or_empty<S: Serializer, T: Display>(
    value: &Option<T>,
    s: S,
) -> Result<S::Ok, S::Error> {
    match value {
        Some(v) => s.collect_str(v),
        None => s.serialize_none(),
    }
}

/// Seconds with three decimals.
pub fn millis<S: Serializer>(value: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(&format_args!("{value:.3}"))
}

/// Serde's `with` module for a flag written `0` or `1`.
pub mod bit {
    use super::*;

    /// `1` for true.
    pub fn serialize<S: Serializer>(value: &bool, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u8(u8::from(*value))
    }

    /// `0` or `1`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<bool, D::Error> {
        match u8::deserialize(d)? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(D::Error::custom(format!("a flag is 0 or 1, not {other}"))),
        }
    }
}

/// Serde's `with` module for the phase column: the training phase's short name
/// ([`Phase::name`]), empty for none (and in logs from before the column).
pub mod phase {
    use super::*;

    /// The phase's name.
    pub fn serialize<S: Serializer>(value: &RunPhase, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(Phase::from_wire(*value, 0).map_or("", Phase::name))
    }

    /// A phase's name, or empty.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<RunPhase, D::Error> {
        let name = Option::<String>::deserialize(d)?.unwrap_or_default();
        if name.is_empty() {
            return Ok(RunPhase::Unspecified);
        }
        Phase::from_name(&name, 0)
            .map(|p| p.to_wire().0)
            .ok_or_else(|| D::Error::custom(format!("{name:?} is no phase's name")))
    }
}

/// Serde's `with` module for side effects by key: `key=value` joined by `;`, keys sorted.
pub mod by_key {
    use super::*;

    /// `key=value;...`.
    pub fn serialize<S: Serializer>(
        value: &BTreeMap<String, f64>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        let text: Vec<String> = value.iter().map(|(k, v)| format!("{k}={v}")).collect();
        s.serialize_str(&text.join(";"))
    }

    /// `key=value;...`, empty for none.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<BTreeMap<String, f64>, D::Error> {
        let text = Option::<String>::deserialize(d)?.unwrap_or_default();
        text.split(';')
            .filter(|pair| !pair.is_empty())
            .map(|pair| {
                let (key, value) = pair
                    .split_once('=')
                    .ok_or_else(|| D::Error::custom(format!("{pair:?} is not key=value")))?;
                let value = value
                    .parse()
                    .map_err(|_| D::Error::custom(format!("{value:?} is not a number")))?;
                Ok((key.to_string(), value))
            })
            .collect()
    }
}

/// An empty cell (a column a log's older rows were padded with) read as the type's default.
pub fn empty_as_default<'de, D, T>(d: D) -> Result<T, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de> + Default,
{
    Ok(Option::<T>::deserialize(d)?.unwrap_or_default())
}

/// Keeps a text cell free of the separators of this format.
pub fn clean(text: &str) -> String {
    text.replace([',', ';', '\n', '\r', '='], "_")
}
