//! The wasm build's number reading and elementary functions under node
//! (wasm-bindgen-test): std's `str::parse::<f64>` and `f64` methods, compiled into the
//! module, must give the same bits there as natively.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::*;

/// Numbers are correctly rounded in the wasm build too. Expected bits from Python's
/// `float`, an independent correctly rounded reader; halfway cases round to even.
#[wasm_bindgen_test]
fn numbers_beyond_the_fast_path_are_correctly_rounded() {
    let read_f64 = |s: &str| s.parse::<f64>().ok();
    let cases: [(&str, u64); 15] = [
        ("9007199254740993", 0x4340000000000000),
        ("2.2250738585072011e-308", 0x000fffffffffffff),
        ("0.1000000000000000055511151231257827", 0x3fb999999999999a),
        ("0.1000000000000000055511151231257828", 0x3fb999999999999a),
        ("1.7976931348623157e308", 0x7fefffffffffffff),
        ("4.9406564584124654e-324", 0x0000000000000001),
        ("2.4703282292062328e-324", 0x0000000000000001),
        ("123456789012345678901234567890", 0x45f8ee90ff6c373e),
        ("1e23", 0x44b52d02c7e14af6),
        ("8.98846567431158e307", 0x7fe0000000000000),
        (
            "-0.000000000000000000000000000000000001",
            0xb8754484932d2e72,
        ),
        ("3.14159265358979323846264338327950288", 0x400921fb54442d18),
        (
            "1.00000000000000011102230246251565404236316680908203125",
            0x3ff0000000000000,
        ),
        (".5e-320", 0x00000000000003f4),
        ("+1.e5", 0x40f86a0000000000),
    ];
    for (text, bits) in cases {
        assert_eq!(read_f64(text).map(f64::to_bits), Some(bits), "{text}");
    }
    assert_eq!(read_f64("1,5"), None);
    assert_eq!(read_f64("1e400"), Some(f64::INFINITY));
}

/// std's elementary functions in the wasm build (Rust's libm there): exact where the
/// result is exactly representable, and otherwise within one unit in the last place of
/// the values printed by Python (glibc).
#[wasm_bindgen_test]
fn std_gives_the_elementary_functions() {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    assert_eq!(0.0f64.sin(), 0.0);
    assert_eq!(0.0f64.cos(), 1.0);
    assert_eq!(1.0f64.asin(), FRAC_PI_2);
    assert_eq!((-1.0f64).acos(), PI);
    assert_eq!(1.0f64.atan2(1.0), FRAC_PI_4);
    assert_eq!((-0.0f64).atan2(-1.0), -PI);
    assert_eq!(1000.0f64.log10(), 3.0);
    assert!(1.5f64.asin().is_nan());
    let ulps = |x: f64, want: f64| (x.to_bits() as i64 - want.to_bits() as i64).abs();
    assert!(ulps(0.5f64.sin(), 0.479425538604203) <= 1);
    assert!(ulps(2.0f64.cos(), -0.4161468365471424) <= 1);
    assert!(ulps((-3.0f64).sin_cos().0, -0.1411200080598672) <= 1);
}
