//! `rec_lambda::math::{exp, cos, ln}` against `tests/data/math-bits.csv`: for each
//! argument of the table, our result's bits (the portability guard: a change
//! of algorithm must regenerate the table on purpose) and the correctly
//! rounded result (from mpmath, `scripts/math-table.py`), which ours must be
//! within 1 ulp of (`cos`: equal to). With `REC_LAMBDA_BLESS_MATH=1` the test
//! rewrites the table's `output` column from the current implementation
//! instead of comparing it (the reference column, and the 1-ulp bound, stay
//! as they are); the goldens' `REC_LAMBDA_BLESS` leaves the table alone, so
//! blessing them never blesses a change here. Property tests: `exp` is
//! monotone and non-negative, `|cos| <= 1`. An ignored test writes the
//! sample of the accuracy figures in `math/mod.rs`.

use std::fs;
use std::path::{Path, PathBuf};

use proptest::prelude::*;
use rec_lambda::math::{cos, exp, ln};

struct Row {
    function: String,
    input: f64,
    /// Our result as recorded; `None` where the column is empty (a fresh table).
    output: Option<u64>,
    reference: f64,
}

fn table_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/math-bits.csv")
}

fn bits(field: &str) -> u64 {
    u64::from_str_radix(field.trim_start_matches("0x"), 16).unwrap_or_else(|e| panic!("bad hex {field:?}: {e}"))
}

fn read_table() -> (String, Vec<Row>) {
    let text = fs::read_to_string(table_path()).expect("tests/data/math-bits.csv is readable");
    let mut lines = text.lines();
    let header = lines.next().expect("a header line").to_string();
    assert_eq!(header, "function,input,output,reference");
    let rows = lines
        .map(|line| {
            let fields: Vec<&str> = line.split(',').collect();
            assert_eq!(fields.len(), 4, "line {line:?}");
            Row {
                function: fields[0].to_string(),
                input: f64::from_bits(bits(fields[1])),
                output: (!fields[2].is_empty()).then(|| bits(fields[2])),
                reference: f64::from_bits(bits(fields[3])),
            }
        })
        .collect();
    (header, rows)
}

fn evaluate(function: &str, x: f64) -> f64 {
    match function {
        "exp" => exp(x),
        "cos" => cos(x),
        "ln" => ln(x),
        other => panic!("unknown function {other:?} in the table"),
    }
}

/// The position of `x` among the doubles in increasing order, ±0 both at 0;
/// neighbouring doubles (the largest finite and infinity included) differ by 1.
fn order(x: f64) -> i64 {
    let b = x.to_bits() as i64;
    if b < 0 { -(b & i64::MAX) } else { b }
}

/// How many doubles apart `got` is from `want` (0 for two NaNs).
fn steps_apart(got: f64, want: f64) -> u64 {
    if got.is_nan() || want.is_nan() {
        return if got.is_nan() && want.is_nan() { 0 } else { u64::MAX };
    }
    order(got).abs_diff(order(want))
}

fn hex(x: f64) -> String {
    format!("{:#018x}", x.to_bits())
}

