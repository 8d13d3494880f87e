//! A TOML document as a tree in which every key and value knows where it was written.
//!
//! The loader checks the schema itself on this tree (rather than with `#[derive(Deserialize)]`
//! structs) so that every mistake, including unknown keys and wrong types, is reported with
//! the rotor-file key path and the line of the offending key or value.

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use std::fmt;
use std::ops::Range;

/// Byte range in the source text.
pub(super) type Span = Range<usize>;

/// A value with the byte range it occupies in the source.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Node {
    /// `None` for values toml does not locate (implicit tables).
    pub span: Option<Span>,
    pub value: Value,
}

/// A key with the byte range it occupies in the source (empty when toml gives none).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Key {
    pub span: Option<Span>,
    pub name: String,
}

/// The TOML value kinds.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Value {
    Str(String),
    Int(i64),
    Float(f64),
    Bool(bool),
    Datetime(String),
    Array(Vec<Node>),
    Table(Vec<(Key, Node)>),
}

impl Value {
    /// What a user would call this kind of value, for "expected X, found Y" messages.
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Str(_) => "a string",
            Value::Int(_) => "an integer",
            Value::Float(_) => "a float",
            Value::Bool(_) => "a boolean",
            Value::Datetime(_) => "a date-time",
            Value::Array(_) => "an array",
            Value::Table(_) => "a table",
        }
    }
}

/// Parses `text` into a spanned tree; the error is toml's own (with its span).
pub(super) fn parse(text: &str) -> Result<Node, toml::de::Error> {
    toml::from_str::<Node>(text)
}

// toml hands out spans through serde_spanned's private-protocol struct: a struct with this
// name and these three fields is answered with a map of start, end and value. Spelled out
// here rather than through `toml::Spanned` because keys (and the datetime marker) may come
// without a span, which `toml::Spanned` cannot accept. The unit tests below fail if toml
// stops answering the protocol.
const SPANNED_NAME: &str = "$__serde_spanned_private_Spanned";
const SPANNED_START: &str = "$__serde_spanned_private_start";
const SPANNED_END: &str = "$__serde_spanned_private_end";
const SPANNED_VALUE: &str = "$__serde_spanned_private_value";
const SPANNED_FIELDS: &[&str] = &[SPANNED_START, SPANNED_END, SPANNED_VALUE];
const DATETIME_FIELD: &str = "$__toml_private_datetime";

/// Reads the map of the spanned protocol, with `T` the wrapped value.
fn visit_spanned<'de, A, T>(mut map: A) -> Result<(Option<Span>, T), A::Error>
where
    A: MapAccess<'de>,
    T: de::Deserialize<'de>,
{
    let (mut start, mut end, mut value) = (None, None, None);
    while let Some(k) = map.next_key::<String>()? {
        match k.as_str() {
            SPANNED_START => start = Some(map.next_value::<usize>()?),
            SPANNED_END => end = Some(map.next_value::<usize>()?),
            SPANNED_VALUE => value = Some(map.next_value::<T>()?),
            other => return Err(de::Error::unknown_field(other, SPANNED_FIELDS)),
        }
    }
    let value = value.ok_or_else(|| de::Error::missing_field(SPANNED_VALUE))?;
    let span = match (start, end) {
        (Some(s), Some(e)) if s <= e => Some(s..e),
        _ => None,
    };
    Ok((span, value))
}

impl<'de> de::Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_struct(SPANNED_NAME, SPANNED_FIELDS, NodeVisitor)
    }
}

/// Accepts a value in the spanned protocol, or a bare value when toml has no span for it
/// (implicit tables such as `materials` in `[materials.steel]`).
struct NodeVisitor;

impl NodeVisitor {
    fn bare(value: Value) -> Node {
        Node { span: None, value }
    }
}

