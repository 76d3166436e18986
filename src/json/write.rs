//! Writing JSON text, or the same value as a compact tape for the JS boundary (see
//! [`Tape`]). Non-finite numbers are written as `null` (the core uses `null` where
//! there is no number, so this only guards against surprises).

use super::tape::Tape;

/// A value that writes itself as JSON.
pub trait ToJson {
    fn write_json(&self, w: &mut Writer);
}

/// The JSON text of `value`.
#[cfg_attr(ship, optimize(size))]
pub fn to_string<T: ToJson + ?Sized>(value: &T) -> String {
    let mut w = Writer::default();
    value.write_json(&mut w);
    match w.sink {
        Sink::Text(s, _) => s,
        Sink::Tape(_) => String::new(),
    }
}

/// `value` as a [`Tape`]. With `columns`, values that support it (the per-pose
/// roll/pitch arrays of the report) are written as number columns ([`Tape::FLOATS`])
/// instead of arrays of objects.
#[cfg_attr(ship, optimize(size))]
pub fn to_tape<T: ToJson + ?Sized>(value: &T, columns: bool) -> Tape {
    let mut w = Writer {
        sink: Sink::Tape(Box::default()),
        columns,
    };
    value.write_json(&mut w);
    match w.sink {
        Sink::Tape(t) => *t,
        Sink::Text(..) => Tape::default(),
    }
}

enum Sink {
    /// The text and its number printer ([`number_text`]), passed in by the text writer's
    /// constructor: builds that only ever write tapes (the wasm) then do not carry the
    /// printer's code and tables (~19 KB).
    Text(String, fn(f64, &mut String)),
    Tape(Box<Tape>),
}

/// Accumulates JSON text or a tape.
pub struct Writer {
    sink: Sink,
    /// Write column-capable values as number columns (tape only).
    columns: bool,
}

impl Default for Writer {
    #[cfg_attr(ship, optimize(size))]
    fn default() -> Self {
        Writer {
            sink: Sink::Text(String::new(), number_text),
            columns: false,
        }
    }
}

/// The members of an object being written (see [`Writer::object`]).
pub struct Members<'a> {
    w: &'a mut Writer,
    count: u32,
}

impl Members<'_> {
    /// Writes `"key": value`.
    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    pub fn field<T: ToJson + ?Sized>(&mut self, key: &str, value: &T) -> &mut Self {
        self.key(key);
        value.write_json(self.w);
        self
    }

    /// Writes the separator and key of the next member (not inlined: it is the same
    /// code for every member of every type).
    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    fn key(&mut self, key: &str) {
        match &mut self.w.sink {
            Sink::Text(out, _) => {
                if self.count > 0 {
                    out.push(',');
                }
                write_str(out, key);
                out.push(':');
            }
            Sink::Tape(t) => {
                let id = t.key(key);
                t.ints.push(id);
            }
        }
        self.count += 1;
    }

    /// Writes `"key": value` only when `value` is `Some`.
    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    pub fn some<T: ToJson>(&mut self, key: &str, value: &Option<T>) -> &mut Self {
        if let Some(v) = value {
            self.field(key, v);
        }
        self
    }
}

impl Writer {
    /// Writes an object whose members `f` adds.
    #[cfg_attr(ship, optimize(size))]
    pub fn object(&mut self, f: impl FnOnce(&mut Members)) {
        let slot = match &mut self.sink {
            Sink::Text(out, _) => {
                out.push('{');
                None
            }
            Sink::Tape(t) => {
                t.ops.push(Tape::OBJECT);
                t.ints.push(0);
                Some(t.ints.len() - 1)
            }
        };
        let mut m = Members { w: self, count: 0 };
        f(&mut m);
        let count = m.count;
        match (&mut self.sink, slot) {
            (Sink::Text(out, _), _) => out.push('}'),
            (Sink::Tape(t), Some(i)) => t.ints[i] = count,
            (Sink::Tape(_), None) => {}
        }
    }

    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    fn null(&mut self) {
        match &mut self.sink {
            Sink::Text(out, _) => out.push_str("null"),
            Sink::Tape(t) => t.ops.push(Tape::NULL),
        }
    }

    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    fn number(&mut self, x: f64) {
        match &mut self.sink {
            Sink::Text(out, print) => print(x, out),
            Sink::Tape(t) if x.is_finite() => {
                t.ops.push(Tape::NUMBER);
                t.nums.push(x);
            }
            Sink::Tape(t) => t.ops.push(Tape::NULL),
        }
    }

    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    fn integer(&mut self, x: u64) {
        match &mut self.sink {
            Sink::Text(out, _) => {
                use std::fmt::Write;
                let _ = write!(out, "{x}");
            }
            Sink::Tape(t) => {
                t.ops.push(Tape::NUMBER);
                t.nums.push(x as f64);
            }
        }
    }

    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    fn string(&mut self, s: &str) {
        match &mut self.sink {
            Sink::Text(out, _) => write_str(out, s),
            Sink::Tape(t) => {
                t.ops.push(Tape::STRING);
                t.ints.push(Tape::utf16_len(s));
                t.text.push_str(s);
            }
        }
    }

    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    fn boolean(&mut self, b: bool) {
        match &mut self.sink {
            Sink::Text(out, _) => out.push_str(if b { "true" } else { "false" }),
            Sink::Tape(t) => t.ops.push(if b { Tape::TRUE } else { Tape::FALSE }),
        }
    }

