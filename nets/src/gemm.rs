//! Strided f32 matrix products on the `gemm` crate (runtime-dispatched AVX2/FMA or AVX-512
//! kernels), bounds-checked, and the fixed two-way split that puts both cores on one product.

use gemm::Parallelism;

/// A read-only strided matrix view: element (i, k) is `data[i * rs + k * cs]`.
#[derive(Clone, Copy)]
pub struct View<'a> {
    /// The elements.
    pub data: &'a [f32],
    /// Row stride.
    pub rs: usize,
    /// Column stride.
    pub cs: usize,
}

impl<'a> View<'a> {
    /// A row-major matrix with `cols` columns.
    pub fn rows(data: &'a [f32], cols: usize) -> Self {
        View {
            data,
            rs: cols,
            cs: 1,
        }
    }

    /// The transpose of a row-major matrix with `cols` columns.
    pub fn transposed(data: &'a [f32], cols: usize) -> Self {
        View {
            data,
            rs: 1,
            cs: cols,
        }
    }

    /// Columns `from..` of this view.
    pub fn cols_from(self, from: usize) -> Self {
        View {
            data: &self.data[(from * self.cs).min(self.data.len())..],
            ..self
        }
    }

    fn check(&self, rows: usize, cols: usize, what: &str) {
        if rows == 0 || cols == 0 {
            return;
        }
        let last = (rows - 1) * self.rs + (cols - 1) * self.cs;
        assert!(
            last < self.data.len(),
            "{what}: a {rows}x{cols} view reaches element {last} of {}",
            self.data.len()
        );
    }
}

/// `c = (accumulate ? c : 0) + a b` for `a` m x k and `b` k x n; `c` is row-major with row
/// stride `ldc` (its first n columns are written).
pub fn matmul(
    c: &mut [f32],
    ldc: usize,
    accumulate: bool,
    [m, n, k]: [usize; 3],
    a: View<'_>,
    b: View<'_>,
) {
    if m == 0 || n == 0 {
        return;
    }
    check(c.len(), ldc, [m, n, k], a, b);
    // SAFETY: every element the product reads or writes was bounds-checked above; the views
    // borrow immutably and `c` mutably, so nothing aliases.
    unsafe { matmul_raw(c.as_mut_ptr(), ldc, accumulate, [m, n, k], a, b) }
}

/// [`matmul`] with the columns of `c` split in two halves computed on two threads. The split
/// is fixed (not the machine's core count), so the result is the same on any machine.
pub fn matmul_split(
    c: &mut [f32],
    ldc: usize,
    accumulate: bool,
    [m, n, k]: [usize; 3],
    a: View<'_>,
    b: View<'_>,
) {
    let half = (n / 2).div_ceil(16) * 16;
    if n < 64 || half >= n || m == 0 {
        return matmul(c, ldc, accumulate, [m, n, k], a, b);
    }
    check(c.len(), ldc, [m, n, k], a, b);
    let out = SendPtr(c.as_mut_ptr());
    let right = b.cols_from(half);
    rayon::join(
        // SAFETY: bounds were checked for the whole product; the left half writes columns
        // 0..half of each row and the right half columns half..n, so the two threads write
        // disjoint elements, and `c` stays borrowed mutably until both have finished.
        || unsafe { matmul_raw(out.get(), ldc, accumulate, [m, half, k], a, b) },
        || unsafe {
            matmul_raw(
                out.get().add(half),
                ldc,
                accumulate,
                [m, n - half, k],
                a,
                right,
            )
        },
    );
}

/// Checks that a product's output and both factors hold every element it touches (m, n > 0).
/// `y = x W + b` for `batch` rows of `x` (`inputs` wide), `W` row-major `[inputs, outputs]`;
/// large layers use both cores.
pub fn affine(
    x: &[f32],
    batch: usize,
    weight: &[f32],
    bias: &[f32],
    [inputs, outputs]: [usize; 2],
    y: &mut [f32],
) {
    let y = &mut y[..batch * outputs];
    for row in y.chunks_exact_mut(outputs) {
        row.copy_from_slice(bias);
    }
    let shape = [batch, outputs, inputs];
    let (a, w) = (View::rows(x, inputs), View::rows(weight, outputs));
    if inputs * outputs >= 1 << 18 {
        matmul_split(y, outputs, true, shape, a, w);
    } else {
        matmul(y, outputs, true, shape, a, w);
    }
}

