//! `read_f64` against std's `f64::from_str` (the oracle), bit for bit: hand-picked
//! cases, every way Rust prints random doubles, random digit strings over the whole
//! exponent range, and exact halfway points between neighbouring doubles (written out
//! by decimal long division, independently of the code under test) with their nearest
//! neighbours one digit above and below.

use super::read_f64;
use crate::synth::Rng;

fn same(text: &str) {
    let ours = read_f64(text);
    let std = text.parse::<f64>().ok();
    let agree = match (ours, std) {
        (Some(a), Some(b)) => a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
        (None, None) => true,
        _ => false,
    };
    assert!(agree, "{text:?}: ours {ours:?}, std {std:?}");
}

#[test]
fn hand_picked_cases_agree_with_std() {
    for t in [
        "0",
        "-0",
        "+0",
        "00",
        "0.0",
        ".0",
        "0.",
        ".",
        "",
        "-",
        "+",
        "e5",
        "1e",
        "1e+",
        "1e-",
        "1.5",
        "-1.5",
        "1.",
        ".5",
        "1e5",
        "1E5",
        "1e+5",
        "1e-5",
        "1.5e3",
        "1.5E-3",
        " 1",
        "1 ",
        "1,5",
        "1..5",
        "1.5.",
        "1e5.5",
        "--1",
        "+-1",
        "0x10",
        "1_000",
        "inf",
        "-inf",
        "+inf",
        "INF",
        "Infinity",
        "-infinity",
        "infinit",
        "nan",
        "NaN",
        "-nan",
        "NAN",
        "naan",
        "0.1",
        "0.2",
        "0.3",
        "0.30000000000000004",
        "123456789012345678901234567890",
        "9007199254740992",
        "9007199254740993",
        "9007199254740994",
        "9007199254740995",
        "18014398509481993",
        "1.7976931348623157e308",
        "1.7976931348623158e308",
        "1.7976931348623159e308",
        "1.797693134862315807e308",
        "1.797693134862315808e308",
        "2.2250738585072011e-308",
        "2.2250738585072012e-308",
        "2.2250738585072014e-308",
        "4.9406564584124654e-324",
        "2.4703282292062327e-324",
        "2.4703282292062328e-324",
        "2.47032822920623272e-324",
        "3e-324",
        "1e-400",
        "1e400",
        "-1e400",
        "1e-325",
        "7.4109846876186982e-324",
        "1e23",
        "8.589973e9",
        "5e-324",
        "0.000001",
        "1e-7",
        "2564123.4567",
        "-0.0201784",
        "179.99999999999997",
        "1e1000000000000",
        "1e-1000000000000",
        "0.000000000000000000000000000000000000000000000000001e51",
        "100000000000000000000000000000000000000000000000000e-50",
    ] {
        same(t);
    }
    // Many digits: a halfway point of 1 and its successor written out, then nudged.
    let mid = "1.00000000000000011102230246251565404236316680908203125";
    same(mid);
    same(&format!("{mid}0000000000000000000000000000000000001"));
    same("1.00000000000000011102230246251565404236316680908203124999999999");
    same(&format!("{}1", "0.".to_string() + &"0".repeat(800)));
    same(&format!("1{}e-900", "0".repeat(900)));
    same(&format!("{}e-1000", "9".repeat(1000)));
}

#[test]
fn every_printing_of_random_doubles_reads_back_as_std_reads_it() {
    let mut rng = Rng::new(1);
    for _ in 0..30_000 {
        let x = f64::from_bits(rng.next_u64());
        if !x.is_finite() {
            continue;
        }
        for t in [
            format!("{x}"),
            format!("{x:e}"),
            format!("{x:.16e}"),
            format!("{x:.25e}"),
            format!("{x:.3e}"),
            format!("{:.6}", x.abs().min(1e30)),
        ] {
            same(&t);
        }
    }
}

#[test]
fn random_digit_strings_over_the_exponent_range_agree_with_std() {
    let mut rng = Rng::new(2);
    for _ in 0..60_000 {
        let len = 1 + (rng.next_u64() % 40) as usize;
        let mut s: String = (0..len)
            .map(|_| char::from(b'0' + (rng.next_u64() % 10) as u8))
            .collect();
        if rng.next_u64().is_multiple_of(2) {
            let at = (rng.next_u64() as usize) % (len + 1);
            s.insert(at, '.');
        }
        let e = (rng.next_u64() % 800) as i64 - 400;
        same(&format!("{s}e{e}"));
        same(&s);
    }
}

/// The exact decimal text of `m · 2^q`, by doubling or halving a digit string.
fn exact_decimal(m: u64, q: i32) -> String {
    // Digits most significant first; `point` digits are before the decimal point.
    let mut digits: Vec<u8> = m.to_string().bytes().map(|b| b - b'0').collect();
    let mut point = digits.len();
    for _ in 0..q.max(0) {
        let mut carry = 0;
        for d in digits.iter_mut().rev() {
            let v = *d * 2 + carry;
            *d = v % 10;
            carry = v / 10;
        }
        if carry > 0 {
            digits.insert(0, carry);
            point += 1;
        }
    }
    for _ in 0..(-q).max(0) {
        let mut rem = 0;
        for d in digits.iter_mut() {
            let v = rem * 10 + *d;
            *d = v / 2;
            rem = v % 2;
        }
        if rem > 0 {
            digits.push(5);
        }
    }
    let text: String = digits.iter().map(|d| char::from(b'0' + d)).collect();
    let (int, frac) = text.split_at(point);
    format!("{int}.{frac}0")
}

#[test]
fn halfway_points_and_their_neighbours_agree_with_std() {
    let mut rng = Rng::new(3);
    let mut checked = 0;
    while checked < 3_000 {
        // Random doubles over the whole range, subnormals included; the exponent is
        // drawn uniformly so that both ends are well represented.
        let exp = rng.next_u64() % 2046;
        let bits = exp << 52 | (rng.next_u64() & ((1 << 52) - 1));
        let x = f64::from_bits(bits);
        if !x.is_finite() || x == f64::MAX {
            continue;
        }
        let (m, q) = super::exact::parts(x);
        // (x + next)/2 = (2m + 1) · 2^(q − 1) when both share the exponent q.
        let (mn, qn) = super::exact::parts(super::exact::next_up(x));
        if qn != q {
            continue;
        }
        debug_assert_eq!(mn, m + 1);
        let mid = exact_decimal(2 * m + 1, (q - 1) as i32);
        same(&mid);
        same(&format!("{mid}000001"));
        // Just below: the last nonzero digit lowered, nines after it (when the midpoint
        // has a fraction: an integer midpoint ends in its point here).
        let trimmed = mid.trim_end_matches('0');
        if let Some(last @ b'1'..=b'9') = trimmed.bytes().last() {
            let below = format!(
                "{}{}999999",
                &trimmed[..trimmed.len() - 1],
                (last - 1) as char
            );
            same(&below);
        }
        checked += 1;
    }
}

#[test]
fn the_estimate_is_a_few_units_off_at_most() {
    // `correct` allows 64 steps; the estimate must stay far inside that.
    let mut rng = Rng::new(4);
    for _ in 0..30_000 {
        let x = f64::from_bits(rng.next_u64() & !(1 << 63));
        if !x.is_finite() || x == 0.0 {
            continue;
        }
        let text = format!("{x:.30e}");
        let d = super::scan(text.as_bytes()).unwrap();
        let z = super::exact::estimate(&d);
        let ulps = (z.to_bits() as i64 - x.to_bits() as i64).abs();
        assert!(ulps <= 8, "{text}: estimate {z:e} is {ulps} units off");
    }
}
