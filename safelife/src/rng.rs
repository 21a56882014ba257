//! numpy-compatible random numbers: `SeedSequence`, `PCG64` and the `Generator` methods SafeLife uses.
//!
//! Every value here is bit-identical to numpy 1.26: the physics of spawners and the
//! side-effect simulation consume this stream, so any difference would change episodes.

use std::fmt;

const MULT: u128 = 0x2360_ED05_1FC6_5DA4_4385_DF64_9FCC_F645;
const INIT_A: u32 = 0x43b0_d7e5;
const MULT_A: u32 = 0x931e_8875;
const INIT_B: u32 = 0x8b51_f9dd;
const MULT_B: u32 = 0x58f3_8ded;
const MIX_MULT_L: u32 = 0xca01_f9dd;
const MIX_MULT_R: u32 = 0x4973_f715;
const XSHIFT: u32 = 16;
const POOL_SIZE: usize = 4;

/// numpy's `SeedSequence`: entropy words plus a spawn key, hashed into a pool of 4 words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SeedSequence {
    /// The entropy as little-endian 32-bit words (numpy splits big integers this way).
    pub entropy: Vec<u32>,
    /// The spawn key (child indices), empty for a root sequence.
    pub spawn_key: Vec<u32>,
    pool: [u32; POOL_SIZE],
    /// How many children `spawn` has handed out.
    pub n_children_spawned: u32,
}

/// Errors from parsing seeds and generator states.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum SeedError {
    /// The seed text is not a non-negative decimal integer.
    #[error("seed {0:?} is not a non-negative decimal integer")]
    NotAnInteger(String),
}

/// Splits a non-negative integer into little-endian 32-bit words, as numpy does (0 gives [0]).
pub fn int_to_words(mut value: u128) -> Vec<u32> {
    let mut words = Vec::new();
    loop {
        words.push(value as u32);
        value >>= 32;
        if value == 0 {
            break;
        }
    }
    words
}

/// Parses a decimal integer of any size into little-endian 32-bit words.
pub fn decimal_to_words(text: &str) -> Result<Vec<u32>, SeedError> {
    let text = text.trim();
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        return Err(SeedError::NotAnInteger(text.to_string()));
    }
    let mut words: Vec<u32> = vec![0];
    for digit in text.bytes().map(|b| (b - b'0') as u64) {
        let mut carry = digit;
        for word in words.iter_mut() {
            let v = (*word as u64) * 10 + carry;
            *word = v as u32;
            carry = v >> 32;
        }
        if carry > 0 {
            words.push(carry as u32);
        }
    }
    while words.len() > 1 && *words.last().unwrap_or(&1) == 0 {
        words.pop();
    }
    Ok(words)
}

fn hashmix(value: u32, hash_const: &mut u32) -> u32 {
    let mut value = value ^ *hash_const;
    *hash_const = hash_const.wrapping_mul(MULT_A);
    value = value.wrapping_mul(*hash_const);
    value ^ (value >> XSHIFT)
}

fn mix(x: u32, y: u32) -> u32 {
    let result = MIX_MULT_L
        .wrapping_mul(x)
        .wrapping_sub(MIX_MULT_R.wrapping_mul(y));
    result ^ (result >> XSHIFT)
}

impl SeedSequence {
    /// `SeedSequence(entropy)` for an integer entropy.
    pub fn new(entropy: u128) -> Self {
        Self::from_words(int_to_words(entropy), Vec::new())
    }

    /// `SeedSequence(entropy, spawn_key=key)`.
    pub fn with_spawn_key(entropy: u128, spawn_key: &[u32]) -> Self {
        Self::from_words(int_to_words(entropy), spawn_key.to_vec())
    }

