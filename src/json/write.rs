//! Writing JSON text. Non-finite numbers are written as `null` (the core uses `null`
//! where there is no number, so this only guards against surprises).

/// A value that writes itself as JSON.
pub trait ToJson {
    fn write_json(&self, w: &mut Writer);
}

/// The JSON text of `value`.
pub fn to_string<T: ToJson + ?Sized>(value: &T) -> String {
    let mut w = Writer::default();
    value.write_json(&mut w);
    w.out
}

/// Accumulates JSON text.
#[derive(Default)]
pub struct Writer {
    out: String,
}

/// The members of an object being written (see [`Writer::object`]).
pub struct Members<'a> {
    w: &'a mut Writer,
    first: bool,
}

impl Members<'_> {
    /// Writes `"key": value`.
    pub fn field<T: ToJson + ?Sized>(&mut self, key: &str, value: &T) -> &mut Self {
        if !self.first {
            self.w.out.push(',');
        }
        self.first = false;
        write_str(&mut self.w.out, key);
        self.w.out.push(':');
        value.write_json(self.w);
        self
    }

    /// Writes `"key": value` only when `value` is `Some`.
    pub fn some<T: ToJson>(&mut self, key: &str, value: &Option<T>) -> &mut Self {
        if let Some(v) = value {
            self.field(key, v);
        }
        self
    }
}

impl Writer {
    /// Writes an object whose members `f` adds.
    pub fn object(&mut self, f: impl FnOnce(&mut Members)) {
        self.out.push('{');
        f(&mut Members {
            w: self,
            first: true,
        });
        self.out.push('}');
    }

    pub fn raw(&mut self, text: &str) {
        self.out.push_str(text);
    }
}

/// Shortest text that reads back as the same `f64` (`null` when not finite).
pub fn number_text(x: f64, out: &mut String) {
    if x.is_finite() {
        let mut b = zmij::Buffer::new();
        out.push_str(b.format_finite(x));
    } else {
        out.push_str("null");
    }
}

fn write_str(out: &mut String, s: &str) {
    out.push('"');
    let mut start = 0;
    for (i, b) in s.bytes().enumerate() {
        let esc = match b {
            b'"' => "\\\"",
            b'\\' => "\\\\",
            b'\n' => "\\n",
            b'\r' => "\\r",
            b'\t' => "\\t",
            0..=0x1f => "",
            _ => continue,
        };
        out.push_str(&s[start..i]);
        if esc.is_empty() {
            const HEX: &[u8; 16] = b"0123456789abcdef";
            out.push_str("\\u00");
            out.push(HEX[(b >> 4) as usize] as char);
            out.push(HEX[(b & 15) as usize] as char);
        } else {
            out.push_str(esc);
        }
        start = i + 1;
    }
    out.push_str(&s[start..]);
    out.push('"');
}

impl ToJson for f64 {
    fn write_json(&self, w: &mut Writer) {
        number_text(*self, &mut w.out);
    }
}

macro_rules! int_to_json {
    ($($t:ty),*) => {$(
        impl ToJson for $t {
            fn write_json(&self, w: &mut Writer) {
                use std::fmt::Write;
                let _ = write!(w.out, "{}", self);
            }
        }
    )*};
}
int_to_json!(u8, u32, u64, usize);

impl ToJson for bool {
    fn write_json(&self, w: &mut Writer) {
        w.out.push_str(if *self { "true" } else { "false" });
    }
}

impl ToJson for str {
    fn write_json(&self, w: &mut Writer) {
        write_str(&mut w.out, self);
    }
}

impl ToJson for String {
    fn write_json(&self, w: &mut Writer) {
        write_str(&mut w.out, self);
    }
}

impl ToJson for &str {
    fn write_json(&self, w: &mut Writer) {
        write_str(&mut w.out, self);
    }
}

impl ToJson for char {
    fn write_json(&self, w: &mut Writer) {
        let mut buf = [0u8; 4];
        write_str(&mut w.out, self.encode_utf8(&mut buf));
    }
}

impl<T: ToJson> ToJson for Option<T> {
    fn write_json(&self, w: &mut Writer) {
        match self {
            Some(v) => v.write_json(w),
            None => w.out.push_str("null"),
        }
    }
}

impl<T: ToJson> ToJson for [T] {
    fn write_json(&self, w: &mut Writer) {
        w.out.push('[');
        for (i, v) in self.iter().enumerate() {
            if i > 0 {
                w.out.push(',');
            }
            v.write_json(w);
        }
        w.out.push(']');
    }
}

impl<T: ToJson> ToJson for Vec<T> {
    fn write_json(&self, w: &mut Writer) {
        self.as_slice().write_json(w);
    }
}

impl<T: ToJson, const N: usize> ToJson for [T; N] {
    fn write_json(&self, w: &mut Writer) {
        self.as_slice().write_json(w);
    }
}

impl ToJson for super::Value {
    fn write_json(&self, w: &mut Writer) {
        use super::Value;
        match self {
            Value::Null => w.out.push_str("null"),
            Value::Bool(b) => b.write_json(w),
            Value::Num(x) => x.write_json(w),
            Value::Str(s) => s.write_json(w),
            Value::Arr(items) => items.write_json(w),
            Value::Obj(members) => w.object(|o| {
                for (k, v) in members {
                    o.field(k, v);
                }
            }),
        }
    }
}
