//! One JSON document written as it is computed.

use serde::Serialize;
use std::io::{self, Write};

/// What is open: an object or an array, and whether it has a member yet.
#[derive(Debug, Clone, Copy)]
enum Open {
    Object { members: bool },
    Array { members: bool },
}

/// A JSON document written piece by piece: `begin_object`, `key`/`field`, `begin_array`,
/// `element`, `end`. Values are serialised by serde_json (non-finite floats become `null`).
pub struct JsonWriter<'w, W: Write> {
    out: &'w mut W,
    stack: Vec<Open>,
}

fn serde_error(e: serde_json::Error) -> io::Error {
    match e.io_error_kind() {
        Some(kind) => io::Error::new(kind, e),
        None => io::Error::other(e),
    }
}

impl<'w, W: Write> JsonWriter<'w, W> {
    /// A document on `out` whose top level is an object (already opened).
    pub fn object(out: &'w mut W) -> io::Result<Self> {
        out.write_all(b"{")?;
        Ok(JsonWriter {
            out,
            stack: vec![Open::Object { members: false }],
        })
    }

    /// Writes the separator before the next member of the innermost object or array.
    fn separate(&mut self) -> io::Result<()> {
        if let Some(top) = self.stack.last_mut() {
            let had = match top {
                Open::Object { members } | Open::Array { members } => {
                    std::mem::replace(members, true)
                }
            };
            if had {
                self.out.write_all(b",")?;
            }
        }
        Ok(())
    }

    fn key(&mut self, key: &str) -> io::Result<()> {
        self.separate()?;
        serde_json::to_writer(&mut *self.out, key).map_err(serde_error)?;
        self.out.write_all(b":")
    }

    /// `"key": value` in the innermost object.
    pub fn field<T: Serialize + ?Sized>(&mut self, key: &str, value: &T) -> io::Result<()> {
        self.key(key)?;
        serde_json::to_writer(&mut *self.out, value).map_err(serde_error)
    }

    /// `"units": {...}`: the unit of every dimensioned key of the document.
    pub fn units(&mut self, units: &[(&str, &str)]) -> io::Result<()> {
        let map: serde_json::Map<String, serde_json::Value> = units
            .iter()
            .map(|(k, u)| (k.to_string(), serde_json::Value::from(*u)))
            .collect();
        self.field("units", &map)
    }

    /// `"key": [` in the innermost object; elements follow with [`Self::element`].
    pub fn begin_array(&mut self, key: &str) -> io::Result<()> {
        self.key(key)?;
        self.out.write_all(b"[")?;
        self.stack.push(Open::Array { members: false });
        Ok(())
    }

    /// One element of the innermost array.
    pub fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> io::Result<()> {
        self.separate()?;
        serde_json::to_writer(&mut *self.out, value).map_err(serde_error)
    }

    /// Closes the innermost array or object; closing the top level ends the document with a
    /// newline.
    pub fn end(&mut self) -> io::Result<()> {
        match self.stack.pop() {
            Some(Open::Array { .. }) => self.out.write_all(b"]")?,
            Some(Open::Object { .. }) => self.out.write_all(b"}")?,
            None => {}
        }
        if self.stack.is_empty() {
            self.out.write_all(b"\n")?;
        }
        Ok(())
    }

    /// Closes everything still open.
    pub fn finish(mut self) -> io::Result<()> {
        while !self.stack.is_empty() {
            self.end()?;
        }
        Ok(())
    }
}

/// A whole value as one JSON document (for outputs that are small by nature).
pub fn write_value<T: Serialize + ?Sized>(out: &mut impl Write, value: &T) -> io::Result<()> {
    serde_json::to_writer(&mut *out, value).map_err(serde_error)?;
    out.write_all(b"\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_a_valid_document() {
        let mut out = Vec::new();
        let mut j = JsonWriter::object(&mut out).unwrap();
        j.units(&[("speed", "rad/s")]).unwrap();
        j.begin_array("points").unwrap();
        for k in 0..3 {
            j.element(&serde_json::json!({"k": k, "x": f64::NAN}))
                .unwrap();
        }
        j.end().unwrap();
        j.field("onset", &Option::<f64>::None).unwrap();
        j.finish().unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.ends_with("}\n"));
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["points"].as_array().unwrap().len(), 3);
        assert!(v["points"][0]["x"].is_null());
        assert_eq!(v["units"]["speed"], "rad/s");
        assert!(v["onset"].is_null());
    }
}
