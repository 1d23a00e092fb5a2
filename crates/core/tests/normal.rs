//! `normal::StandardNormal` against `rand_distr`'s sampler, and its bits.

use proptest::prelude::*;
use rand::distr::Distribution;
use rec_lambda::normal::StandardNormal;
use rec_lambda::run::run_rng;

/// The start of the ziggurat's tail: only a tail draw is larger in magnitude.
const TAIL: f64 = 3.654152885361009;

/// Draws `n` from both samplers, each from its own copy of one stream, and
/// checks each pair: the same bits, but for a tail draw, which may differ in
/// its last bits (its `ln` is `math::ln`, `rand_distr`'s the platform's) and
/// must be on the same side. Both must have taken the same numbers from the
/// stream. Returns the number of tail draws and of those that differed.
fn compare(seed: u64, n: usize) -> Result<(usize, usize), TestCaseError> {
    let (mut ours, mut theirs) = (run_rng(seed, 0, 0), run_rng(seed, 0, 0));
    let (mut tails, mut differed) = (0, 0);
    for i in 0..n {
        let z: f64 = StandardNormal.sample(&mut ours);
        let reference: f64 = rand_distr::StandardNormal.sample(&mut theirs);
        if reference.abs() > TAIL {
            tails += 1;
            differed += usize::from(z.to_bits() != reference.to_bits());
            prop_assert!((z - reference).abs() <= 1e-14 * reference.abs(), "draw {i}: {z} against {reference}");
        } else {
            prop_assert_eq!(z.to_bits(), reference.to_bits(), "draw {}: {} against {}", i, z, reference);
        }
        prop_assert!(ours == theirs, "draw {i} took other numbers from the stream");
    }
    Ok((tails, differed))
}

/// A million draws: every one but the tail's is `rand_distr`'s, bit for bit,
/// and the tail (about 2.6 in 10^4 draws: layer 0, 1 in 256, beyond R) is
/// reached often enough to be checked.
#[test]
fn a_million_draws_are_rand_distr_s() {
    let (tails, differed) = compare(1, 1_000_000).unwrap();
    assert!((150..400).contains(&tails), "{tails} tail draws");
    // The two logarithms agree on almost every argument.
    assert!(differed * 10 < tails, "{differed} of {tails} tail draws differ");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// The same from any seed.
    #[test]
    fn draws_from_any_seed_are_rand_distr_s(seed in any::<u64>()) {
        compare(seed, 20_000)?;
    }
}

/// Draws of seed 1 that leave the rectangles, by index, and their bits: six
/// in a wedge (`exp` decided them) and the first six in the tail (`log` made
/// them). Written down from this sampler on x86-64. Every operation on their
/// path is IEEE 754's, in a fixed order, so every target must give these
/// bits; a change to the sampler, the tables or the stream shows here.
#[test]
fn wedge_and_tail_draws_have_these_bits() {
    const DRAWS: [(usize, u64); 12] = [
        (36, 0xbf6d8bd4d3e788a5),    // wedge −3.6067158500695134e-3
        (126, 0x3ff245792cd6e46b),   // wedge 1.1419612647571522
        (177, 0x3ff39cd1b4c905d7),   // wedge 1.2257859289096495
        (224, 0x400ae580c50799c8),   // wedge 3.3620620148605873
        (329, 0x3fef02f44e4c6a7e),   // wedge 0.9691106347339227
        (515, 0xbfb9f6a9f05539f7),   // wedge −0.1014200412512095
        (7226, 0xc00e8348d33b80ac),  // tail −3.8141037466558227
        (12932, 0x4010913313678532), // tail 4.141796401208284
        (13644, 0x400f67b2ef5f04bb), // tail 3.925634260260805
        (24250, 0xc00db9ff53102dbf), // tail −3.7158190240204187
        (33214, 0x400df0aec627e4f9), // tail 3.742520855038148
        (33615, 0x4010037591d7beba), // tail 4.0033781803064645
    ];
    let mut rng = run_rng(1, 0, 0);
    let draws: Vec<f64> = (0..=DRAWS[DRAWS.len() - 1].0).map(|_| StandardNormal.sample(&mut rng)).collect();
    for (i, bits) in DRAWS {
        assert_eq!(draws[i].to_bits(), bits, "draw {i}: {}, expected {}", draws[i], f64::from_bits(bits));
    }
    // The tail ones are the first of seed 1's tail.
    let first_tails: Vec<usize> = (0..draws.len()).filter(|&i| draws[i].abs() > TAIL).take(6).collect();
    assert_eq!(first_tails, DRAWS[6..].iter().map(|d| d.0).collect::<Vec<_>>());
}
