//! The lowest modes of K x = λ M x (K positive semi-definite, M positive definite, both sparse
//! and stored as lower triangles) by shift-invert Lanczos with full reorthogonalisation in the
//! M inner product, over a sparse Cholesky factor of K + sM (faer, AMD-ordered, supernodal).
//!
//! | operator                 | eigenvalues        | used when                                    |
//! |--------------------------|--------------------|----------------------------------------------|
//! | T = (K + sM)⁻¹M          | 1/(λ + s)          | K is positive definite                       |
//! | T′ = Q T, Q = I − sT     | λ/(λ + s)²         | K has a null space (shear-only S2)           |
//!
//! Q = (K + sM)⁻¹K annihilates the null space of K and keeps every other eigenvector (factor
//! λ/(λ + s) ≈ 1 for s ≪ λ), so T′ never lets a zero-energy deformation into the Krylov space —
//! a null space of hundreds of dimensions costs two solves a step instead of hundreds of spurious
//! Ritz values. The shift s is chosen far below λ1 (fe/model.rs).

use faer::linalg::solvers::Solve;
use faer::sparse::SparseColMat;
use faer::sparse::linalg::solvers::Llt;
use faer::{MatMut, Side};
use nalgebra::{DMatrix, SymmetricEigen};

use crate::error::{Result, VitreousError};
use crate::fe::assembly::{Symmetric, linear_combination, quadratic_form};

/// Eigenvalues (ascending) and M-orthonormal eigenvectors, and the static correction if asked.
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenpairs {
    pub values: Vec<f64>,
    pub vectors: Vec<Vec<f64>>,
    /// (Rayleigh quotient, unit-mass vector) of the static residual of a load (see [`lowest_modes`]).
    pub static_correction: Option<(f64, Vec<f64>)>,
}

/// Relative residual to which Ritz pairs are converged (eigenvalues then to ~its square).
const TOLERANCE: f64 = 1e-9;

/// a·b with four partial sums (lets the compiler vectorise; the Lanczos loop is dominated by these).
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca.remainder().iter().zip(cb.remainder()).map(|(x, y)| x * y).sum();
    let mut acc = [0.0; 4];
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

fn axpy(y: &mut [f64], a: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// The `count` lowest eigenpairs of K = Σ `stiffness` (lower triangles). `shift` is s > 0 (see the module docs); `null_space` selects
/// T′. Fails (never returns unconverged values) if the Krylov space reaches its limit first.
///
/// With a `load` P, also the static correction of the truncated modes (the mode-acceleration
/// method): r = K⁻¹P⊥ with P⊥ = P − Σ_k (φ_kᵀP) Mφ_k, the static response of the modes left out.
/// It is K- and M-orthogonal to the kept modes, so as one more Ritz vector it makes the static
/// response of the modal sum exact and lumps the dynamics of the rest into one degree of
/// freedom. (With a null space it is solved on the complement: Q r, exact to O(s/λ_{count+1}).)
///
/// With a null space, a near-kernel deformation (λ ≪ s: the discrete remnant of the kernel in a
/// thin S2, λ = 4e-4 at δ = 0.001 with a free wall on h = 0.12) maps to λ/s², which can equal the
/// Ritz value of a kept mode and mix with it (caught by the check of each pair), or be kept as a
/// spurious slow mode. Under T′ no pair with λ < s is accepted: the shift is raised fourfold, at
/// most [`SHIFT_RAISES`] times, which lowers λ/s² sixteenfold each time while the kept modes
/// (λ ≥ 8 s at the first shift) stay on the monotone branch.
pub fn lowest_modes(
    stiffness: &[&SparseColMat<usize, f64>],
    mass: &SparseColMat<usize, f64>,
    count: usize,
    shift: f64,
    null_space: bool,
    load: Option<&[f64]>,
) -> Result<Eigenpairs> {
    let pencil = Pencil { stiffness, mass, count, null_space, load };
    let mut shift = shift;
    let mut raises = 0;
    loop {
        let outcome = shift_invert_lanczos(pencil, shift);
        let mixed = match &outcome {
            Ok(pairs) => null_space && pairs.values.first().is_some_and(|&l| l < shift),
            Err(VitreousError::NonConvergence(_)) => null_space,
            Err(_) => false,
        };
        if !mixed {
            return outcome;
        }
        if raises == SHIFT_RAISES {
            return Err(match outcome {
                Ok(pairs) => VitreousError::NonConvergence(format!(
                    "a near-kernel deformation (λ = {:e}) stays among the finite-element modes at the shift {shift:e}; use a coarser mesh",
                    pairs.values[0]
                )),
                Err(e) => e,
            });
        }
        shift *= 4.0;
        raises += 1;
    }
}

/// How often [`lowest_modes`] may raise the shift under T′.
const SHIFT_RAISES: usize = 3;

/// The arguments of [`lowest_modes`] that stay fixed while its shift is raised.
#[derive(Clone, Copy)]
struct Pencil<'a> {
    stiffness: &'a [&'a SparseColMat<usize, f64>],
    mass: &'a SparseColMat<usize, f64>,
    count: usize,
    null_space: bool,
    load: Option<&'a [f64]>,
}

