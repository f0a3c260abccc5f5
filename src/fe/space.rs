//! Finite-element shapes as a [`ShapeSpace`]: a mode's coefficients are its free nodal values on
//! the half section, one block per computed symmetry family; the other half is the mirror image
//! with the family's parities (u odd, v even for the excited family).

use std::sync::Arc;

use crate::error::{Result, VitreousError};
use crate::fe::assembly::{DofMap, Family, Projections, Representation};
use crate::fe::element::{self, PolarFrame, polar_kinematics};
use crate::fe::mesh::Mesh;
use crate::geometry::Eye;
use crate::modal::{Displacement, EvaluationPlan, Extension, ExtensionPoint, Location, ShapeSpace};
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
    /// projections: the kinematics of every local dof once, then one combination per vector
    /// (each family's part mirrored with its parities where the point is the mirror image).
    fn displacements(&self, sited: &Sited, point: &element::MappedPoint, vectors: &[&[f64]]) -> Vec<Displacement> {
        let projection = &self.projections[sited.triangle];
        let kinds = self.representation.kinds();
        let per_node = kinds.len();
        let nodes = self.mesh.triangles[sited.triangle].nodes;
        let barycentric = [1.0 - sited.xi[0] - sited.xi[1], sited.xi[0], sited.xi[1]];
        let frame = PolarFrame::at(point.x);
        // Per local dof: (u, v) and its projected trace and shear, minus the pointwise ones.
        let local: Vec<(TrialValue, TrialValue, [f64; 2])> = (0..6 * per_node)
            .map(|l| {
                let (a, comp) = (l / per_node, l % per_node);
                let (u, v) = polar_kinematics(kinds[comp], &frame, point.values[a], point.gradients[a]);
                let e = strains(frame.r, &u, &v);
                let projected = [0, 1].map(|slot| (0..3).map(|p| projection[slot][(p, l)] * barycentric[p]).sum::<f64>());
                (u, v, [projected[0] - (e[0] + e[1]), projected[1] - e[2]])
            })
            .collect();
        // Per family: (local dof, coefficient index) of the triangle's free dofs.
        let slots: Vec<(Family, Vec<(usize, usize)>)> = self
            .families
            .iter()
            .map(|(dofs, offset)| (dofs.family, (0..local.len()).filter_map(|l| dofs.index[nodes[l / per_node] * per_node + l % per_node].map(|k| (l, offset + k))).collect()))
            .collect();
        vectors
            .iter()
            .map(|c| {
                let mut total = Displacement::default();
                for (family, free) in &slots {
                    let mut d = Displacement::default();
                    for &(l, k) in free {
                        let (u, v, correction) = &local[l];
                        let value = c[k];
                        if value != 0.0 {
                            d.u.add_scaled(u, value);
                            d.v.add_scaled(v, value);
                            d.projection[0] += value * correction[0];
                            d.projection[1] += value * correction[1];
                        }
                    }
                    if sited.mirrored {
                        mirror(&mut d, *family);
                    }
                    total.add_scaled(&d, 1.0);
                }
                total
            })
            .collect()
    }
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
    fn extension(&self, vectors: &[&[f64]], support: DomainSupport) -> Result<Extension> {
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
        let mut points = Vec::new();
        for (t, tri) in mesh.triangles.iter().enumerate() {
            if tri.nodes.iter().all(|&n| theta[n] == [0.0, 0.0]) {
                continue;
            }
            for (xi, eta, w) in element::quadrature() {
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
                let shapes = self.displacements(&Sited { triangle: t, xi: [xi, eta], mirrored: false }, &point, vectors);
                let at = Location { r, mapped_angle: phi * s, region: tri.region };
                points.push((ExtensionPoint { at, weight: w * point.det, theta: th, grad_theta: grad }, shapes));
            }
        }
        Ok(Extension { points, half: true })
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
        for (k, (sited, point)) in self.points.iter().enumerate() {
            let both = self.space.displacements(sited, point, &[a, b]);
            visit(k, &both[0], &both[1]);
        }
    }
}

