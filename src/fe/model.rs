//! The finite-element modal basis: mesh → per family K1, K2, M, P → lowest modes → [`ModalBasis`].

use std::sync::Arc;

use nalgebra::DMatrix;

use crate::error::{Result, VitreousError};
use crate::fe::assembly::{DofMap, Family, Representation, System, assemble, linear_combination, symmetric_product};
use crate::fe::eigen::dot;
use crate::fe::cholesky::Cholesky;
use crate::fe::eigen::lowest_modes;
use crate::fe::mesh::Mesh;
use crate::fe::space::FeSpace;
use crate::physics::geometry::{Eye, Region};
use crate::modal::{Dominant, ModalBasis, Mode, damping_ratio};
use crate::params::{DetachedLaw, DetachedWall, FeFamilies, Problem};
use crate::physics::continuum::Component;

/// Lanczos shift s relative to the slowest shear-wave scale min G/ρ: the lowest genuine modes
/// lie above it (excited family λ1 ≥ 2.4 G/ρ, ω1 ≥ 1.55, over the whole δ range; the other
/// family's down to λ1 = 0.58 G/ρ at δ = 0.53), and a near-kernel deformation (λ → 0 with h)
/// maps to λ/s², mostly below the 1/λ_N ≳ 5e-3 of the modes kept under T′; one that does not
/// is set apart (eigen.rs, `lowest_modes`).
const SHIFT_FRACTION: f64 = 0.3;

/// Width of the virtual extension's support beyond C4 (over R̄): fixed, not in mesh sizes, so θ
/// is the same field on every mesh (at most δ, the layer's thickness). Measured: a width of 0.05
/// instead changes the domain G by 0.3 %, and its drift with the mesh is the same.
fn extension_width(eye: &Eye) -> f64 {
    0.1_f64.min(eye.detachment())
}

/// The dimension of the zero-energy kernel of the shear-only detached region in one family:
/// fields that vanish on every S1 triangle (S1's energy is positive definite there) with Π γ = 0
/// on every S2 triangle — N_S2 free dofs of S2 alone under 3 constraints per triangle. The
/// constraints are independent except, with a clamped detached wall, for one combination (the
/// discrete trace of ∫ r⁻² γ dA = ∮ F·n ds = 0 for F = r⁻²(v e_r + u e_φ), γ = r² div F), which
/// leaves one more deformation of vanishing energy (λ → 0 with h; 3.6e-5 at δ = 0.436 on h = 0.25,
/// set apart by the eigensolver like any near-kernel deformation): so the count is
/// N_S2 − 3 n_S2 + 1 (clamped) or N_S2 − 3 n_S2 (free or slip; N_S2 counts unknowns, one per
/// slipping wall node). tests/fe.rs checks it against the zero
/// eigenvalues of a dense solve.
pub fn kernel_dimension(mesh: &Mesh, dofs: &DofMap, wall: DetachedWall) -> usize {
    let per_node = dofs.per_node();
    // Unknowns, not nodal components: a node held to one direction has two components and one unknown.
    let mut unknowns: Vec<usize> =
        dofs.index.iter().enumerate().filter(|(k, _)| !mesh.tags[k / per_node].in_attached).filter_map(|(_, d)| d.map(|d| d.index)).collect();
    unknowns.dedup();
    let free = unknowns.len();
    let triangles = mesh.triangles.iter().filter(|t| t.region == Region::Detached).count();
    (free + usize::from(wall == DetachedWall::Clamped)).saturating_sub(3 * triangles)
}

/// The half-section load vector that drives a family: over the whole section a load's
/// participation is the half's doubled where the integrand is even — the Euler load with the
/// excited family, the centripetal load (zeros unless the eye's load keeps it) with the other —
/// and zero where it is odd (the halves cancel). Used for the participations and the static
/// correction alike.
fn driving_load(system: &System) -> &[f64] {
    match system.dofs.family {
        Family::Excited => &system.load,
        Family::Other => &system.centripetal_load,
    }
}

/// The finite-element basis of a checked problem on `eye`.
pub fn fe_basis(problem: &Problem, eye: &Eye) -> Result<ModalBasis> {
    fe_basis_on(problem, Mesh::for_size(eye, problem.fe.mesh_size)?)
}

