//! The sparse Cholesky factor of a symmetric positive definite matrix, for many solves: faer's
//! supernodal factorisation (AMD-ordered), kept as a column-compressed L for the solves.
//!
//! Why both layouts: at the default mesh (K + sM of fe, 26 k dofs, nnz L 688 k) faer's
//! supernodal symbolic and numeric factorisation take 252 M instructions against 422 M for its
//! simplicial one (dense kernels; 10–17 ms against 25–40 ms), but its supernodal solve with one
//! right-hand side is 1.5–3× slower than the simplicial solve (dense kernels on supernodes of a
//! few columns). Compacted into compressed columns (21 M instructions), L is solved by faer's
//! sparse triangular solves, the simplicial solve's own kernels (16–17 M instructions a solve,
//! alike). Supernodes are not relaxed: faer's default zero padding saves 38 M of those
//! instructions but holds 29 % more values while the factor is made (with L copied rather than
//! compacted, the native peak at h = 0.03 went from 182 to 231 MB).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::LltError;
use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;
use faer::sparse::linalg::cholesky::{CholeskySymbolicParams, SymbolicCholeskyRaw, SymmetricOrdering, factorize_symbolic_cholesky};
use faer::sparse::linalg::triangular_solve::{solve_lower_triangular_in_place, solve_lower_triangular_transpose_in_place};
use faer::sparse::linalg::{SupernodalThreshold, SymbolicSupernodalParams};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};

/// P A Pᵀ = L Lᵀ, L in compressed columns with its diagonal first in each column; 32-bit
/// indices (a quarter less memory than usize's, and as fast: the solve waits on its scattered
/// reads, not on the width of its indices).
pub struct Cholesky {
    /// `forward[i]`: the row of A that is row i of P A Pᵀ; `inverse` its inverse.
    forward: Vec<usize>,
    inverse: Vec<usize>,
    lower: SparseColMat<u32, f64>,
}

impl Cholesky {
    /// Factors the symmetric matrix whose lower triangle is `lower`; an error if it is not
    /// numerically positive definite. Takes the matrix, to free it before L is compacted.
    pub fn new(lower: SparseColMat<usize, f64>) -> Result<Self, LltError> {
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            supernodal_params: SymbolicSupernodalParams { relax: Some(&[]) },
            ..Default::default()
        };
        let symbolic = factorize_symbolic_cholesky(lower.symbolic(), Side::Lower, SymmetricOrdering::Amd, params).map_err(LltError::Generic)?;
        let mut supernodal = vec![0.0; symbolic.len_val()];
        let mut scratch = MemBuffer::new(symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()));
        symbolic.factorize_numeric_llt(&mut supernodal, lower.as_ref(), Side::Lower, LltRegularization::default(), Par::Seq, MemStack::new(&mut scratch), Default::default())
            .map_err(LltError::Numeric)?;
        let n = lower.nrows();
        drop((scratch, lower));
        let SymbolicCholeskyRaw::Supernodal(supernodes) = symbolic.raw() else {
            unreachable!("the supernodal factorisation was forced")
        };
        let (forward, inverse) = match symbolic.perm() {
            Some(perm) => (perm.arrays().0.to_vec(), perm.arrays().1.to_vec()),
            None => ((0..n).collect(), (0..n).collect()),
        };
        // L's entries are compacted within the supernodal values (each lands at or before where
        // it is read), so only its row indices are new memory; counted first, as growing them
        // would hold two copies at once.
        let kept = |values: &[f64], k: usize, p: usize| k == 0 || values[p] != 0.0;
        let nnz: usize = entries(supernodes).map(|column| column.enumerate().filter(|&(k, (_, p))| kept(&supernodal, k, p)).count()).sum();
        // faer's indices stop at the signed maximum of their type.
        if i32::try_from(nnz.max(n)).is_err() {
            return Err(LltError::Generic(faer::sparse::FaerError::IndexOverflow));
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::with_capacity(nnz);
        let mut values = supernodal;
        for column in entries(supernodes) {
            for (k, (i, p)) in column.enumerate() {
                if kept(&values, k, p) {
                    values[row_idx.len()] = values[p];
                    row_idx.push(i as u32);
                }
            }
            col_ptr.push(row_idx.len() as u32);
        }
        values.truncate(nnz);
        values.shrink_to_fit();
        let structure = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        Ok(Self { forward, inverse, lower: SparseColMat::new(structure, values) })
    }

    /// A⁻¹ `rhs`.
    pub fn solve(&self, rhs: &[f64]) -> Vec<f64> {
        let n = rhs.len();
        let mut y: Vec<f64> = self.forward.iter().map(|&i| rhs[i]).collect();
        let l = self.lower.as_ref();
        solve_lower_triangular_in_place(l, Conj::No, MatMut::from_column_major_slice_mut(&mut y, n, 1), Par::Seq);
        solve_lower_triangular_transpose_in_place(l, Conj::No, MatMut::from_column_major_slice_mut(&mut y, n, 1), Par::Seq);
        self.inverse.iter().map(|&i| y[i]).collect()
    }

    /// Stored entries of L.
    pub fn nnz(&self) -> usize {
        self.lower.val().len()
    }
}

