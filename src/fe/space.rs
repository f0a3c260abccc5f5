//! Finite-element shapes as a [`ShapeSpace`]: a mode's coefficients are its free nodal values on
//! the half section, one block per computed symmetry family; the other half is the mirror image
//! with the family's parities (u odd, v even for the excited family).

use std::sync::Arc;

use crate::error::{Result, VitreousError};
use crate::fe::assembly::{Dof, DofMap, Family, MAX_LOCAL, Projections, Representation};
use crate::fe::element::{self, PolarFrame, polar_kinematics};
use crate::fe::mesh::Mesh;
use crate::physics::geometry::inner_band_width;
use crate::modal::{Coverage, Displacement, EvaluationPlan, ExtensionPoint, Location, ShapeSpace, TrialLabel};
use crate::params::{DetachedWall, DomainSupport};
use crate::physics::continuum::{TrialValue, strains};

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
    /// The detached wall's condition (the virtual extension turns a slipping wall's frame).
    pub detached_wall: DetachedWall,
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
        let (triangle, xi, mirrored) = self
            .mesh
            .site(at)
            .ok_or_else(|| VitreousError::invalid("location", format!("the point (r = {:.6}, φ* = {:.6}) is outside the finite-element mesh", at.r, at.mapped_angle)))?;
        Ok(Sited { triangle, xi, mirrored })
    }

    /// The element map of `triangle` at reference point `xi`.
    fn mapped(&self, triangle: usize, xi: [f64; 2]) -> Result<element::MappedPoint> {
        self.mesh.map(triangle, xi).ok_or_else(|| VitreousError::NonConvergence("degenerate finite element".into()))
    }

    /// A location sited in the mesh, with the element map there.
    fn sited_point(&self, at: &Location) -> Result<(Sited, element::MappedPoint)> {
        let sited = self.site(at)?;
        Ok((sited, self.mapped(sited.triangle, sited.xi)?))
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
    /// for all the points in one triangle (the domain probe's quadrature points), not once per
    /// point.
    fn gather(&self, triangle: usize, vectors: &[&[f64]], into: &mut Gathered) {
        let slots = self.local_slots(triangle);
        into.locals.clear();
        into.locals.extend(vectors.iter().map(|c| {
            std::array::from_fn(|f| {
                if f >= self.families.len() {
                    return None;
                }
                let slot = &slots[f];
                let mut local = [0.0; MAX_LOCAL];
                for (value, dof) in local.iter_mut().zip(slot) {
                    if let Some(dof) = dof {
                        *value = dof.weight * c[dof.index];
                    }
                }
                local.iter().any(|&x| x != 0.0).then_some(local)
            })
        }));
    }

    /// What evaluating shapes at a sited point needs of the point alone: its polar frame and Π tr ε,
    /// Π γ there per unit local dof, Σ_p ψ_p (M_p⁻¹B)_pl.
    fn point_shapes<'a>(&self, sited: &Sited, point: &'a element::MappedPoint) -> PointShapes<'a> {
        let barycentric = [1.0 - sited.xi[0] - sited.xi[1], sited.xi[0], sited.xi[1]];
        let mut projected = [[0.0; MAX_LOCAL]; 2];
        for (row, matrix) in projected.iter_mut().zip(&self.projections[sited.triangle]) {
            // Column-major 3 × local.
            for (value, column) in row.iter_mut().zip(matrix.as_slice().chunks_exact(3)) {
                *value = column[0] * barycentric[0] + column[1] * barycentric[1] + column[2] * barycentric[2];
            }
        }
        PointShapes { point, frame: PolarFrame::at(point.x), projected, mirrored: sited.mirrored }
    }

    /// The displacement, with its projections, of one family's local dof values `local` at a
    /// point. Linear in them, so they are combined first — per component one value and gradient,
    /// one polar transformation, one product with the projections — instead of transforming each
    /// local dof's shape function.
    fn local_displacement(&self, at: &PointShapes, family: Family, local: &[f64; MAX_LOCAL]) -> Displacement {
        let per_node = self.representation.kinds().len();
        let nodal = |component: usize| {
            let (mut n, mut gradient) = (0.0, [0.0; 2]);
            for a in 0..6 {
                let x = local[a * per_node + component];
                n += x * at.point.values[a];
                gradient[0] += x * at.point.gradients[a][0];
                gradient[1] += x * at.point.gradients[a][1];
            }
            (n, gradient)
        };
        let combined = |row: &[f64; MAX_LOCAL]| row.iter().zip(local).map(|(p, x)| p * x).sum::<f64>();
        self.displacement_from(at, family, nodal, [combined(&at.projected[0]), combined(&at.projected[1])])
    }

    /// The displacement of a unit value of local dof `l` alone (a plan's term).
    fn unit_displacement(&self, at: &PointShapes, family: Family, l: usize) -> Displacement {
        let per_node = self.representation.kinds().len();
        let (node, own) = (l / per_node, l % per_node);
        let nodal = |component: usize| if component == own { (at.point.values[node], at.point.gradients[node]) } else { (0.0, [0.0; 2]) };
        self.displacement_from(at, family, nodal, [at.projected[0][l], at.projected[1][l]])
    }

    /// The displacement whose Cartesian (or circumferential) components have the value and
    /// gradient `nodal(component)` at the point and whose projections Π tr ε, Π γ are `projected`:
    /// polar kinematics, the projections' differences from the strains, mirrored with the family's
    /// parities where the point is the mirror image.
    fn displacement_from(&self, at: &PointShapes, family: Family, nodal: impl Fn(usize) -> (f64, [f64; 2]), projected: [f64; 2]) -> Displacement {
        let mut d = Displacement::default();
        for (component, &kind) in self.representation.kinds().iter().enumerate() {
            let (n, gradient) = nodal(component);
            let (u, v) = polar_kinematics(kind, &at.frame, n, gradient);
            d.u.add_scaled(&u, 1.0);
            d.v.add_scaled(&v, 1.0);
        }
        let e = strains(at.frame.r, &d.u, &d.v);
        d.projection = [projected[0] - (e[0] + e[1]), projected[1] - e[2]];
        if at.mirrored {
            mirror(&mut d, family);
        }
        d
    }

    /// The displacement at a sited point of each gathered vector (gathered on the point's
    /// triangle: the caller's to keep), the sum of its families' parts.
    fn evaluate_gathered(&self, gathered: &Gathered, sited: &Sited, point: &element::MappedPoint, out: &mut [Displacement]) {
        let at = self.point_shapes(sited, point);
        for (families, total) in gathered.locals.iter().zip(out.iter_mut()) {
            *total = Displacement::default();
            for ((dofs, _), local) in self.families.iter().zip(families) {
                if let Some(local) = local {
                    total.add_scaled(&self.local_displacement(&at, dofs.family, local), 1.0);
                }
            }
        }
    }

    /// The coefficient (and its weight) of each local dof of `triangle`, per computed family (None
    /// where a condition fixes it).
    fn local_slots(&self, triangle: usize) -> [[Option<Dof>; MAX_LOCAL]; 2] {
        let per_node = self.representation.kinds().len();
        let nodes = self.mesh.triangles[triangle].nodes;
        let mut slots = [[None; MAX_LOCAL]; 2];
        for ((dofs, offset), slot) in self.families.iter().zip(slots.iter_mut()) {
            for (a, &node) in nodes.iter().enumerate() {
                for component in 0..per_node {
                    slot[a * per_node + component] = dofs.index[node * per_node + component].map(|d| d.offset(*offset));
                }
            }
        }
        slots
    }
}