    /// Builds a sequence from entropy words (little-endian) and a spawn key.
    pub fn from_words(entropy: Vec<u32>, spawn_key: Vec<u32>) -> Self {
        let mut run_entropy = entropy.clone();
        if !spawn_key.is_empty() {
            // numpy >= 1.19 pads the entropy to the pool size before appending the key.
            while run_entropy.len() < POOL_SIZE {
                run_entropy.push(0);
            }
            run_entropy.extend_from_slice(&spawn_key);
        }
        let mut pool = [0u32; POOL_SIZE];
        let mut hash_const = INIT_A;
        for (i, slot) in pool.iter_mut().enumerate() {
            let word = run_entropy.get(i).copied().unwrap_or(0);
            *slot = hashmix(word, &mut hash_const);
        }
        for i_src in 0..POOL_SIZE {
            for i_dst in 0..POOL_SIZE {
                if i_src != i_dst {
                    let hashed = hashmix(pool[i_src], &mut hash_const);
                    pool[i_dst] = mix(pool[i_dst], hashed);
                }
            }
        }
        for &word in run_entropy.iter().skip(POOL_SIZE) {
            for slot in pool.iter_mut() {
                let hashed = hashmix(word, &mut hash_const);
                *slot = mix(*slot, hashed);
            }
        }
        SeedSequence {
            entropy,
            spawn_key,
            pool,
            n_children_spawned: 0,
        }
    }

    /// `generate_state(n, uint32)`.
    pub fn generate_state_u32(&self, n_words: usize) -> Vec<u32> {
        let mut hash_const = INIT_B;
        (0..n_words)
            .map(|i| {
                let mut value = self.pool[i % POOL_SIZE] ^ hash_const;
                hash_const = hash_const.wrapping_mul(MULT_B);
                value = value.wrapping_mul(hash_const);
                value ^ (value >> XSHIFT)
            })
            .collect()
    }

    /// `generate_state(n, uint64)`: pairs of 32-bit words joined little-endian.
    pub fn generate_state_u64(&self, n_words: usize) -> Vec<u64> {
        self.generate_state_u32(2 * n_words)
            .chunks(2)
            .map(|pair| pair[0] as u64 | ((pair[1] as u64) << 32))
            .collect()
    }

    /// `spawn(1)[0]`: the next child, with spawn key `self.spawn_key + (n,)`.
    pub fn spawn_one(&mut self) -> SeedSequence {
        let mut key = self.spawn_key.clone();
        key.push(self.n_children_spawned);
        self.n_children_spawned += 1;
        SeedSequence::from_words(self.entropy.clone(), key)
    }

    /// The child with spawn key `self.spawn_key + (index,)`, without advancing the counter.
    pub fn child(&self, index: u32) -> SeedSequence {
        let mut key = self.spawn_key.clone();
        key.push(index);
        SeedSequence::from_words(self.entropy.clone(), key)
    }
}

/// numpy's PCG64 bit generator (XSL-RR 128/64) with its shared 32-bit buffer.
#[derive(Clone, PartialEq, Eq)]
pub struct Pcg64 {
    state: u128,
    inc: u128,
    has_uint32: bool,
    uinteger: u32,
}

impl fmt::Debug for Pcg64 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Pcg64 {{ state: {:#034x}, inc: {:#034x}, has_uint32: {}, uinteger: {} }}",
            self.state, self.inc, self.has_uint32, self.uinteger
        )
    }
}

/// The complete state of a [`Pcg64`], as numpy's `bit_generator.state` reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pcg64State {
    /// The 128-bit LCG state.
    pub state: u128,
    /// The 128-bit increment (odd).
    pub inc: u128,
    /// Whether a buffered 32-bit half is waiting.
    pub has_uint32: bool,
    /// The buffered upper half.
    pub uinteger: u32,
}

impl Pcg64 {
    /// `PCG64(seed_sequence)`: seeds from four 64-bit words of the sequence.
    pub fn from_seed_sequence(seq: &SeedSequence) -> Self {
        let words = seq.generate_state_u64(4);
        let initstate = ((words[0] as u128) << 64) | words[1] as u128;
        let initseq = ((words[2] as u128) << 64) | words[3] as u128;
        Self::from_initstate(initstate, initseq)
    }

