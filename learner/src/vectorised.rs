//! The `vectorised!` macro: an elementwise kernel compiled twice, for AVX2 and the baseline,
//! picked at run time.

/// Runs `$body` compiled for AVX2 where the CPU has it (wider vectors; no FMA contraction,
/// so the results are the same bits either way), else for the baseline.
macro_rules! vectorised {
    ($name:ident ( $($arg:ident : $ty:ty),* ) -> $ret:ty $body:block) => {{
        #[inline(always)]
        fn generic($($arg: $ty),*) -> $ret $body
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2")]
        fn wide($($arg: $ty),*) -> $ret {
            generic($($arg),*)
        }
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU has AVX2, checked just above.
                return unsafe { wide($($arg),*) };
            }
        }
        generic($($arg),*)
    }};
}
pub(crate) use vectorised;