fn representation(problem: &Problem) -> Representation {
    if problem.model.caps().radial_motion { Representation::Cartesian } else { Representation::Circumferential }
}

/// The basis on `mesh` (a mesh of explicit cell counts is smooth in δ).
pub fn fe_basis_on(problem: &Problem, mesh: Mesh) -> Result<ModalBasis> {
    FeBuild::start(problem, mesh, None)?.finish(Vec::new())
}

/// The symmetry families a problem's basis needs: the excited one, and the other when asked for or
/// when the centripetal load moves it (then always).
pub fn needed_families(problem: &Problem, eye: &Eye) -> &'static [Family] {
    match (problem.fe.families, eye.keeps_centripetal()) {
        (FeFamilies::Excited, false) => &[Family::Excited],
        _ => &[Family::Excited, Family::Other],
    }
}

/// One symmetry family's part of a finite-element basis, over its own dofs: what the basis takes
/// of it once solved ([`FeBuild::finish`]). Solved on a thread of its own natively, or in a
/// second browser worker, which hands it over as numbers ([`FamilyModes::encode`]).
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyModes {
    pub family: Family,
    /// The family's dof count: every mode's coefficients are that long.
    dof_count: usize,
    /// The dimension of its zero-energy kernel ([`kernel_dimension`]).
    kernel: usize,
    /// Its modes ascending in ω (the static correction among them); coefficients of unit mass on
    /// the whole section.
    modes: Vec<Mode>,
    /// 2 c_iᵀK2 c_j of its modes' coefficients c (row-major, one way: the basis symmetrises it).
    coupling: Vec<f64>,
}

/// The first number of [`FamilyModes::encode`]'s form (a reader of another form refuses it).
const FAMILY_FORM: f64 = 1.0;
/// Numbers before the modes: the form, the family, its dof count, its kernel, its mode count and
/// the key's hash in two 32-bit halves.
const FAMILY_HEADER: usize = 7;
/// Numbers of one mode before its coefficients.
const MODE_SCALARS: usize = 10;

impl FamilyModes {
    /// How many modes it holds (the static correction among them).
    pub fn mode_count(&self) -> usize {
        self.modes.len()
    }

    /// As numbers, for a browser worker to hand over (a Float64Array): the header
    /// ([`FAMILY_HEADER`]), each mode's scalars and coefficients, then the coupling. `key` names
    /// the inputs it was solved for; [`FamilyModes::decode`] takes it back only for the same key.
    pub fn encode(&self, key: &str) -> Vec<f64> {
        let hash = fnv1a(key);
        let mut out = vec![FAMILY_FORM, family_number(self.family), self.dof_count as f64, self.kernel as f64, self.modes.len() as f64, (hash >> 32) as f64, (hash & 0xFFFF_FFFF) as f64];
        for m in &self.modes {
            let flag = |b: bool| if b { 1.0 } else { 0.0 };
            out.extend([m.omega, m.zeta, m.participation, m.centripetal_participation, m.stiffness_attached, m.stiffness_detached, m.rayleigh_quotient, flag(m.symmetric), flag(m.dominant.field == Component::Radial), flag(m.static_correction)]);
            out.extend(&m.coefficients);
        }
        out.extend(&self.coupling);
        out
    }