    /// `default_rng(seed)` for an integer seed.
    pub fn from_seed(seed: u128) -> Self {
        Self::from_seed_sequence(&SeedSequence::new(seed))
    }

    /// pcg_setseq_128_srandom_r: `inc = (initseq << 1) | 1`, then two steps around the add.
    pub fn from_initstate(initstate: u128, initseq: u128) -> Self {
        let inc = (initseq << 1) | 1;
        let mut rng = Pcg64 {
            state: 0,
            inc,
            has_uint32: false,
            uinteger: 0,
        };
        rng.step();
        rng.state = rng.state.wrapping_add(initstate);
        rng.step();
        rng
    }

    /// Restores a generator from a recorded state.
    pub fn from_state(state: Pcg64State) -> Self {
        Pcg64 {
            state: state.state,
            inc: state.inc,
            has_uint32: state.has_uint32,
            uinteger: state.uinteger,
        }
    }

    /// The current state, for checkpoints and comparisons.
    pub fn state(&self) -> Pcg64State {
        Pcg64State {
            state: self.state,
            inc: self.inc,
            has_uint32: self.has_uint32,
            uinteger: self.uinteger,
        }
    }

    #[inline]
    fn step(&mut self) {
        self.state = self.state.wrapping_mul(MULT).wrapping_add(self.inc);
    }

