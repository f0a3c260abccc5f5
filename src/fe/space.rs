//! Finite-element shapes as a [`ShapeSpace`]: a mode's coefficients are its free nodal values on
//! the half section, one block per computed symmetry family; the other half is the mirror image
//! with the family's parities (u odd, v even for the excited family).

use std::sync::Arc;

use crate::error::{Result, VitreousError};
use crate::fe::assembly::{DofMap, Family, MAX_LOCAL, Projections, Representation};
use crate::fe::element::{self, PolarFrame, polar_kinematics};
use crate::fe::mesh::Mesh;
use crate::geometry::Eye;
use crate::modal::{Coverage, Displacement, EvaluationPlan, ExtensionPoint, Location, ShapeSpace};
use crate::params::DomainSupport;
use crate::separable::inner_band_width;
use crate::trial::{Trial, TrialValue, strains};

/// Finite-element shape functions of one basis.
#[derive(Debug, Clone)]
pub struct FeSpace {
    pub mesh: Arc<Mesh>,
    pub representation: Representation,
    /// Each computed family's dofs and the offset of its block in a coefficient vector.
    pub families: Vec<(DofMap, usize)>,
    /// Half-width of the virtual extension's support beyond C4 (θ = ψ ∂X/∂Rd, ψ = 1 on C4).
    pub extension_width: f64,
    /// Every triangle's projections (from the assembly).
    pub projections: Arc<Vec<Projections>>,
}

/// Where one location sits in the mesh: triangle, reference point, mirrored or not.
#[derive(Debug, Clone, Copy)]
struct Sited {
    triangle: usize,
    xi: [f64; 2],
    mirrored: bool,
}

impl FeSpace {
    fn site(&self, at: &Location) -> Result<Sited> {
        let eye: &Eye = &self.mesh.eye;
        let (x, y) = Eye::position(at.r, at.mapped_angle / eye.angle_scale(at.r).s);
        let (triangle, xi) = self
            .mesh
            .locate([x, y.abs()], at.region)
            .ok_or_else(|| VitreousError::invalid("location", format!("the point (r = {:.6}, φ* = {:.6}) is outside the finite-element mesh", at.r, at.mapped_angle)))?;
        Ok(Sited { triangle, xi, mirrored: y < 0.0 })
    }

    /// The displacement at a sited point of each coefficient vector of `vectors`, with its
    /// projections (see [`Self::evaluate_gathered`]).
    fn displacements(&self, sited: &Sited, point: &element::MappedPoint, vectors: &[&[f64]]) -> Vec<Displacement> {
        let mut out = vec![Displacement::default(); vectors.len()];
        let mut gathered = Gathered::default();
        self.gather(sited.triangle, vectors, &mut gathered);
        self.evaluate_gathered(&gathered, sited, point, &mut out);
        out
    }

    /// The local coefficients of each vector of `vectors` on `triangle`, into `into`: read once
    /// for all the points in one triangle (the domain probe's quadrature points, a field grid's
    /// neighbouring points), not once per point.
    fn gather(&self, triangle: usize, vectors: &[&[f64]], into: &mut Gathered) {
        let per_node = self.representation.kinds().len();
        let nodes = self.mesh.triangles[triangle].nodes;
        // Per family (at most the two), the coefficient index of each local dof (None where a
        // condition fixes it).
        let mut slots = [[None; MAX_LOCAL]; 2];
        for ((dofs, offset), slot) in self.families.iter().zip(slots.iter_mut()) {
            for (a, &node) in nodes.iter().enumerate() {
                for component in 0..per_node {
                    slot[a * per_node + component] = dofs.index[node * per_node + component].map(|k| offset + k);
                }
            }
        }
        into.triangle = triangle;
        into.locals.clear();
        into.locals.extend(vectors.iter().map(|c| {
            std::array::from_fn(|f| {
                if f >= self.families.len() {
                    return None;
                }
                let slot = &slots[f];
                let mut local = [0.0; MAX_LOCAL];
                for (value, k) in local.iter_mut().zip(slot) {
                    if let Some(k) = k {
                        *value = c[*k];
                    }
                }
                local.iter().any(|&x| x != 0.0).then_some(local)
            })
        }));
    }