#[test]
fn table_bits_and_accuracy() {
    let (header, rows) = read_table();
    assert!(rows.len() > 500, "the table has only {} rows", rows.len());
    let bless = std::env::var_os("REC_LAMBDA_BLESS_MATH").is_some();
    let mut failures = Vec::new();
    let mut blessed = vec![header];
    for row in &rows {
        let got = evaluate(&row.function, row.input);
        let what = format!("{}({:e} = {})", row.function, row.input, hex(row.input));
        if steps_apart(got, row.reference) > 1 {
            failures.push(format!(
                "{what} = {got:e} ({}), more than 1 ulp from {:e} ({})",
                hex(got),
                row.reference,
                hex(row.reference)
            ));
        }
        if bless {
            // NaN results are written as the table's one NaN: their sign and
            // payload are not portable (x86 and ARM differ), so they are not compared.
            let out = if got.is_nan() { f64::NAN } else { got };
            blessed.push(format!("{},{},{},{}", row.function, hex(row.input), hex(out), hex(row.reference)));
            continue;
        }
        match row.output {
            None => failures.push(format!("{what}: no recorded output; fill the column with REC_LAMBDA_BLESS_MATH=1")),
            Some(want) => {
                let want = f64::from_bits(want);
                let same = if want.is_nan() { got.is_nan() } else { got.to_bits() == want.to_bits() };
                if !same {
                    failures.push(format!("{what} = {got:e} ({}), the table says {want:e} ({})", hex(got), hex(want)));
                }
            }
        }
    }
    if bless {
        fs::write(table_path(), blessed.join("\n") + "\n").expect("the table is writable");
    }
    assert!(failures.is_empty(), "{} of {} rows fail:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn cos_is_correctly_rounded_on_the_table() {
    let (_, rows) = read_table();
    let wrong: Vec<String> = rows
        .iter()
        .filter(|row| row.function == "cos")
        .filter(|row| steps_apart(cos(row.input), row.reference) != 0)
        .map(|row| format!("cos({:e}) = {:e}, correctly rounded {:e}", row.input, cos(row.input), row.reference))
        .collect();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn table_covers_the_edges() {
    let (_, rows) = read_table();
    let has = |function: &str, pred: &dyn Fn(&Row) -> bool| rows.iter().any(|r| r.function == function && pred(r));
    for function in ["exp", "cos", "ln"] {
        assert!(has(function, &|r| r.input.is_nan()), "{function}: NaN");
        assert!(has(function, &|r| r.input == f64::INFINITY), "{function}: +inf");
        assert!(has(function, &|r| r.input == f64::NEG_INFINITY), "{function}: -inf");
        assert!(has(function, &|r| r.input.to_bits() == 0), "{function}: +0");
        assert!(has(function, &|r| r.input.to_bits() == (-0.0f64).to_bits()), "{function}: -0");
    }
    assert!(has("exp", &|r| r.reference.is_finite() && r.reference > 1.79e308), "exp: the largest finite result");
    assert!(has("exp", &|r| r.input < 709.8 && r.reference == f64::INFINITY), "exp: the first overflow");
    assert!(has("exp", &|r| r.reference > 0.0 && r.reference < f64::MIN_POSITIVE), "exp: subnormal results");
    assert!(has("exp", &|r| r.reference.to_bits() == 1), "exp: the smallest subnormal result");
    assert!(has("exp", &|r| r.input > -745.2 && r.reference == 0.0), "exp: the first underflow to 0");
    assert!(has("ln", &|r| r.input > 0.0 && r.input < f64::MIN_POSITIVE), "ln: subnormal arguments");
    assert!(has("ln", &|r| r.input < 0.0 && r.input.is_finite()), "ln: negative arguments");
    assert!(has("ln", &|r| r.input == std::f64::consts::FRAC_1_SQRT_2), "ln: the reduction's edge");
    assert!(has("cos", &|r| r.input == 1e22), "cos(1e22)");
    assert!(has("cos", &|r| r.input == 1e300), "cos(1e300)");
    assert!(has("cos", &|r| r.input.abs() > 1.0 && r.reference.abs() < 1e-15), "cos near a multiple of pi/2");
}

#[test]
fn special_values() {
    assert_eq!(exp(0.0).to_bits(), 1.0f64.to_bits());
    assert_eq!(exp(-0.0).to_bits(), 1.0f64.to_bits());
    assert_eq!(exp(f64::INFINITY), f64::INFINITY);
    assert_eq!(exp(f64::NEG_INFINITY).to_bits(), 0.0f64.to_bits());
    assert!(exp(f64::NAN).is_nan());
    // The largest x with a finite e^x (1.797693134862273e308), and the next one.
    assert_eq!(exp(709.782712893384).to_bits(), 0x7fef_ffff_ffff_ff2a);
    assert_eq!(exp(709.782712893384f64.next_up()), f64::INFINITY);
    assert_eq!(exp(-745.1332191019411).to_bits(), 1); // 2^-1074
    assert_eq!(exp((-745.1332191019411f64).next_down()).to_bits(), 0.0f64.to_bits());
    assert_eq!(cos(0.0).to_bits(), 1.0f64.to_bits());
    assert_eq!(cos(-0.0).to_bits(), 1.0f64.to_bits());
    assert!(cos(f64::NAN).is_nan());
    assert!(cos(f64::INFINITY).is_nan());
    assert!(cos(f64::NEG_INFINITY).is_nan());
}

#[test]
fn ln_special_values() {
    assert_eq!(ln(1.0).to_bits(), 0.0f64.to_bits()); // +0, not −0
    assert_eq!(ln(0.0), f64::NEG_INFINITY);
    assert_eq!(ln(-0.0), f64::NEG_INFINITY);
    assert_eq!(ln(f64::INFINITY), f64::INFINITY);
    for x in [-1.0, -5e-324, f64::NEG_INFINITY, f64::NAN] {
        assert!(ln(x).is_nan(), "ln({x})");
    }
    // 2^-1074 (scaled up by 2^54 first): −744.4400719213812; the largest
    // double: 709.782712893384; 1/√2, the reduction's edge: −ln2/2.
    assert_eq!(ln(5e-324).to_bits(), 0xc087_4385_446d_71c3);
    assert_eq!(ln(f64::MAX).to_bits(), 0x4086_2e42_fefa_39ef);
    assert_eq!(ln(std::f64::consts::FRAC_1_SQRT_2).to_bits(), 0xbfd6_2e42_fefa_39ee);
    // ln 2 and ln ½ are ±ln 2 to the bit.
    assert_eq!(ln(2.0), std::f64::consts::LN_2);
    assert_eq!(ln(0.5), -std::f64::consts::LN_2);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn exp_is_monotone(a in -760.0f64..720.0, b in -760.0f64..720.0) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        prop_assert!(exp(lo) <= exp(hi), "exp({lo:e}) = {:e} > exp({hi:e}) = {:e}", exp(lo), exp(hi));
    }

    #[test]
    fn exp_is_monotone_between_neighbours(a in -760.0f64..720.0, steps in 1u32..64) {
        let mut b = a;
        for _ in 0..steps {
            b = b.next_up();
        }
        prop_assert!(exp(a) <= exp(b), "exp({a:e}) = {:e} > exp({b:e}) = {:e}", exp(a), exp(b));
    }

    #[test]
    fn exp_of_finite_is_in_range(
        x in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO
    ) {
        let y = exp(x);
        // (0, inf] down to the underflow threshold; 0 below it (e^x < 2^-1075).
        if x >= -745.1332191019411 {
            prop_assert!(y > 0.0, "exp({x:e}) = {y:e}");
        } else {
            prop_assert_eq!(y.to_bits(), 0.0f64.to_bits(), "exp({:e})", x);
        }
        prop_assert!(!y.is_nan());
    }

    #[test]
    fn exp_of_small_arguments_is_in_range(x in -746.0f64..710.0) {
        let y = exp(x);
        prop_assert!(y >= 0.0 && !y.is_nan(), "exp({x:e}) = {y:e}");
        prop_assert_eq!(y > 0.0, x >= -745.1332191019411, "exp({:e}) = {:e}", x, y);
    }

    #[test]
    fn cos_is_bounded_and_even(x in proptest::num::f64::ANY) {
        let y = cos(x);
        prop_assert_eq!(y.is_nan(), !x.is_finite(), "cos({:e}) = {:e}", x, y);
        if x.is_finite() {
            prop_assert!(y.abs() <= 1.0, "cos({x:e}) = {y:e}");
            prop_assert_eq!(cos(-x).to_bits(), y.to_bits(), "cos(-{:e})", x);
        }
    }

    #[test]
    fn cos_is_bounded_on_the_car_range(x in -3.6f64..1.8) {
        let y = cos(x);
        prop_assert!(y.abs() <= 1.0, "cos({x:e}) = {y:e}");
    }
}

/// The arguments of the accuracy figures in `math/mod.rs`'s documentation, with
/// our results and the platform's (`f64::exp`, `f64::cos`): run
/// `REC_LAMBDA_MATH_DUMP=/tmp/math.bin cargo test -p rec-lambda --release --test math -- --ignored dump`
/// then `python3 scripts/math-table.py accuracy /tmp/math.bin` (a few minutes).
/// Records of four little-endian u64: the sample's index, then the bits of x,
/// ours and the platform's result.
#[test]
#[ignore = "writes the accuracy sample for scripts/math-table.py"]
fn dump_accuracy_sample() {
    let path = std::env::var_os("REC_LAMBDA_MATH_DUMP").expect("REC_LAMBDA_MATH_DUMP names the output file");
    // SplitMix64: a fixed, documented stream, independent of the rand crates.
    let mut state = 20_261_217u64;
    let mut next = move || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut bytes = Vec::new();
    let mut push = |sample: u64, x: f64, ours: f64, platform: f64| {
        for v in [sample, x.to_bits(), ours.to_bits(), platform.to_bits()] {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
    };
    // (sample, count, whether exp (else cos), the argument from two uniforms)
    type Draw = fn(f64, f64) -> f64;
    /// ±2^e (1 + s'), e uniform in [lo, hi), s' the fraction of 2s (sign from s < 1/2).
    fn log_magnitude(lo: i32, hi: i32, u: f64, s: f64) -> f64 {
        let e = lo + (f64::from(hi - lo) * u) as i32;
        let (negative, fraction) = if s < 0.5 { (true, 2.0 * s) } else { (false, 2.0 * s - 1.0) };
        let m = (1.0 + fraction) * f64::from_bits(((1023 + e) as u64) << 52);
        if negative { -m } else { m }
    }
    let samples: [(u64, usize, bool, Draw); 8] = [
        (0, 1_000_000, true, |u, _| -50.0 + 50.0 * u),
        (1, 1_000_000, true, |u, _| -5.0 + 10.0 * u),
        (2, 500_000, true, |u, _| -708.4 + (709.78 + 708.4) * u),
        (3, 200_000, true, |u, _| -745.14 + (745.14 - 708.39) * u),
        (4, 200_000, true, |u, s| log_magnitude(-60, 0, u, s)),
        (5, 1_000_000, false, |u, _| 3.0 * (-1.2 + 1.8 * u)),
        (6, 200_000, false, |u, s| log_magnitude(-30, 20, u, s)),
        (7, 100_000, false, |u, s| log_magnitude(20, 1023, u, s)),
    ];
    for (sample, count, is_exp, draw) in samples {
        for _ in 0..count {
            let (u, s) = (unit(), unit());
            let x = draw(u, s);
            if is_exp { push(sample, x, exp(x), x.exp()) } else { push(sample, x, cos(x), x.cos()) }
        }
    }
    fs::write(path, bytes).expect("the dump is writable");
}