    /// The family [`FamilyModes::encode`] wrote for the same `key`; an error for numbers of
    /// another form, length or key, or any that is not finite.
    pub fn decode(numbers: &[f64], key: &str) -> Result<Self> {
        let refuse = |why: &str| Err(refused_family(why));
        if numbers.len() < FAMILY_HEADER || numbers[0] != FAMILY_FORM {
            return refuse("it is not in this solver's form");
        }
        if !numbers.iter().all(|x| x.is_finite()) {
            return refuse("it holds a number that is not finite");
        }
        let count = |x: f64| (x >= 0.0 && x.fract() == 0.0 && x <= numbers.len() as f64).then_some(x as usize);
        let (Some(dof_count), Some(kernel), Some(n)) = (count(numbers[2]), count(numbers[3]), count(numbers[4])) else {
            return refuse("its counts are not counts");
        };
        let family = match numbers[1] {
            0.0 => Family::Excited,
            1.0 => Family::Other,
            _ => return refuse("it names no family"),
        };
        let hash = fnv1a(key);
        if (numbers[5], numbers[6]) != ((hash >> 32) as f64, (hash & 0xFFFF_FFFF) as f64) {
            return refuse("it was solved for other inputs");
        }
        if numbers.len() != FAMILY_HEADER + n * (MODE_SCALARS + dof_count) + n * n {
            return refuse("its length does not match its counts");
        }
        let flag = |x: f64| match x {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(refused_family("a flag is neither 0 nor 1")),
        };
        let mut modes = Vec::with_capacity(n);
        for block in numbers[FAMILY_HEADER..FAMILY_HEADER + n * (MODE_SCALARS + dof_count)].chunks_exact(MODE_SCALARS + dof_count) {
            let (v, coefficients) = block.split_at(MODE_SCALARS);
            modes.push(Mode {
                omega: v[0],
                zeta: v[1],
                participation: v[2],
                centripetal_participation: v[3],
                stiffness_attached: v[4],
                stiffness_detached: v[5],
                rayleigh_quotient: v[6],
                symmetric: flag(v[7])?,
                dominant: Dominant { field: if flag(v[8])? { Component::Radial } else { Component::Circumferential }, n: 0, j: 0 },
                static_correction: flag(v[9])?,
                coefficients: coefficients.to_vec(),
            });
        }
        let coupling = numbers[numbers.len() - n * n..].to_vec();
        Ok(Self { family, dof_count, kernel, modes, coupling })
    }
}

/// The error for a handed-over family (or its probe block) that cannot be used, and `why`.
pub fn refused_family(why: &str) -> VitreousError {
    VitreousError::invalid("family", format!("the symmetry family handed over cannot be used: {why}"))
}

fn family_number(family: Family) -> f64 {
    match family {
        Family::Excited => 0.0,
        Family::Other => 1.0,
    }
}