    /// The displacement at a sited point (in the triangle `gathered` was read on) of each
    /// gathered vector, with its projections. Everything is linear in the coefficients, so each
    /// vector's local nodal values are combined first — per component one value and gradient,
    /// one polar transformation, one product with the projections — instead of transforming each
    /// local dof's shape function. Each family's part is mirrored with its parities where the
    /// point is the mirror image.
    fn evaluate_gathered(&self, gathered: &Gathered, sited: &Sited, point: &element::MappedPoint, out: &mut [Displacement]) {
        let projection = &self.projections[gathered.triangle];
        let kinds = self.representation.kinds();
        let per_node = kinds.len();
        let barycentric = [1.0 - sited.xi[0] - sited.xi[1], sited.xi[0], sited.xi[1]];
        let frame = PolarFrame::at(point.x);
        // Π tr ε and Π γ at the point per unit local dof: Σ_p ψ_p (M_p⁻¹B)_pl (column-major 3 × local).
        let mut projected = [[0.0; MAX_LOCAL]; 2];
        for (row, matrix) in projected.iter_mut().zip(projection) {
            for (value, column) in row.iter_mut().zip(matrix.as_slice().chunks_exact(3)) {
                *value = column[0] * barycentric[0] + column[1] * barycentric[1] + column[2] * barycentric[2];
            }
        }
        for (families, total) in gathered.locals.iter().zip(out.iter_mut()) {
            *total = Displacement::default();
            for ((dofs, _), local) in self.families.iter().zip(families) {
                let Some(local) = local else { continue };
                let mut d = Displacement::default();
                for (component, &kind) in kinds.iter().enumerate() {
                    let (mut n, mut gradient) = (0.0, [0.0; 2]);
                    for a in 0..6 {
                        let x = local[a * per_node + component];
                        n += x * point.values[a];
                        gradient[0] += x * point.gradients[a][0];
                        gradient[1] += x * point.gradients[a][1];
                    }
                    let (u, v) = polar_kinematics(kind, &frame, n, gradient);
                    d.u.add_scaled(&u, 1.0);
                    d.v.add_scaled(&v, 1.0);
                }
                let e = strains(frame.r, &d.u, &d.v);
                let combined = |row: &[f64; MAX_LOCAL]| row.iter().zip(local).map(|(p, x)| p * x).sum::<f64>();
                d.projection = [combined(&projected[0]) - (e[0] + e[1]), combined(&projected[1]) - e[2]];
                if sited.mirrored {
                    mirror(&mut d, dofs.family);
                }
                total.add_scaled(&d, 1.0);
            }
        }
    }
}

/// One triangle's local coefficients of a set of vectors ([`FeSpace::gather`]): per vector, per
/// computed family, its local dofs' values (zero where a condition fixes one), None where they
/// all vanish.
#[derive(Debug, Clone, Default)]
struct Gathered {
    triangle: usize,
    locals: Vec<[Option<[f64; MAX_LOCAL]>; 2]>,
}

/// The field at (r, −φ) of a family's shape from its value at (r, φ): u and v with the family's
/// parities, their φ-derivatives with the opposite ones; tr ε has u's parity, γ v's.
fn mirror(d: &mut Displacement, family: Family) {
    let (su, sv) = family.mirror();
    let flip = |t: &mut TrialValue, s: f64| {
        *t = TrialValue { value: s * t.value, d_r: s * t.d_r, d_phi: -s * t.d_phi, d_r_phi: -s * t.d_r_phi };
    };
    flip(&mut d.u, su);
    flip(&mut d.v, sv);
    d.projection = [su * d.projection[0], sv * d.projection[1]];
}

impl ShapeSpace for FeSpace {
    fn dimension(&self) -> usize {
        self.families.iter().map(|(d, _)| d.count).sum()
    }

    fn has_radial(&self) -> bool {
        self.representation == Representation::Cartesian
    }

    fn has_second_derivatives(&self) -> bool {
        false
    }

    fn evaluate(&self, locations: &[Location], vectors: &[&[f64]]) -> Result<Vec<Vec<Displacement>>> {
        locations
            .iter()
            .map(|at| {
                let sited = self.site(at)?;
                let point = self.mesh.map(sited.triangle, sited.xi).ok_or_else(|| VitreousError::NonConvergence("degenerate finite element".into()))?;
                Ok(self.displacements(&sited, &point, vectors))
            })
            .collect()
    }

