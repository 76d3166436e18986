//! The elementary functions the core uses, in radians: natively std's; on wasm32 the
//! JS engine's `Math` functions, imported, instead of Rust's libm compiled into the
//! module (README, "Size and speed": 8.7 KB raw of the first module; V8 implements
//! them with fdlibm, the algorithms Rust's libm ports too).
//!
//! Domains are those of std: `asin`/`acos` give NaN outside [−1, 1], `log10` of a
//! negative number is NaN, of zero −∞.

#[cfg(target_arch = "wasm32")]
mod imp {
    use wasm_bindgen::prelude::*;

    #[wasm_bindgen]
    extern "C" {
        #[wasm_bindgen(js_namespace = Math)]
        pub fn sin(x: f64) -> f64;
        #[wasm_bindgen(js_namespace = Math)]
        pub fn cos(x: f64) -> f64;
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
mod imp {
    pub fn sin(x: f64) -> f64 {
        x.sin()
    }
    pub fn cos(x: f64) -> f64 {
        x.cos()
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

/// sin x, x in radians.
#[inline]
pub fn sin(x_rad: f64) -> f64 {
    imp::sin(x_rad)
}

/// cos x, x in radians.
#[inline]
pub fn cos(x_rad: f64) -> f64 {
    imp::cos(x_rad)
}

/// (sin x, cos x), x in radians.
#[inline]
pub fn sin_cos(x_rad: f64) -> (f64, f64) {
    (imp::sin(x_rad), imp::cos(x_rad))
}

/// asin x in radians, in [−π/2, π/2]; NaN for |x| > 1.
#[inline]
pub fn asin(x: f64) -> f64 {
    imp::asin(x)
}

/// acos x in radians, in [0, π]; NaN for |x| > 1.
#[inline]
pub fn acos(x: f64) -> f64 {
    imp::acos(x)
}

/// The angle of (x, y) in radians, in [−π, π] (std's `y.atan2(x)`).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    imp::atan2(y, x)
}

/// log₁₀ x.
#[inline]
pub fn log10(x: f64) -> f64 {
    imp::log10(x)
}
