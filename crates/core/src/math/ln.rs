//! [`ln`]: FreeBSD's `e_log.c`, operation for operation.

/// ln2 in two parts: `k * LN_LN2_HI` is exact for |k| < 2000.
const LN_LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN_LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// The Remez polynomial `R(z) ~ LG1 s^2 + ... + LG7 s^14` of `e_log.c`.
const LN_LG1: f64 = f64::from_bits(0x3fe5_5555_5555_5593);
const LN_LG2: f64 = f64::from_bits(0x3fd9_9999_9997_fa04);
const LN_LG3: f64 = f64::from_bits(0x3fd2_4924_9422_9359);
const LN_LG4: f64 = f64::from_bits(0x3fcc_71c5_1d8e_78af);
const LN_LG5: f64 = f64::from_bits(0x3fc7_4664_96cb_03de);
const LN_LG6: f64 = f64::from_bits(0x3fc3_9a09_d078_c69f);
const LN_LG7: f64 = f64::from_bits(0x3fc2_f112_df3e_5244);

/// The natural logarithm, within 1 ulp of the exact value, with the same
/// bits on every target. It is the normal sampler's tail (see
/// [`normal`](crate::normal)), so it is off the hot path.
///
/// The algorithm is FreeBSD's `e_log.c` (Sun's fdlibm, also the `libm`
/// crate's `log`), operation for operation. Special values: `ln(±0)` = −∞,
/// `ln(x < 0)` and `ln(NaN)` are NaN, `ln(+∞)` = +∞, `ln(1)` = +0.
///
/// ```
/// use rec_lambda::math::ln;
/// assert_eq!(ln(1.0), 0.0);
/// assert_eq!(ln(2.0), std::f64::consts::LN_2);
/// assert_eq!(ln(0.0), f64::NEG_INFINITY);
/// assert!(ln(-1.0).is_nan());
/// ```
pub fn ln(x: f64) -> f64 {
    let mut x = x;
    let mut bits = x.to_bits();
    let mut high = (bits >> 32) as u32;
    let mut k: i32 = 0;
    if high < 0x0010_0000 || high >> 31 != 0 {
        // x < 2^-1022 or negative.
        if bits << 1 == 0 {
            return f64::NEG_INFINITY; // ±0
        }
        if high >> 31 != 0 {
            return f64::NAN; // x < 0
        }
        // Subnormal: scale up by 2^54.
        k -= 54;
        x *= f64::from_bits(0x4350_0000_0000_0000);
        bits = x.to_bits();
        high = (bits >> 32) as u32;
    } else if high >= 0x7ff0_0000 {
        return x; // +∞ or NaN
    } else if high == 0x3ff0_0000 && bits << 32 == 0 {
        return 0.0;
    }
    // x = 2^k (1 + f), sqrt(2)/2 < 1 + f < sqrt(2).
    high += 0x3ff0_0000 - 0x3fe6_a09e;
    k += (high >> 20) as i32 - 0x3ff;
    high = (high & 0x000f_ffff) + 0x3fe6_a09e;
    let x = f64::from_bits((u64::from(high) << 32) | (bits & 0xffff_ffff));
    // ln(1 + f) = f − s (f − R) with s = f/(2 + f), evaluated as e_log.c does.
    let f = x - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LN_LG2 + w * (LN_LG4 + w * LN_LG6));
    let t2 = z * (LN_LG1 + w * (LN_LG3 + w * (LN_LG5 + w * LN_LG7)));
    let r = t2 + t1;
    let dk = f64::from(k);
    s * (hfsq + r) + dk * LN_LN2_LO - hfsq + f + dk * LN_LN2_HI
}
