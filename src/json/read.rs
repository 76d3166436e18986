//! Reading typed values out of a parsed [`Value`]. Errors name the field path and
//! what was found, e.g. ``inclinometer: expected a number, found a string``. Unknown
//! members are ignored; `null` counts as absent for optional and defaulted members.

use super::Value;

/// A type that can be read from JSON.
pub trait FromJson: Sized {
    fn from_json(v: &Value) -> Result<Self, String>;
}

/// Parses `text` and reads a `T` from it.
#[cfg_attr(ship, optimize(size))]
pub fn from_str<T: FromJson>(text: &str) -> Result<T, String> {
    T::from_json(&super::parse(text)?)
}

#[inline(never)]
#[cfg_attr(ship, optimize(size))]
fn in_field(key: &str, e: String) -> String {
    format!("{key}: {e}")
}

#[inline(never)]
#[cfg_attr(ship, optimize(size))]
fn missing(key: &str) -> String {
    format!("missing field `{key}`")
}

#[inline(never)]
#[cfg_attr(ship, optimize(size))]
fn expected(what: &str, v: &Value) -> String {
    format!("expected {what}, found {}", v.kind())
}

impl FromJson for f64 {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        match v {
            Value::Num(x) => Ok(*x),
            _ => Err(expected("a number", v)),
        }
    }
}

macro_rules! int_from_json {
    ($($t:ty),*) => {$(
        impl FromJson for $t {
            #[cfg_attr(ship, optimize(size))]
            fn from_json(v: &Value) -> Result<Self, String> {
                match v {
                    Value::Num(x) if x.fract() == 0.0 && *x >= 0.0 && *x <= <$t>::MAX as f64 => {
                        Ok(*x as $t)
                    }
                    _ => Err(expected(concat!("a whole number 0 … ", stringify!($t), "::MAX"), v)),
                }
            }
        }
    )*};
}
int_from_json!(u8, u32, u64, usize);

impl FromJson for bool {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        match v {
            Value::Bool(b) => Ok(*b),
            _ => Err(expected("true or false", v)),
        }
    }
}

impl FromJson for String {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        match v {
            Value::Str(s) => Ok(s.clone()),
            _ => Err(expected("a string", v)),
        }
    }
}

impl<T: FromJson> FromJson for Option<T> {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        match v {
            Value::Null => Ok(None),
            _ => T::from_json(v).map(Some),
        }
    }
}

impl<T: FromJson> FromJson for Vec<T> {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        match v {
            Value::Arr(items) => items
                .iter()
                .enumerate()
                .map(|(i, x)| T::from_json(x).map_err(|e| format!("item {}: {e}", i + 1)))
                .collect(),
            _ => Err(expected("an array", v)),
        }
    }
}

impl<T: FromJson + Copy + Default, const N: usize> FromJson for [T; N] {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let items: Vec<T> = Vec::from_json(v)?;
        if items.len() != N {
            return Err(format!("expected {N} items, found {}", items.len()));
        }
        let mut out = [T::default(); N];
        out.copy_from_slice(&items);
        Ok(out)
    }
}

/// The members of an object being read.
pub struct Obj<'a> {
    value: &'a Value,
}

impl<'a> Obj<'a> {
    /// `Err` when `v` is not an object.
    #[cfg_attr(ship, optimize(size))]
    pub fn new(v: &'a Value) -> Result<Self, String> {
        match v {
            Value::Obj(_) => Ok(Obj { value: v }),
            _ => Err(expected("an object", v)),
        }
    }

    /// The member `key`, `None` when absent or `null`. (Not inlined, like the other
    /// non-generic helpers here: the readers call them hundreds of times.)
    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    pub fn get(&self, key: &str) -> Option<&'a Value> {
        self.value.get(key).filter(|v| !v.is_null())
    }

    // The generic readers are not inlined either: one copy per member type instead of
    // one per member.

    /// A member that must be present.
    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    pub fn req<T: FromJson>(&self, key: &str) -> Result<T, String> {
        match self.get(key) {
            Some(v) => T::from_json(v).map_err(|e| in_field(key, e)),
            None => Err(missing(key)),
        }
    }

    /// An optional member (`None` when absent or `null`).
    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    pub fn opt<T: FromJson>(&self, key: &str) -> Result<Option<T>, String> {
        self.get(key)
            .map(|v| T::from_json(v).map_err(|e| in_field(key, e)))
            .transpose()
    }

    /// A member with a default.
    #[inline(never)]
    #[cfg_attr(ship, optimize(size))]
    pub fn or<T: FromJson>(&self, key: &str, default: T) -> Result<T, String> {
        Ok(self.opt(key)?.unwrap_or(default))
    }
}

/// Reads one of the named string values.
#[cfg_attr(ship, optimize(size))]
pub fn one_of<T: Copy>(v: &Value, names: &[(&str, T)]) -> Result<T, String> {
    let Value::Str(s) = v else {
        return Err(expected("a string", v));
    };
    names
        .iter()
        .find(|(n, _)| n == s)
        .map(|(_, t)| *t)
        .ok_or_else(|| {
            let all: Vec<&str> = names.iter().map(|(n, _)| *n).collect();
            format!("unknown value \"{s}\": expected one of {}", all.join(", "))
        })
}