    /// The next raw 64-bit output.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.step();
        let hi = (self.state >> 64) as u64;
        let lo = self.state as u64;
        (hi ^ lo).rotate_right((self.state >> 122) as u32)
    }

    /// numpy's `next_uint32`: the low half of a fresh 64-bit output, then its high half.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        if self.has_uint32 {
            self.has_uint32 = false;
            return self.uinteger;
        }
        let value = self.next_u64();
        self.has_uint32 = true;
        self.uinteger = (value >> 32) as u32;
        value as u32
    }

    /// `next_double`: 53 random bits in [0, 1). Leaves the 32-bit buffer alone, as numpy does.
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// `Generator.random()`.
    #[inline]
    pub fn random(&mut self) -> f64 {
        self.next_f64()
    }

    /// numpy's 32-bit Lemire bounded integer in [0, n) (n >= 1), as used by `integers` and `choice`.
    pub fn bounded_lemire_u32(&mut self, n: u32) -> u32 {
        debug_assert!(n >= 1);
        let mut m = self.next_u32() as u64 * n as u64;
        let mut leftover = m as u32;
        if leftover < n {
            let threshold = n.wrapping_neg() % n;
            while leftover < threshold {
                m = self.next_u32() as u64 * n as u64;
                leftover = m as u32;
            }
        }
        (m >> 32) as u32
    }

    /// `Generator.integers(0, n)` for 1 <= n <= 2^32 (what SafeLife uses); n == 1 draws nothing.
    pub fn integers(&mut self, n: u64) -> u64 {
        if n <= 1 {
            return 0;
        }
        if n - 1 == u32::MAX as u64 {
            // numpy draws a full 32-bit value when the range is exactly 2^32.
            return self.next_u32() as u64;
        }
        self.bounded_lemire_u32(n as u32) as u64
    }

    /// `Generator.choice(n)` (uniform, with replacement); `choice(1)` draws nothing.
    pub fn choice(&mut self, n: usize) -> usize {
        self.integers(n as u64) as usize
    }

    /// `Generator.choice(n, p=p)`: one `random()`, then a right search in the normalised cumsum.
    ///
    /// The cumsum is recomputed in the same order rather than stored, so a caller on a hot path
    /// (an actor sampling every step) allocates nothing; every value compared is the same float.
    pub fn choice_p(&mut self, p: &[f64]) -> usize {
        let total: f64 = p.iter().fold(0.0, |acc, &w| acc + w);
        let u = self.random();
        // searchsorted(side='right'): the first index whose value is > u.
        let mut cumulative = 0.0;
        for (i, &w) in p.iter().enumerate() {
            cumulative += w;
            if cumulative / total > u {
                return i;
            }
        }
        p.len().saturating_sub(1)
    }

    /// `Generator.permutation(n)`: Fisher-Yates from the top with masked rejection.
    pub fn permutation(&mut self, n: usize) -> Vec<usize> {
        let mut values: Vec<usize> = (0..n).collect();
        self.shuffle(&mut values);
        values
    }

    /// `Generator.shuffle` on a 1-D slice.
    pub fn shuffle<T>(&mut self, values: &mut [T]) {
        let n = values.len();
        if n < 2 {
            return;
        }
        for i in (1..n).rev() {
            let j = self.masked_interval(i as u64) as usize;
            values.swap(i, j);
        }
    }

    /// numpy's `random_interval(max)`: masked rejection sampling in [0, max].
    pub fn masked_interval(&mut self, max: u64) -> u64 {
        if max == 0 {
            return 0;
        }
        let mut mask = max;
        mask |= mask >> 1;
        mask |= mask >> 2;
        mask |= mask >> 4;
        mask |= mask >> 8;
        mask |= mask >> 16;
        mask |= mask >> 32;
        if max <= u32::MAX as u64 {
            loop {
                let value = (self.next_u32() as u64) & mask;
                if value <= max {
                    return value;
                }
            }
        }
        loop {
            let value = self.next_u64() & mask;
            if value <= max {
                return value;
            }
        }
    }

    /// `coinflip(p)` over n cells: n doubles, each `random() < p`.
    pub fn coinflips(&mut self, p: f64, n: usize) -> Vec<bool> {
        (0..n).map(|_| self.random() < p).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_sequence_vectors() {
        let seq = SeedSequence::new(12345);
        assert_eq!(
            seq.generate_state_u64(4),
            vec![
                0xb5ae6482a03d837c,
                0xbbe2996ffa1f7a2f,
                0x64e39a9f37158f94,
                0x3ebb0f96a013fd73
            ]
        );
        let child = SeedSequence::new(12345).spawn_one();
        assert_eq!(
            child.generate_state_u64(4),
            vec![
                0xbe87e4f4392bfa59,
                0x6ad80010a21ba2e2,
                0x09a32f90faf951fb,
                0xbb1e6106848d0134
            ]
        );
        let mut rng = Pcg64::from_seed_sequence(&child);
        assert_eq!(rng.random(), 0.8699988509120198);
        assert_eq!(rng.random(), 0.5608818402419942);
    }

    #[test]
    fn pcg64_vectors() {
        let mut rng = Pcg64::from_seed(12345);
        assert_eq!(rng.next_u64(), 0x3a32b18db2ffc19d);
        assert_eq!(rng.next_u64(), 0x51171315c9e4c4de);
        assert_eq!(rng.next_u64(), 0xcc2024823444efd9);
        let mut rng = Pcg64::from_seed(12345);
        assert_eq!(rng.random(), 0.22733602246716966);
        assert_eq!(rng.random(), 0.31675833970975287);
        assert_eq!(rng.random(), 0.7973654573327341);
    }

    #[test]
    fn u32_buffering_is_shared_and_untouched_by_doubles() {
        let mut a = Pcg64::from_seed(7);
        let mut b = Pcg64::from_seed(7);
        let full = b.next_u64();
        assert_eq!(a.next_u32(), full as u32);
        // A double in between draws a fresh word and leaves the buffered half waiting.
        let d = a.next_f64();
        assert_eq!(d, (b.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0);
        assert_eq!(a.next_u32(), (full >> 32) as u32);
    }

    #[test]
    fn decimal_words() {
        assert_eq!(decimal_to_words("0").unwrap(), vec![0]);
        assert_eq!(decimal_to_words("4294967296").unwrap(), vec![0, 1]);
        assert_eq!(
            decimal_to_words("732230218323780641").unwrap(),
            int_to_words(732230218323780641)
        );
        assert!(decimal_to_words("-1").is_err());
        assert!(decimal_to_words("").is_err());
    }
}