/// The point-dependent part of evaluating shapes ([`FeSpace::point_shapes`]).
struct PointShapes<'a> {
    point: &'a element::MappedPoint,
    frame: PolarFrame,
    projected: [[f64; MAX_LOCAL]; 2],
    mirrored: bool,
}

/// One triangle's local coefficients of a set of vectors ([`FeSpace::gather`]): per vector, per
/// computed family, its local dofs' values (zero where a condition fixes one), None where they
/// all vanish.
#[derive(Debug, Clone, Default)]
struct Gathered {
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

impl FeSpace {
    /// The frame turn α at each node for the nodal extension `theta`: with a slipping detached
    /// wall, a wall node's displacement is held along the wall's tangent, which turns at the rate
    /// θ·t about the eye centre C (|P − C| = 1) as θ slides the node along the wall, while the
    /// polar frame about O turns at θ·e_φ/r; α is the difference, so that the carried field keeps
    /// no normal displacement (docs/MODEL.md, "The slip wall"). Zero elsewhere: the polar frame
    /// already keeps u = 0 on C4, and a clamped or free wall holds no direction.
    fn frame_turn(&self, theta: &[[f64; 2]]) -> Vec<f64> {
        let mesh = &self.mesh;
        mesh.nodes
            .iter()
            .zip(&mesh.tags)
            .zip(theta)
            .map(|((&[x, y], tags), t)| {
                if self.detached_wall != DetachedWall::Slip || !tags.wall || tags.attached {
                    return 0.0;
                }
                // the held direction's own turn (DofMap::new holds the node along it; |P − C| = 1)
                let tangent = mesh.eye.wall_tangent([x, y]);
                let along_wall = t[0] * tangent[0] + t[1] * tangent[1];
                let along_polar = (t[0] * -y + t[1] * x) / (x * x + y * y);
                along_wall - along_polar
            })
            .collect()
    }
}

impl ShapeSpace for FeSpace {
    fn dimension(&self) -> usize {
        self.families.iter().map(|(d, _)| d.count).sum()
    }