impl<'de> Visitor<'de> for NodeVisitor {
    type Value = Node;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a TOML value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Node, E> {
        ValueVisitor.visit_bool(v).map(Self::bare)
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Node, E> {
        ValueVisitor.visit_i64(v).map(Self::bare)
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Node, E> {
        ValueVisitor.visit_u64(v).map(Self::bare)
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Node, E> {
        ValueVisitor.visit_f64(v).map(Self::bare)
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Node, E> {
        ValueVisitor.visit_str(v).map(Self::bare)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Node, A::Error> {
        ValueVisitor.visit_seq(seq).map(Self::bare)
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Node, A::Error> {
        let Some(first) = map.next_key::<Key>()? else {
            return Ok(Self::bare(Value::Table(Vec::new())));
        };
        if first.name != SPANNED_START {
            return visit_table(first, map).map(Self::bare);
        }
        let start = map.next_value::<usize>()?;
        let (mut end, mut value) = (None, None);
        while let Some(k) = map.next_key::<String>()? {
            match k.as_str() {
                SPANNED_END => end = Some(map.next_value::<usize>()?),
                SPANNED_VALUE => value = Some(map.next_value::<Value>()?),
                other => return Err(de::Error::unknown_field(other, SPANNED_FIELDS)),
            }
        }
        let value = value.ok_or_else(|| de::Error::missing_field(SPANNED_VALUE))?;
        let span = end.filter(|&e| e >= start).map(|e| start..e);
        Ok(Node { span, value })
    }
}

/// The rest of a table (or a date-time) whose first key has been read.
fn visit_table<'de, A: MapAccess<'de>>(first: Key, mut map: A) -> Result<Value, A::Error> {
    if first.name == DATETIME_FIELD {
        // toml passes a date-time as a one-entry map with a marker key.
        return Ok(Value::Datetime(map.next_value::<String>()?));
    }
    let mut out = vec![(first, map.next_value::<Node>()?)];
    while let Some(k) = map.next_key::<Key>()? {
        let v = map.next_value::<Node>()?;
        out.push((k, v));
    }
    Ok(Value::Table(out))
}

impl<'de> de::Deserialize<'de> for Key {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct KeyVisitor;
        impl<'de> Visitor<'de> for KeyVisitor {
            type Value = Key;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a TOML key")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Key, E> {
                Ok(Key {
                    span: None,
                    name: v.to_string(),
                })
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Key, A::Error> {
                let (span, name) = visit_spanned::<A, String>(map)?;
                Ok(Key { span, name })
            }
        }
        d.deserialize_struct(SPANNED_NAME, SPANNED_FIELDS, KeyVisitor)
    }
}

impl<'de> de::Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ValueVisitor)
    }
}

struct ValueVisitor;

impl<'de> Visitor<'de> for ValueVisitor {
    type Value = Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a TOML value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::Int(v))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Value, E> {
        i64::try_from(v)
            .map(Value::Int)
            .map_err(|_| E::custom("integer out of range"))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        Ok(Value::Float(v))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::Str(v.to_string()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::Str(v))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::new();
        while let Some(n) = seq.next_element::<Node>()? {
            out.push(n);
        }
        Ok(Value::Array(out))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        match map.next_key::<Key>()? {
            None => Ok(Value::Table(Vec::new())),
            Some(first) => visit_table(first, map),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(n: &Node) -> &[(Key, Node)] {
        match &n.value {
            Value::Table(t) => t,
            other => panic!("not a table: {other:?}"),
        }
    }

    #[test]
    fn spans_of_keys_and_values() {
        let text = "a = 1.5\n[t]\nb = \"x\"\n[[s]]\nc = [1, 2]\nd = 1979-05-27\n";
        let root = parse(text).unwrap();
        let t = table(&root);
        assert_eq!(t[0].0.name, "a");
        assert_eq!(&text[t[0].0.span.clone().unwrap()], "a");
        assert_eq!(&text[t[0].1.span.clone().unwrap()], "1.5");
        assert_eq!(t[0].1.value, Value::Float(1.5));
        let inner = table(&t[1].1);
        assert_eq!(&text[inner[0].1.span.clone().unwrap()], "\"x\"");
        let Value::Array(s) = &t[2].1.value else {
            panic!()
        };
        let s0 = table(&s[0]);
        assert_eq!(&text[s0[0].1.span.clone().unwrap()], "[1, 2]");
        let Value::Array(c) = &s0[0].1.value else {
            panic!()
        };
        assert_eq!(&text[c[1].span.clone().unwrap()], "2");
        assert_eq!(s0[1].1.value, Value::Datetime("1979-05-27".into()));
    }
}
