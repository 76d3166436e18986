//! The elementary functions the core uses, in radians: natively std's; on wasm32 the
//! JS engine's `Math` functions, imported, instead of Rust's libm compiled into the
//! module (README, "Size and speed": 8.7 KB raw of the first module; V8 implements
//! them with fdlibm, the algorithms Rust's libm ports too).
//!
//! `sin`, `cos`: x in radians. `asin` in [−π/2, π/2], `acos` in [0, π], both NaN for
//! |x| > 1. `atan2(y, x)`: the angle of (x, y), in [−π, π] (std's `y.atan2(x)`).
//! `log10`: NaN for a negative number, −∞ for zero.

#[cfg(target_arch = "wasm32")]
pub use js::{acos, asin, atan2, cos, log10, sin};

#[cfg(target_arch = "wasm32")]
mod js {
    use wasm_bindgen::prelude::*;

    #[wasm_bindgen]
    extern "C" {
        #[wasm_bindgen(js_namespace = Math)]
        pub fn sin(x_rad: f64) -> f64;
        #[wasm_bindgen(js_namespace = Math)]
        pub fn cos(x_rad: f64) -> f64;
        #[wasm_bindgen(js_namespace = Math)]
        pub fn asin(x: f64) -> f64;
        #[wasm_bindgen(js_namespace = Math)]
        pub fn acos(x: f64) -> f64;
        #[wasm_bindgen(js_namespace = Math)]
        pub fn atan2(y: f64, x: f64) -> f64;
        #[wasm_bindgen(js_namespace = Math)]
        pub fn log10(x: f64) -> f64;
    }
}

#[cfg(not(target_arch = "wasm32"))]
pub use native::{acos, asin, atan2, cos, log10, sin};

#[cfg(not(target_arch = "wasm32"))]
mod native {
    pub fn sin(x_rad: f64) -> f64 {
        x_rad.sin()
    }
    pub fn cos(x_rad: f64) -> f64 {
        x_rad.cos()
    }
    pub fn asin(x: f64) -> f64 {
        x.asin()
    }
    pub fn acos(x: f64) -> f64 {
        x.acos()
    }
    pub fn atan2(y: f64, x: f64) -> f64 {
        y.atan2(x)
    }
    pub fn log10(x: f64) -> f64 {
        x.log10()
    }
}

/// (sin x, cos x), x in radians.
#[inline]
pub fn sin_cos(x_rad: f64) -> (f64, f64) {
    (sin(x_rad), cos(x_rad))
}