    fn family_block(&self, symmetric: bool) -> std::ops::Range<usize> {
        let family = if symmetric { Family::Excited } else { Family::Other };
        self.families.iter().find(|(d, _)| d.family == family).map_or(0..self.dimension(), |(d, offset)| *offset..offset + d.count)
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
                let (sited, point) = self.sited_point(at)?;
                Ok(self.displacements(&sited, &point, vectors))
            })
            .collect()
    }

    /// Every point's displacement is linear in the coefficients: the plan keeps, per point, the
    /// displacement of a unit value of each free local dof (the table a field grid's repeats sum,
    /// 12 terms a point, instead of re-evaluating the shapes at every repeat).
    fn plan(&self, locations: &[Location]) -> Result<Box<dyn EvaluationPlan>> {
        let mut offsets = Vec::with_capacity(locations.len() + 1);
        offsets.push(0);
        let mut terms = Vec::with_capacity(locations.len() * MAX_LOCAL);
        for at in locations {
            let (sited, point) = self.sited_point(at)?;
            let shapes = self.point_shapes(&sited, &point);
            for ((dofs, _), slot) in self.families.iter().zip(self.local_slots(sited.triangle)) {
                for (l, dof) in slot.iter().enumerate() {
                    if let Some(Dof { index, weight }) = *dof {
                        let mut term = self.unit_displacement(&shapes, dofs.family, l);
                        if weight != 1.0 {
                            let unit = term;
                            term = Displacement::default();
                            term.add_scaled(&unit, weight);
                        }
                        terms.push((index, term));
                    }
                }
            }
            offsets.push(terms.len());
        }
        Ok(Box::new(FePlan { offsets, terms }))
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
        let frame_turn = self.frame_turn(&theta);
        let mut shapes = vec![Displacement::default(); vectors.len()];
        let mut gathered = Gathered::default();
        let rule = element::quadrature(element::Rule::Degree4);
        for (t, tri) in mesh.triangles.iter().enumerate() {
            if tri.nodes.iter().all(|&n| theta[n] == [0.0, 0.0] && frame_turn[n] == 0.0) {
                continue;
            }
            self.gather(t, vectors, &mut gathered);
            for &(xi, eta, w) in &rule {
                let point = self.mapped(t, [xi, eta])?;
                let mut th = [0.0; 2];
                let mut grad = [[0.0; 2]; 2];
                let (mut turn, mut grad_turn) = (0.0, [0.0; 2]);
                for (a, &n) in tri.nodes.iter().enumerate() {
                    turn += point.values[a] * frame_turn[n];
                    for i in 0..2 {
                        grad_turn[i] += frame_turn[n] * point.gradients[a][i];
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
                visit(&ExtensionPoint { at, weight: w * point.det, theta: th, grad_theta: grad, frame_turn: turn, grad_frame_turn: grad_turn }, &shapes);
            }
        }
        Ok(Coverage::Half)
    }

    fn trial_labels(&self) -> Vec<TrialLabel> {
        Vec::new()
    }
}

/// A field grid's points as sums of unit-coefficient terms ([`FeSpace::plan`]).
#[derive(Debug)]
struct FePlan {
    /// Point k's terms are `terms[offsets[k]..offsets[k + 1]]`.
    offsets: Vec<usize>,
    /// (coefficient index, the displacement of a unit value of it at the point).
    terms: Vec<(usize, Displacement)>,
}

impl EvaluationPlan for FePlan {
    fn for_each(&self, a: &[f64], b: &[f64], visit: &mut dyn FnMut(usize, &Displacement, &Displacement)) {
        for (k, range) in self.offsets.windows(2).enumerate() {
            let (mut da, mut db) = (Displacement::default(), Displacement::default());
            for (i, unit) in &self.terms[range[0]..range[1]] {
                da.add_scaled(unit, a[*i]);
                db.add_scaled(unit, b[*i]);
            }
            visit(k, &da, &db);
        }
    }
}