/// For each column of L in turn, its structural entries (row, position in the supernodal
/// values), diagonal first. Supernode s holds its columns as one dense column-major block: the
/// diagonal block's rows, then the rows of its pattern.
fn entries(supernodes: &SymbolicSupernodalCholesky<usize>) -> impl Iterator<Item = impl Iterator<Item = (usize, usize)> + '_> + '_ {
    let (begin, end, offsets) = (supernodes.supernode_begin(), supernodes.supernode_end(), supernodes.col_ptr_for_val());
    (0..supernodes.n_supernodes()).flat_map(move |s| {
        let (first, width) = (begin[s], end[s] - begin[s]);
        let pattern = supernodes.supernode(s).pattern();
        let rows = width + pattern.len();
        (0..width).map(move |j| {
            let column = offsets[s] + j * rows;
            (j..width).map(move |i| first + i).chain(pattern.iter().copied()).zip(column + j..column + rows)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};

    /// A 2D five-point Laplacian plus a diagonal shift on a g×g grid (lower triangle): fill
    /// enough for supernodes of several columns.
    fn grid(g: usize) -> SparseColMat<usize, f64> {
        let mut t = Vec::new();
        for j in 0..g * g {
            t.push(Triplet::new(j, j, 4.1 + (j % 5) as f64 * 0.1));
            if j % g + 1 < g {
                t.push(Triplet::new(j + 1, j, -1.0));
            }
            if j + g < g * g {
                t.push(Triplet::new(j + g, j, -1.0));
            }
        }
        SparseColMat::try_new_from_triplets(g * g, g * g, &t).unwrap()
    }

    #[test]
    fn solves_against_the_matrix_and_matches_the_simplicial_pattern() {
        let a = grid(30);
        let n = a.nrows();
        let factor = Cholesky::new(a.clone()).unwrap();
        let x_true: Vec<f64> = (0..n).map(|i| ((i * 37) % 11) as f64 - 5.0).collect();
        let b = crate::fe::assembly::symmetric_product(a.as_ref(), &x_true);
        let x = factor.solve(&b);
        let error = x.iter().zip(&x_true).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
        assert!(error < 1e-12, "max error {error:e}");
        // Zeros stored in the supernodes are left out: as many entries as the simplicial
        // factor, whose pattern is the exact fill.
        use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw::Simplicial;
        let params = CholeskySymbolicParams { supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL, ..Default::default() };
        let simplicial = factorize_symbolic_cholesky(a.symbolic(), Side::Lower, SymmetricOrdering::Amd, params).unwrap();
        let Simplicial(s) = simplicial.raw() else { panic!("simplicial") };
        assert_eq!(factor.nnz(), s.len_val());
    }

    #[test]
    fn an_indefinite_matrix_is_an_error() {
        let t = [Triplet::new(0, 0, 1.0), Triplet::new(1, 0, 2.0), Triplet::new(1, 1, 1.0)];
        let a = SparseColMat::try_new_from_triplets(2, 2, &t).unwrap();
        assert!(Cholesky::new(a).is_err());
    }
}