fn shift_invert_lanczos(pencil: Pencil<'_>, shift: f64) -> Result<Eigenpairs> {
    let Pencil { stiffness, mass, count, null_space, load } = pencil;
    let n = mass.nrows();
    if count == 0 || count > n {
        return Err(VitreousError::invalid("fe_modes", format!("must be from 1 to {n} for this mesh (got {count})")));
    }
    let factor: Llt<usize, f64> = linear_combination(&stiffness.iter().map(|k| (*k, 1.0)).chain([(mass, shift)]).collect::<Vec<_>>())?
        .sp_cholesky(Side::Lower)
        .map_err(|e| VitreousError::NonConvergence(format!("the finite-element matrix K + sM is not positive definite ({e:?})")))?;
    let solve = |rhs: &[f64]| -> Vec<f64> {
        let mut x = rhs.to_vec();
        factor.solve_in_place(MatMut::from_column_major_slice_mut(&mut x, n, 1));
        x
    };
    let mass_operator = Symmetric::from_lower(mass);
    let m_times = |x: &[f64]| mass_operator.apply(x);
    // T x = (K + sM)⁻¹ M x; Q y = y − s (K + sM)⁻¹ M y. The operator is applied to basis vectors
    // whose M v is known, so it takes M x.
    let project = |y: Vec<f64>| {
        let mut out = y.clone();
        axpy(&mut out, -shift, &solve(&m_times(&y)));
        out
    };
    let operator = |mx: &[f64]| if null_space { project(solve(mx)) } else { solve(mx) };
    let m_norm = |x: &[f64]| dot(x, &m_times(x)).sqrt();

    // A deterministic start with every component present, cleared of the null space.
    let mut state = 0x9E37_79B9_7F4A_7C15_u64;
    let mut start: Vec<f64> = (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    if null_space {
        start = project(start);
    }
    let norm = m_norm(&start);
    start.iter_mut().for_each(|x| *x /= norm);

    // The Krylov space's limit: the fe-vonly shear-only spectrum crowds towards the S2 string
    // band, and on the mesh graded towards a (h = 0.015) 12 modes needed more than 4·12 + 60
    // vectors. Converged runs stop well before it (about 40 vectors for 12 modes at the default
    // mesh, measured on the earlier mesh).
    let limit = n.min(8 * count + 100);
    let mut basis: Vec<Vec<f64>> = vec![start];
    // M v_i of every basis vector: reorthogonalisation coefficients are (M v_i)·w.
    let mut m_basis: Vec<Vec<f64>> = vec![m_times(&basis[0])];
    let mut alpha: Vec<f64> = Vec::new();
    let mut beta: Vec<f64> = Vec::new();
    loop {
        let j = basis.len() - 1;
        let mut w = operator(&m_basis[j]);
        let a = dot(&m_basis[j], &w);
        alpha.push(a);
        // The three-term recurrence, then full reorthogonalisation against the whole basis, a
        // second pass only where the first cancelled much of what the recurrence left
        // (Daniel–Gragg–Kaufman–Stewart, as in ARPACK: "twice is enough"). M w is updated
        // alongside w (it is linear), so a step costs one product with M.
        axpy(&mut w, -a, &basis[j]);
        if j > 0 {
            axpy(&mut w, -beta[j - 1], &basis[j - 1]);
        }
        let mut mw = m_times(&w);
        let mut before = dot(&w, &mw).max(0.0).sqrt();
        let mut b = before;
        for _ in 0..2 {
            for (v, mv) in basis.iter().zip(&m_basis) {
                let c = dot(mv, &w);
                axpy(&mut w, -c, v);
                axpy(&mut mw, -c, mv);
            }
            b = dot(&w, &mw).max(0.0).sqrt();
            if b > 0.7 * before {
                break;
            }
            before = b;
        }
        let size = alpha.len();
        let check = size >= count + 2 && (size <= 64 || size.is_multiple_of(4) || size == limit || b == 0.0);
        if check || size == limit {
            let tri = DMatrix::from_fn(size, size, |r, c| if r == c { alpha[r] } else if r + 1 == c || c + 1 == r { beta[r.min(c)] } else { 0.0 });
            let eigen = SymmetricEigen::new(tri);
            let mut order: Vec<usize> = (0..size).collect();
            order.sort_by(|&x, &y| eigen.eigenvalues[y].total_cmp(&eigen.eigenvalues[x]));
            let wanted = &order[..count];
            let converged = wanted.iter().all(|&i| (b * eigen.eigenvectors[(size - 1, i)]).abs() <= TOLERANCE * eigen.eigenvalues[i].abs());
            if converged || size == limit || b == 0.0 {
                if !converged && b != 0.0 {
                    return Err(VitreousError::NonConvergence(format!(
                        "the finite-element eigensolver did not converge {count} modes within {limit} Lanczos vectors; ask for fewer modes"
                    )));
                }
                let energy = |x: &[f64]| stiffness.iter().map(|k| quadratic_form(k, x)).sum::<f64>();
                let mut pairs = ritz_pairs(&energy, mass, &basis, &eigen, wanted, shift, null_space)?;
                if let Some(p) = load {
                    let mut residual = p.to_vec();
                    for phi in &pairs.vectors {
                        let c = dot(phi, p);
                        axpy(&mut residual, -c, &m_times(phi));
                    }
                    let mut r = solve(&residual);
                    if null_space {
                        r = project(r);
                    }
                    let norm = m_norm(&r);
                    if norm > 0.0 && norm.is_finite() {
                        r.iter_mut().for_each(|x| *x /= norm);
                        pairs.static_correction = Some((energy(&r), r));
                    }
                }
                return Ok(pairs);
            }
        }
        if b == 0.0 {
            return Err(VitreousError::NonConvergence("the Krylov space closed before the modes converged".into()));
        }
        beta.push(b);
        w.iter_mut().for_each(|x| *x /= b);
        mw.iter_mut().for_each(|x| *x /= b);
        m_basis.push(mw);
        basis.push(w);
    }
}

/// Ritz vectors V s_i for the selected Ritz values θ_i, normalised, with their Rayleigh
/// quotients λ_i, sorted ascending. Each must map back onto its Ritz value — 1/(λ + s) for T,
/// λ/(λ + s)² for T′ — or the pair is not an eigenpair of the pencil (a null-space vector that
/// leaked into the Krylov space would have λ ≈ 0 and fail this).
fn ritz_pairs(
    energy: &dyn Fn(&[f64]) -> f64,
    mass: &SparseColMat<usize, f64>,
    basis: &[Vec<f64>],
    eigen: &SymmetricEigen<f64, nalgebra::Dyn>,
    wanted: &[usize],
    shift: f64,
    null_space: bool,
) -> Result<Eigenpairs> {
    // X = V S as one dense product (the basis is read once, not once per Ritz vector).
    let v = DMatrix::from_fn(basis[0].len(), basis.len(), |row, k| basis[k][row]);
    let s = DMatrix::from_fn(basis.len(), wanted.len(), |k, i| eigen.eigenvectors[(k, wanted[i])]);
    let ritz = v * s;
    let mut pairs: Vec<(f64, Vec<f64>)> = Vec::with_capacity(wanted.len());
    for (column, &i) in ritz.column_iter().zip(wanted) {
        let mut x: Vec<f64> = column.iter().copied().collect();
        let (xkx, xmx) = (energy(&x), quadratic_form(mass, &x));
        let lambda = xkx / xmx;
        let scale = 1.0 / xmx.sqrt();
        x.iter_mut().for_each(|v| *v *= scale);
        let theta = eigen.eigenvalues[i];
        let mapped = if null_space { lambda / (lambda + shift).powi(2) } else { 1.0 / (lambda + shift) };
        if !(lambda.is_finite() && (mapped - theta).abs() <= 1e-6 * theta.abs()) {
            return Err(VitreousError::NonConvergence(format!(
                "a finite-element mode failed its check: its Rayleigh quotient {lambda:e} does not map onto its Ritz value {theta:e}"
            )));
        }
        pairs.push((lambda, x));
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(Eigenpairs { values: pairs.iter().map(|p| p.0).collect(), vectors: pairs.into_iter().map(|p| p.1).collect(), static_correction: None })
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    /// The 1D Laplacian on n interior points of (0, π) with lumped unit mass: λ_k = (2 − 2cos(kh))/h².
    fn laplacian(n: usize) -> (SparseColMat<usize, f64>, SparseColMat<usize, f64>) {
        let h = std::f64::consts::PI / (n + 1) as f64;
        let mut k = Vec::new();
        let mut m = Vec::new();
        for i in 0..n {
            k.push(Triplet::new(i, i, 2.0 / (h * h)));
            if i + 1 < n {
                k.push(Triplet::new(i + 1, i, -1.0 / (h * h)));
            }
            m.push(Triplet::new(i, i, 1.0));
        }
        (SparseColMat::try_new_from_triplets(n, n, &k).unwrap(), SparseColMat::try_new_from_triplets(n, n, &m).unwrap())
    }

    #[test]
    fn finds_the_lowest_eigenvalues_of_a_laplacian() {
        let n = 400;
        let (k, m) = laplacian(n);
        let h = std::f64::consts::PI / (n + 1) as f64;
        let pairs = lowest_modes(&[&k], &m, 12, 1e-3, false, None).unwrap();
        for (i, &l) in pairs.values.iter().enumerate() {
            let exact = (2.0 - 2.0 * ((i + 1) as f64 * h).cos()) / (h * h);
            assert!((l - exact).abs() <= 1e-9 * exact, "λ{i} = {l} vs {exact}");
        }
        for (i, x) in pairs.vectors.iter().enumerate() {
            for (j, y) in pairs.vectors.iter().enumerate() {
                let mxy = dot(x, &crate::fe::assembly::symmetric_product(&m, y));
                assert!((mxy - f64::from(u8::from(i == j))).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn a_null_space_is_skipped_by_the_projected_operator() {
        // K = diag(Laplacian, 0·I_k): a k-dimensional null space below the Laplacian's spectrum.
        let n = 300;
        let (k, _) = laplacian(n);
        let extra = 50;
        let mut entries: Vec<Triplet<usize, usize, f64>> = Vec::new();
        let a = k.as_ref();
        for j in 0..n {
            for p in a.symbolic().col_ptr()[j]..a.symbolic().col_ptr()[j + 1] {
                entries.push(Triplet::new(a.symbolic().row_idx()[p], j, a.val()[p]));
            }
        }
        let total = n + extra;
        let stiffness = SparseColMat::try_new_from_triplets(total, total, &entries).unwrap();
        let mass = SparseColMat::try_new_from_triplets(total, total, &(0..total).map(|i| Triplet::new(i, i, 1.0)).collect::<Vec<_>>()).unwrap();
        let h = std::f64::consts::PI / (n + 1) as f64;
        let pairs = lowest_modes(&[&stiffness], &mass, 8, 1e-3, true, None).unwrap();
        for (i, &l) in pairs.values.iter().enumerate() {
            let exact = (2.0 - 2.0 * ((i + 1) as f64 * h).cos()) / (h * h);
            assert!((l - exact).abs() <= 1e-8 * exact, "λ{i} = {l} vs {exact}");
        }
    }
}