/// FNV-1a, 64 bits: a key's fingerprint in [`FamilyModes::encode`].
fn fnv1a(key: &str) -> u64 {
    key.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// For each family of a basis, the basis's index of each of the family's modes.
pub type Placement = Vec<(Family, Vec<usize>)>;

/// A finite-element basis under way: its mesh and the families solved so far.
pub struct FeBuild {
    problem: Problem,
    mesh: Arc<Mesh>,
    representation: Representation,
    needed: &'static [Family],
    solved: Vec<FamilyModes>,
    /// Every triangle's projections (the same for each family), from the first assembly.
    projections: Arc<Vec<crate::fe::assembly::Projections>>,
}

impl FeBuild {
    /// Solves the families of the problem's basis on `mesh`, or only `here` of them (at least one
    /// family is solved here: the shapes' projections come from its assembly).
    pub fn start(problem: &Problem, mesh: Mesh, here: Option<Family>) -> Result<Self> {
        let needed = needed_families(problem, &mesh.eye);
        let representation = representation(problem);
        let mesh = Arc::new(mesh);
        let families: Vec<Family> = needed.iter().copied().filter(|f| here.is_none_or(|h| h == *f)).collect();
        if families.is_empty() {
            return Err(VitreousError::invalid("fe_families", "this basis does not have the family asked to be solved here"));
        }
        let solve = |family: Family| solve_family(problem, &mesh, representation, family);
        let solved: Vec<(FamilyModes, Arc<Vec<crate::fe::assembly::Projections>>)> = each_family(&families, &solve).into_iter().collect::<Result<_>>()?;
        let projections = solved[0].1.clone();
        Ok(Self { problem: problem.clone(), mesh, representation, needed, solved: solved.into_iter().map(|(f, _)| f).collect(), projections })
    }

    /// The solved family `family`.
    pub fn family(&self, family: Family) -> Option<&FamilyModes> {
        self.solved.iter().find(|f| f.family == family)
    }

    /// A family's dofs on this build's mesh.
    fn dofs(&self, family: Family) -> DofMap {
        DofMap::new(&self.mesh, self.representation, family, self.problem.detached_wall, self.problem.interface_radial)
    }

    /// The families still to be solved.
    pub fn missing(&self) -> Vec<Family> {
        self.needed.iter().copied().filter(|f| !self.solved.iter().any(|s| s.family == *f)).collect()
    }

    /// The basis of the solved family `family` alone (its modes ascending in ω, as they are kept),
    /// on this build's mesh: what a release-rate probe of that family's block is built on.
    pub fn family_basis(&self, family: Family) -> Option<ModalBasis> {
        let f = self.family(family)?;
        let eye = self.mesh.eye;
        let shapes = FeSpace { mesh: self.mesh.clone(), representation: self.representation, families: vec![(self.dofs(family), 0)], extension_width: extension_width(&eye), projections: self.projections.clone(), detached_wall: self.problem.detached_wall };
        let coupling = DMatrix::from_row_slice(f.modes.len(), f.modes.len(), &f.coupling).symmetric_part();
        Some(ModalBasis { model: self.problem.model, eye, material: self.problem.material, shapes: Arc::new(shapes), modes: f.modes.clone(), kernel_dimension: f.kernel, detached_coupling: Some(coupling) })
    }

    /// The basis, taking `given` (families solved elsewhere for this problem and mesh) and solving
    /// here whatever is still missing.
    pub fn finish(self, given: Vec<FamilyModes>) -> Result<ModalBasis> {
        self.finish_placed(given).map(|(basis, _)| basis)
    }

    /// [`FeBuild::finish`], with where each family's modes went: for each family solved (in the
    /// order of [`needed_families`]), the family, and the basis's index of each of its modes (in
    /// [`FeBuild::family_basis`]'s order).
    pub fn finish_placed(mut self, given: Vec<FamilyModes>) -> Result<(ModalBasis, Placement)> {
        for family in given {
            if !self.missing().contains(&family.family) {
                return Err(VitreousError::invalid("fe_families", format!("the {:?} family handed over is not one this basis still needs", family.family)));
            }
            let dofs = self.dofs(family.family);
            if family.dof_count != dofs.count || family.modes.iter().any(|m| m.coefficients.len() != dofs.count) {
                return Err(VitreousError::invalid("fe_families", format!("the {:?} family handed over has {} dofs where this mesh has {}: it was solved for other inputs", family.family, family.dof_count, dofs.count)));
            }
            self.solved.push(family);
        }
        let rest = self.missing();
        let solve = |family: Family| solve_family(&self.problem, &self.mesh, self.representation, family).map(|(f, _)| f);
        let more: Vec<FamilyModes> = each_family(&rest, &solve).into_iter().collect::<Result<_>>()?;
        self.solved.extend(more);
        // the needed order (the excited family's block first), whatever the order of arrival
        self.solved.sort_by_key(|f| self.needed.iter().position(|n| *n == f.family));
        Ok(self.combine())
    }

    /// The basis of the solved families: their blocks side by side, the modes ascending in ω;
    /// with where each family's modes went ([`FeBuild::finish_placed`]).
    fn combine(self) -> (ModalBasis, Placement) {
        let problem = &self.problem;
        let mut blocks = Vec::new();
        let mut offset = 0;
        for f in &self.solved {
            blocks.push((self.dofs(f.family), offset));
            offset += f.dof_count;
        }
        let dimension = offset;
        // (family, index in it) of each mode, and the modes on the whole coefficient vector
        let mut modes: Vec<(usize, usize, Mode)> = Vec::new();
        for (k, (f, (_, offset))) in self.solved.iter().zip(&blocks).enumerate() {
            for (i, m) in f.modes.iter().enumerate() {
                let mut coefficients = vec![0.0; dimension];
                coefficients[*offset..*offset + f.dof_count].copy_from_slice(&m.coefficients);
                modes.push((k, i, Mode { coefficients, ..m.clone() }));
            }
        }
        modes.sort_by(|a, b| a.2.omega.total_cmp(&b.2.omega));
        let mut placed: Placement = self.solved.iter().map(|f| (f.family, vec![0; f.modes.len()])).collect();
        for (at, (k, i, _)) in modes.iter().enumerate() {
            placed[*k].1[*i] = at;
        }
        // k̃2 between the modes (in their order), ΦᵀK2Φ over the whole section: within a family its
        // block, across the families 0 (their fields are of opposite parity in φ)
        let one_way = DMatrix::from_fn(modes.len(), modes.len(), |i, j| {
            let ((fi, a, _), (fj, b, _)) = (&modes[i], &modes[j]);
            if fi == fj { self.solved[*fi].coupling[a * self.solved[*fi].modes.len() + b] } else { 0.0 }
        });
        // symmetric as K2 is (its large incompressible part leaves ~1e-8 of rounding between the two ways)
        let detached_coupling = Some(one_way.symmetric_part());
        let kernel_dimension = self.solved.iter().map(|f| f.kernel).sum();
        let eye = self.mesh.eye;
        let shapes = FeSpace { mesh: self.mesh, representation: self.representation, families: blocks, extension_width: extension_width(&eye), projections: self.projections, detached_wall: problem.detached_wall };
        (ModalBasis { model: problem.model, eye, material: problem.material, shapes: Arc::new(shapes), modes: modes.into_iter().map(|(_, _, m)| m).collect(), kernel_dimension, detached_coupling }, placed)
    }
}

/// One family's dofs, matrices and lowest modes on `mesh`, as [`FamilyModes`], with the
/// triangles' projections of its assembly.
fn solve_family(problem: &Problem, mesh: &Mesh, representation: Representation, family: Family) -> Result<(FamilyModes, Arc<Vec<crate::fe::assembly::Projections>>)> {
    let material = problem.material;
    let null_space = representation == Representation::Cartesian && material.detached_law == DetachedLaw::Shear;
    let shift = SHIFT_FRACTION * material.g1.min(material.g2) / material.rho1.max(material.rho2);
    let dofs = DofMap::new(mesh, representation, family, problem.detached_wall, problem.interface_radial);
    let kernel = if null_space { kernel_dimension(mesh, &dofs, problem.detached_wall) } else { 0 };
    let system = assemble(mesh, &material, dofs.clone())?;
    let count = problem.fe.modes.min(dofs.count.saturating_sub(1)).max(1);
    let load = Some(driving_load(&system)).filter(|l| l.iter().any(|&x| x != 0.0));
    let pairs = lowest_modes(&system.stiffness(), system.mass(), count, shift, null_space, load)?;
    // Half-section vectors x have unit mass on the half; the whole section's unit-mass mode is
    // x/√2 there and its mirror image, so P = 2 Pᵀ(x/√2) and k̃ = xᵀKx.
    let excited = family == Family::Excited;
    let correction = pairs.static_correction.iter().map(|c| (&c.value, &c.energies, &c.vector, true));
    let kept = pairs.values.iter().zip(&pairs.energies).zip(&pairs.vectors).map(|((l, e), x)| (l, e, x, false));
    let mut modes: Vec<Mode> = kept
        .chain(correction)
        .map(|(lambda, energies, x, static_correction)| {
            let omega = lambda.sqrt();
            let [k1, k2] = [energies[0], energies[1]];
            let largest = x.iter().copied().fold(0.0_f64, |m, v| if v.abs() > m.abs() { v } else { m });
            let sign = if largest < 0.0 { -1.0 } else { 1.0 };
            let scale = sign / std::f64::consts::SQRT_2;
            let coefficients: Vec<f64> = x.iter().map(|v| scale * v).collect();
            let driven = 2.0 * scale * x.iter().zip(driving_load(&system)).map(|(a, b)| a * b).sum::<f64>();
            let (participation, centripetal_participation) = if excited { (driven, 0.0) } else { (0.0, driven) };
            Mode {
                omega,
                zeta: damping_ratio(&material, k1, k2, omega),
                participation,
                centripetal_participation,
                stiffness_attached: k1,
                stiffness_detached: k2,
                rayleigh_quotient: *lambda,
                symmetric: excited,
                dominant: Dominant { field: dominant_component(mesh, &dofs, x), n: 0, j: 0 },
                coefficients,
                static_correction,
            }
        })
        .collect();
    // ascending in ω, as the basis keeps them (the static correction among them)
    modes.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    // within the family 2 cᵀK2c′ of the half-section coefficients c = ±x/√2 (the mirror half adds as much)
    let stiffened: Vec<Vec<f64>> = modes.iter().map(|m| symmetric_product(system.stiffness()[1], &m.coefficients)).collect();
    let coupling = modes.iter().flat_map(|a| stiffened.iter().map(|b| 2.0 * dot(&a.coefficients, b))).collect();
    Ok((FamilyModes { family, dof_count: dofs.count, kernel, modes, coupling }, system.projections.clone()))
}

/// `solve` of each family: natively the two families on threads of their own (they share only the
/// mesh; the physical configuration's basis is two of them), in the browser one after the other
/// (wasm32-unknown-unknown has no threads; the page's workers run bases side by side instead).
fn each_family<T: Send>(families: &[Family], solve: &(dyn Fn(Family) -> T + Sync)) -> Vec<T> {
    #[cfg(not(target_arch = "wasm32"))]
    if families.len() > 1 {
        return std::thread::scope(|scope| {
            let running: Vec<_> = families.iter().map(|&f| scope.spawn(move || solve(f))).collect();
            running.into_iter().map(|h| h.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic))).collect()
        });
    }
    families.iter().map(|&f| solve(f)).collect()
}