fn check(len: usize, ldc: usize, [m, n, k]: [usize; 3], a: View<'_>, b: View<'_>) {
    assert!(
        n <= ldc && (m - 1) * ldc + n <= len,
        "product output: {m}x{n} with row stride {ldc} does not fit {len} values"
    );
    a.check(m, k, "left factor");
    b.check(k, n, "right factor");
}

/// # Safety
/// `c` must be valid for writes of an `m x n` block with row stride `ldc`, and the views for
/// their `m x k` and `k x n` reads; no other thread may touch those elements of `c`.
unsafe fn matmul_raw(
    c: *mut f32,
    ldc: usize,
    accumulate: bool,
    [m, n, k]: [usize; 3],
    a: View<'_>,
    b: View<'_>,
) {
    if k == 0 {
        if !accumulate {
            for i in 0..m {
                std::ptr::write_bytes(c.add(i * ldc), 0, n);
            }
        }
        return;
    }
    gemm::gemm(
        m,
        n,
        k,
        c,
        1,
        ldc as isize,
        accumulate,
        a.data.as_ptr(),
        a.cs as isize,
        a.rs as isize,
        b.data.as_ptr(),
        b.cs as isize,
        b.rs as isize,
        1.0,
        1.0,
        false,
        false,
        false,
        Parallelism::None,
    );
}

/// A raw pointer that may cross to the other thread of a split (the split keeps the halves
/// disjoint).
#[derive(Clone, Copy)]
pub struct SendPtr(pub *mut f32);

// SAFETY: used only where the code that shares it writes disjoint elements.
unsafe impl Send for SendPtr {}
// SAFETY: as above.
unsafe impl Sync for SendPtr {}

impl SendPtr {
    /// The pointer.
    pub fn get(self) -> *mut f32 {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive(m: usize, n: usize, k: usize, a: View, b: View) -> Vec<f64> {
        let mut out = vec![0f64; m * n];
        for i in 0..m {
            for j in 0..n {
                for kk in 0..k {
                    out[i * n + j] +=
                        a.data[i * a.rs + kk * a.cs] as f64 * b.data[kk * b.rs + j * b.cs] as f64;
                }
            }
        }
        out
    }

    #[test]
    fn products_match_a_naive_one_with_transposes_and_the_split() {
        let (m, n, k) = (37, 150, 29);
        let a: Vec<f32> = (0..m * k)
            .map(|i| ((i * 7 % 13) as f32 - 6.0) / 5.0)
            .collect();
        let b: Vec<f32> = (0..k * n)
            .map(|i| ((i * 5 % 11) as f32 - 5.0) / 3.0)
            .collect();
        let bt: Vec<f32> = (0..n * k).map(|i| b[(i % k) * n + i / k]).collect();
        let want = naive(m, n, k, View::rows(&a, k), View::rows(&b, n));
        for (split, bv) in [
            (false, View::rows(&b, n)),
            (true, View::rows(&b, n)),
            (true, View::transposed(&bt, k)),
        ] {
            let mut c = vec![1f32; m * n];
            if split {
                matmul_split(&mut c, n, true, [m, n, k], View::rows(&a, k), bv);
            } else {
                matmul(&mut c, n, true, [m, n, k], View::rows(&a, k), bv);
            }
            for (got, want) in c.iter().zip(&want) {
                assert!(
                    (*got as f64 - (want + 1.0)).abs() < 1e-4,
                    "{got} vs {}",
                    want + 1.0
                );
            }
        }
    }

    #[test]
    #[should_panic(expected = "right factor")]
    fn a_view_too_small_is_refused() {
        let a = vec![0f32; 6];
        let b = vec![0f32; 5];
        let mut c = vec![0f32; 6];
        matmul(
            &mut c,
            3,
            false,
            [2, 3, 3],
            View::rows(&a, 3),
            View::rows(&b, 3),
        );
    }
}