    fn plan(&self, locations: &[Location]) -> Result<Box<dyn EvaluationPlan>> {
        let points = locations
            .iter()
            .map(|at| {
                let sited = self.site(at)?;
                let point = self.mesh.map(sited.triangle, sited.xi).ok_or_else(|| VitreousError::NonConvergence("degenerate finite element".into()))?;
                Ok((sited, point))
            })
            .collect::<Result<_>>()?;
        Ok(Box::new(FePlan { space: self.clone(), points }))
    }

    /// Over the half mesh (φ ≥ 0): the mirror half follows from the families' symmetry.
    /// θ = ψ ∂X/∂Rd with ψ = 1 on C4, falling linearly to zero at Rd + w into S2 and, with the band
    /// support, at Rd − w1 into S1 (the seed models' band; with the widest, ψ = 1 in all of S1).
    fn extension(&self, vectors: &[&[f64]], support: DomainSupport, visit: &mut dyn FnMut(&ExtensionPoint, &[Displacement])) -> Result<Coverage> {
        let mesh = &self.mesh;
        let rd = mesh.eye.detachment_radius;
        let inner = match support {
            DomainSupport::Widest => f64::INFINITY,
            DomainSupport::Band => inner_band_width(&mesh.eye),
        };
        let hat = |x: [f64; 2]| {
            let beyond = x[0].hypot(x[1]) - rd;
            (1.0 - (beyond / self.extension_width).max(-beyond / inner)).max(0.0)
        };
        let theta: Vec<[f64; 2]> = mesh.nodes.iter().zip(&mesh.theta).map(|(x, t)| [hat(*x) * t[0], hat(*x) * t[1]]).collect();
        let mut shapes = vec![Displacement::default(); vectors.len()];
        let mut gathered = Gathered::default();
        let rule = element::quadrature(element::Rule::Degree4);
        for (t, tri) in mesh.triangles.iter().enumerate() {
            if tri.nodes.iter().all(|&n| theta[n] == [0.0, 0.0]) {
                continue;
            }
            self.gather(t, vectors, &mut gathered);
            for &(xi, eta, w) in &rule {
                let point = mesh.map(t, [xi, eta]).ok_or_else(|| VitreousError::NonConvergence("degenerate finite element".into()))?;
                let mut th = [0.0; 2];
                let mut grad = [[0.0; 2]; 2];
                for (a, &n) in tri.nodes.iter().enumerate() {
                    for i in 0..2 {
                        th[i] += point.values[a] * theta[n][i];
                        for j in 0..2 {
                            grad[i][j] += theta[n][i] * point.gradients[a][j];
                        }
                    }
                }
                let r = point.x[0].hypot(point.x[1]);
                let phi = point.x[1].atan2(point.x[0]);
                let s = mesh.eye.angle_scale(r).s;
                self.evaluate_gathered(&gathered, &Sited { triangle: t, xi: [xi, eta], mirrored: false }, &point, &mut shapes);
                let at = Location { r, mapped_angle: phi * s, region: tri.region };
                visit(&ExtensionPoint { at, weight: w * point.det, theta: th, grad_theta: grad }, &shapes);
            }
        }
        Ok(Coverage::Half)
    }

    fn trials(&self) -> &[Trial] {
        &[]
    }
}

/// A field grid's points sited in the mesh.
#[derive(Debug)]
struct FePlan {
    space: FeSpace,
    points: Vec<(Sited, element::MappedPoint)>,
}

impl EvaluationPlan for FePlan {
    fn for_each(&self, a: &[f64], b: &[f64], visit: &mut dyn FnMut(usize, &Displacement, &Displacement)) {
        let mut both = [Displacement::default(), Displacement::default()];
        let mut gathered = Gathered::default();
        for (k, (sited, point)) in self.points.iter().enumerate() {
            // Neighbouring points of a grid row often share a triangle.
            if k == 0 || gathered.triangle != sited.triangle {
                self.space.gather(sited.triangle, &[a, b], &mut gathered);
            }
            self.space.evaluate_gathered(&gathered, sited, point, &mut both);
            visit(k, &both[0], &both[1]);
        }
    }
}