    /// Whether values that can should be written as number columns (a tape asked for
    /// columns; see [`to_tape`]).
    #[cfg_attr(ship, optimize(size))]
    pub fn wants_columns(&self) -> bool {
        self.columns && matches!(self.sink, Sink::Tape(_))
    }

    /// Writes `{ names[0]: Float64Array, … }` of `len` values each, `value(column, i)`
    /// (NaN where there is none). Only for a tape that wants columns; otherwise nothing
    /// is written (callers check [`Writer::wants_columns`]).
    #[cfg_attr(ship, optimize(size))]
    pub fn float_columns<const N: usize>(
        &mut self,
        names: [&str; N],
        len: usize,
        value: impl Fn(usize, usize) -> f64,
    ) {
        let Sink::Tape(t) = &mut self.sink else {
            return;
        };
        t.ops.push(Tape::OBJECT);
        t.ints.push(N as u32);
        for (c, name) in names.iter().enumerate() {
            let id = t.key(name);
            t.ints.push(id);
            t.ops.push(Tape::FLOATS);
            t.ints.push(len as u32);
            t.nums.extend((0..len).map(|i| value(c, i)));
        }
    }

    /// Writes `items` as an array, or as a [`Tape::ROWS`] list (built on demand by the
    /// decoder) for a tape that wants columns.
    #[cfg_attr(ship, optimize(size))]
    pub fn rows<T: ToJson>(&mut self, items: &[T]) {
        if !self.wants_columns() {
            return self.array(items);
        }
        if let Sink::Tape(t) = &mut self.sink {
            t.ops.push(Tape::ROWS);
            t.ints.push(items.len() as u32);
        }
        for v in items {
            v.write_json(self);
        }
    }

    #[cfg_attr(ship, optimize(size))]
    fn array<T: ToJson>(&mut self, items: &[T]) {
        match &mut self.sink {
            Sink::Text(out, _) => out.push('['),
            Sink::Tape(t) => {
                t.ops.push(Tape::ARRAY);
                t.ints.push(items.len() as u32);
            }
        }
        for (i, v) in items.iter().enumerate() {
            if let (Sink::Text(out, _), true) = (&mut self.sink, i > 0) {
                out.push(',');
            }
            v.write_json(self);
        }
        if let Sink::Text(out, _) = &mut self.sink {
            out.push(']');
        }
    }
}

/// Shortest text that reads back as the same `f64` (`null` when not finite).
#[cfg_attr(ship, optimize(size))]
pub fn number_text(x: f64, out: &mut String) {
    if x.is_finite() {
        let mut b = zmij::Buffer::new();
        out.push_str(b.format_finite(x));
    } else {
        out.push_str("null");
    }
}

#[cfg_attr(ship, optimize(size))]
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
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.number(*self);
    }
}

macro_rules! int_to_json {
    ($($t:ty),*) => {$(
        impl ToJson for $t {
            #[cfg_attr(ship, optimize(size))]
            fn write_json(&self, w: &mut Writer) {
                w.integer(*self as u64);
            }
        }
    )*};
}
int_to_json!(u8, u32, u64, usize);

impl ToJson for bool {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.boolean(*self);
    }
}

macro_rules! str_to_json {
    ($($t:ty),*) => {$(
        impl ToJson for $t {
            #[cfg_attr(ship, optimize(size))]
            fn write_json(&self, w: &mut Writer) {
                w.string(self);
            }
        }
    )*};
}
str_to_json!(str, String, std::sync::Arc<str>, &str);

impl ToJson for char {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        let mut buf = [0u8; 4];
        w.string(self.encode_utf8(&mut buf));
    }
}

impl<T: ToJson> ToJson for Option<T> {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        match self {
            Some(v) => v.write_json(w),
            None => w.null(),
        }
    }
}

impl<T: ToJson> ToJson for [T] {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.array(self);
    }
}

impl<T: ToJson> ToJson for Vec<T> {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.array(self);
    }
}

impl<T: ToJson, const N: usize> ToJson for [T; N] {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.array(self);
    }
}

impl ToJson for super::Value {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        use super::Value;
        match self {
            Value::Null => w.null(),
            Value::Bool(b) => w.boolean(*b),
            Value::Num(x) => w.number(*x),
            Value::Str(s) => w.string(s),
            Value::Arr(items) => w.array(items),
            Value::Obj(members) => w.object(|o| {
                for (k, v) in members {
                    o.field(k, v);
                }
            }),
        }
    }
}