/// u or v, whichever carries more of the mode's nodal values (in the polar frame at each node).
fn dominant_component(mesh: &Mesh, dofs: &DofMap, x: &[f64]) -> Component {
    if dofs.representation == Representation::Circumferential {
        return Component::Circumferential;
    }
    let nodal = dofs.expand(x);
    let (mut radial, mut circumferential) = (0.0, 0.0);
    for (p, d) in mesh.nodes.iter().zip(nodal.chunks(2)) {
        let r = p[0].hypot(p[1]);
        if r == 0.0 {
            continue;
        }
        let (u, v) = ((d[0] * p[0] + d[1] * p[1]) / r, (-d[0] * p[1] + d[1] * p[0]) / r);
        radial += u * u;
        circumferential += v * v;
    }
    if radial > circumferential { Component::Radial } else { Component::Circumferential }
}

/// The static response of the excited family to a constant frame acceleration `acceleration`
/// (K d = −ü_o P on the half section) on `mesh`: its shape space, nodal vector and the total
/// potential energy of the whole section, Π = ½dᵀKd − Fᵀd = −½ Fᵀd (×2 for both halves).
/// Independent of any formula for G: −dΠ/da from two detachment sizes (one mesh
/// [`Mesh::moved`]) is the compliance method.
pub fn static_response(problem: &Problem, mesh: Mesh, acceleration: f64) -> Result<(ModalBasis, Vec<f64>, f64)> {
    let representation = representation(problem);
    let eye = mesh.eye;
    let mesh = Arc::new(mesh);
    let dofs = DofMap::new(&mesh, representation, Family::Excited, problem.detached_wall, problem.interface_radial);
    let system = assemble(&mesh, &problem.material, dofs.clone())?;
    let stiffness = linear_combination(&system.stiffness().map(|k| (k, 1.0)))?;
    let factor = Cholesky::new(stiffness).map_err(|e| VitreousError::NonConvergence(format!("the static problem is singular ({e:?}): a shear-only detached region has no static equilibrium under this load")))?;
    let force: Vec<f64> = system.load.iter().map(|p| -acceleration * p).collect();
    let d = factor.solve(&force);
    let energy = -force.iter().zip(&d).map(|(f, x)| f * x).sum::<f64>();
    let extension_width = extension_width(&eye);
    let shapes = FeSpace { mesh, representation, families: vec![(dofs, 0)], extension_width, projections: system.projections.clone(), detached_wall: problem.detached_wall };
    let mode = Mode {
        omega: 1.0,
        zeta: 0.0,
        participation: 1.0,
        centripetal_participation: 0.0,
        stiffness_attached: 0.0,
        stiffness_detached: 0.0,
        rayleigh_quotient: 1.0,
        symmetric: true,
        dominant: Dominant { field: Component::Circumferential, n: 0, j: 0 },
        coefficients: d.clone(),
        static_correction: true,
    };
    let basis = ModalBasis { model: problem.model, eye, material: problem.material, shapes: Arc::new(shapes), modes: vec![mode], kernel_dimension: 0, detached_coupling: None };
    Ok((basis, d, energy))
}
