//! Counter-based noise on ChaCha8 (fractal.md section 7, Decision 3).
//!
//! The noise of key k (a point's lattice index) is a pure function of (seed, stream, k):
//!
//! * the ChaCha8 key is the seed's 4 little-endian bytes followed by 28 zero bytes
//!   (`rand_chacha::ChaCha8Rng::from_seed`), the 64-bit stream id selects the generator type
//!   ([`MDTG`], [`DIAMOND_SQUARE`]), so the two types never share numbers;
//! * `w` is the 64-bit keystream word at position k, i.e. 32-bit words 2k (low half) and 2k+1
//!   (high half) of ChaCha8 block k/8 (`set_word_pos(2k)` then `next_u64`);
//! * `u = (w >> 11)·2^-53` is uniform on [0, 1) in steps of 2^-53, and the noise is `u - 0.5`,
//!   uniform on [-1/2, 1/2) (Decision 4: uniform, like Demidov's `Rand - 0.5`). Both steps are
//!   exact in f64.
//!
//! The numbers are drawn through `rand`'s API: `u` is `rng.random::<f64>()`, the
//! `StandardUniform` distribution, which is specified as exactly that multiply of the top 53
//! bits of one `next_u64` (a test pins it to the formula above and to the published ChaCha8
//! keystream, so a change of `rand`'s distribution would fail it instead of changing every
//! mountain). `rand_chacha` gives the generator, `rand` the distribution.
//!
//! ChaCha is a counter-mode cipher, so the value depends on k alone, never on traversal order.
//! Because every generator needs the noise of (nearly) every key 0..len, it is cheapest to read
//! the keystream sequentially, which evaluates the same function for all keys at a few
//! nanoseconds each with ChaCha8's SIMD backend ([`fill`]); [`at`] evaluates one key (tests check the two agree).
//! ChaCha8Rng's output is specified by the cipher, unlike `StdRng`'s (section 7.2).

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Stream of FractMountain type 0 (MDTG on the triangle grid).
pub(crate) const MDTG: u64 = 0;
/// Stream of FractMountain type 1 (diamond-square).
pub(crate) const DIAMOND_SQUARE: u64 = 1;

fn generator(seed: i32, stream: u64) -> ChaCha8Rng {
    let mut key = [0u8; 32];
    key[..4].copy_from_slice(&seed.to_le_bytes());
    let mut rng = ChaCha8Rng::from_seed(key);
    rng.set_stream(stream);
    rng
}

/// The next noise value: uniform on [0, 1) (`StandardUniform`), centred.
#[inline]
fn centred(rng: &mut ChaCha8Rng) -> f64 {
    rng.random::<f64>() - 0.5
}

/// The noise of keys 0..len, in key order: `fill(s, t, len)[k] == at(s, t, k)`.
pub(crate) fn fill(seed: i32, stream: u64, len: usize) -> Vec<f64> {
    let mut rng = generator(seed, stream);
    let mut out = Vec::with_capacity(len);
    out.extend((0..len).map(|_| centred(&mut rng)));
    out
}

/// The noise of one key; slow (a ChaCha block per call), for tests and reference code.
#[cfg(test)]
pub(crate) fn at(seed: i32, stream: u64, key: u64) -> f64 {
    let mut rng = generator(seed, stream);
    rng.set_word_pos(u128::from(key) * 2);
    centred(&mut rng)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bulk_equals_per_key_evaluation_in_any_order() {
        let bulk = fill(-17, MDTG, 1000);
        // Visit keys in a scrambled order (a permutation since 389 is prime to 1000).
        for i in 0..1000u64 {
            let k = (i * 389 + 11) % 1000;
            assert_eq!(bulk[k as usize].to_bits(), at(-17, MDTG, k).to_bits());
        }
        // Far keys, as a large lattice uses them.
        let far = fill(3, DIAMOND_SQUARE, 70_001);
        assert_eq!(far[70_000], at(3, DIAMOND_SQUARE, 70_000));
    }

    #[test]
    fn range_mean_and_independence_of_seed_and_stream() {
        let a = fill(0, MDTG, 20_000);
        assert!(a.iter().all(|&u| (-0.5..0.5).contains(&u)));
        let mean = a.iter().sum::<f64>() / a.len() as f64;
        let var = a.iter().map(|u| (u - mean) * (u - mean)).sum::<f64>() / a.len() as f64;
        // Uniform on [-1/2, 1/2): mean 0 (sd of the mean 0.002), variance 1/12.
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0 / 12.0).abs() < 0.003, "{var}");
        assert_ne!(a[..8], fill(1, MDTG, 8)[..]);
        assert_ne!(a[..8], fill(0, DIAMOND_SQUARE, 8)[..]);
        assert_ne!(fill(-1, MDTG, 8), fill(1, MDTG, 8));
    }

    #[test]
    fn is_the_published_chacha8_keystream() {
        // Seed 0, stream 0 is ChaCha8 with an all-zero key and nonce. The published test vector
        // (draft-strombergson-chacha-test-vectors, TC1, 8 rounds, 256-bit key) starts with the
        // bytes 3e 00 ef 2f 89 5f 40 d6 7f 5b b8 e8, i.e. the little-endian words below.
        let w0: u64 = 0xd640_5f89_2fef_003e;
        // The documented formula, by hand: what `StandardUniform` must keep giving.
        let u0 = (w0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        assert_eq!(fill(0, MDTG, 1)[0].to_bits(), u0.to_bits());
        use rand::Rng;
        let mut rng = generator(0, MDTG);
        assert_eq!(rng.next_u32(), 0x2fef_003e);
        assert_eq!(rng.next_u32(), 0xd640_5f89);
        assert_eq!(rng.next_u32(), 0xe8b8_5b7f);
    }
}
