//! The mesh of the upper half section (y ≥ 0): a structured macro mesh conforming to the lens
//! plane C1, the wall, the interface C4 and the points O, a, refined locally towards a by
//! newest-vertex bisection, with isoparametric quadratic (P2) geometry, and every triangle split
//! at its centroid (Alfeld split) for the Scott–Vogelius pair.
//!
//! - S1 (r ≤ Rd): rings r_i with nodes at φ = t_j φw(r_i); the rings are graded towards O on
//!   [0, d0] (d0, the eye centre, is a ring: the printed load turns there), uniform on [d0, r_c]
//!   and graded towards Rd on [r_c, Rd] ([`GRADE_RINGS_TO_C4`]); t_j is mildly graded towards
//!   the wall (t = 1); a fan closes O.
//! - S2 (r ≥ Rd): straight rays φ_j = t_j φa from the C4 nodes to the wall, graded towards C4,
//!   each with cells in proportion to its length (the rays shorten to nothing at a), the strips
//!   between neighbouring rays zipped by the position along them; the ray through a has length
//!   zero, so the cells next to it are a fan at a. (Rings up to R0 would invert cells near the
//!   pole, where the arcs and the wall curve oppositely.)
//! - Towards a (where a free wall makes the stresses crack-like): cells bisected until each is
//!   at most h_a (ρ/0.2)^0.8 at distance ρ from a ([`GRADING_RADIUS`]), down to 2^−6 of the macro
//!   cells at a.
//! - Curved edges: wall edges have their midpoint (and any bisection point) on the wall, C4 edges
//!   on the arc r = Rd, at the mean angle about the arc's centre.
//! - The node positions depend smoothly on Rd at fixed counts ([`MeshCounts`]) and a fixed
//!   [`Layout`] (the cells of each ray and the refinement's [`Plan`], made on the central mesh and
//!   replayed): θ = ∂X/∂Rd (by central differences of the positions) is the virtual extension of
//!   the domain form of G.

use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;

use crate::error::{Result, VitreousError};
use crate::fe::bisection::{Bisection, Cell, Plan};
use crate::fe::element::{self, MappedPoint};
use crate::modal::Location;
use crate::physics::geometry::{Eye, Region};

/// Cell counts of a mesh (fixed counts make node positions smooth in Rd).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeshCounts {
    /// Ring cells on [0, d0].
    pub inner: usize,
    /// Ring cells on [d0, r_c].
    pub middle: usize,
    /// Ring cells on [r_c, Rd].
    pub outer: usize,
    /// Angular cells (each ring and C4).
    pub angular: usize,
    /// Cells along the longest S2 ray (the one on the axis, of length δ); a shorter ray has
    /// proportionally fewer ([`Layout::ray_cells`]).
    pub along_rays: usize,
    /// Geometric layers (each half the previous) in the last ring cell before C4 and the last
    /// angular cell before the wall: none by default (bisection grades the mesh at a); the
    /// fallback of [`Mesh::for_size`] for thin detachments on coarse meshes, where the wall is
    /// nearly tangent to the rings near a and the wall edges between the last rings are long.
    pub layers: usize,
    /// Halvings of the cell size at a by local bisection (`refinement_plan`).
    pub halvings_at_a: usize,
}

/// Grading exponents: t^p clusters nodes near t = 0. The rings and the angular lines are graded
/// moderately: the singularity at a is resolved by local bisection ([`refinement_plan`]), and
/// strong tensor grading there (the geometric layers of earlier meshes) made thin cells along
/// the whole of C4 and the wall, which stiffen the nearly incompressible S1 and left the
/// free-wall ω1 1–2 % high at the default mesh.
const GRADE_TO_O: f64 = 1.3;
/// The rings' grading towards C4, where S1 meets the soft detached region and the stresses of S1
/// change fastest across the rings. Measured (fe, 20°, default mesh h = 0.06 against h = 0.03 and
/// 0.02): 1.35 instead of 1.2 takes G_max's mesh error at δ = 0.086 / 0.136 from +1.7 / +1.0 % to
/// +1.0 / +0.35 % and the free-wall ω1's (isotropic S2, δ = 0.236, scikit-fem reference) from
/// 5.9e-4 to 2.8e-4 (of ω1 = 2.136), both still falling monotonically with h. 1.5 does better at h = 0.06 but
/// not on finer meshes: both errors rise again from h = 0.045 to 0.02 (a pre-asymptotic hump).
const GRADE_RINGS_TO_C4: f64 = 1.35;
const GRADE_TO_WALL: f64 = 1.1;
const GRADE_RAYS_TO_C4: f64 = 1.3;
/// Cells along the axis ray per mesh size: S2's lowest modes of the shear-only law converge
/// only like 1/cells across S2 ([`Layout::ray_cells`]), and the rest of the mesh hardly matters
/// to them (fe ω1 at δ = 0.236 with 32 cells along the axis ray: 2.00418 at h = 0.06, 2.00355 at
/// h = 0.03).
const RAY_CELLS_PER_CELL: f64 = 4.0;
/// Geometric layers of the fallback meshes (`MeshCounts::layers`).
const FALLBACK_LAYERS: usize = 3;
/// Halvings of the cell size at a (below the macro mesh's cells there).
const HALVINGS_AT_A: usize = 6;

/// Nodes in [0, 1] clustered towards 1: u_k = 1 − (1 − k/n)^p, and the last cell split into
/// `layers` geometric layers (sizes halving towards 1).
fn graded(n: usize, p: f64, layers: usize) -> Vec<f64> {
    let mut u: Vec<f64> = (0..n).map(|k| 1.0 - (1.0 - k as f64 / n as f64).powf(p)).collect();
    let last = *u.last().expect("n ≥ 1");
    u.extend((1..=layers).map(|k| 1.0 - (1.0 - last) * 0.5_f64.powi(k as i32)));
    u.push(1.0);
    u
}

impl MeshCounts {
    /// Counts for a target edge length `h` (nondimensional) on `eye`.
    pub fn for_size(eye: &Eye, h: f64) -> Self {
        let cells = |length: f64, least: usize| ((length / h).ceil() as usize).max(least);
        let d0 = eye.lens_distance;
        Self {
            inner: cells(d0, 2),
            middle: cells(eye.lens_edge_radius - d0, 2),
            outer: cells(eye.detachment_radius - eye.lens_edge_radius, 2),
            angular: cells(FRAC_PI_2 * eye.lens_edge_radius, 4),
            along_rays: cells(RAY_CELLS_PER_CELL * eye.detachment(), 2),
            layers: 0,
            halvings_at_a: HALVINGS_AT_A,
        }
    }
}

/// The lens distances d0 (over R̄) the ring mesh accepts. For d0 → 0 the eye centre nears O and
/// the wall runs along the rings about O, so the cells between the outer rings and the wall
/// become slivers whose curved edges fold; for large d0 the wall meets the lens plane at a small
/// angle and the cells at the lens edge leave points of the lens plane uncovered. Measured over
/// the δ range and h = 0.06–0.25 ([`Mesh::for_size`] with its refinements; examples/mesh_range.rs):
/// every mesh is valid and covers the lens plane for d0 = 0.3–0.7; some fail at 0.25 and below
/// and at 0.75 and above. The human eye has d0 ≈ 0.44.
pub const LENS_DISTANCE_RANGE: (f64, f64) = (0.3, 0.7);

/// One P2 triangle of the (split) mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    pub nodes: [usize; 6],
    pub region: Region,
}

/// Where a node lies (for boundary conditions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NodeTags {
    /// On the lens plane x = 0.
    pub lens_plane: bool,
    /// On the retina |P − C| = 1.
    pub wall: bool,
    /// On the symmetry axis y = 0.
    pub axis: bool,
    /// On the attached part of the wall (r ≤ Rd) or the lens plane.
    pub attached: bool,
    /// A node of a triangle of S1, and of one of S2 (both: on C4, the interface between them).
    pub in_attached: bool,
    pub in_detached: bool,
}

impl NodeTags {
    /// On C4, the interface between S1 and S2.
    pub fn on_interface(&self) -> bool {
        self.in_attached && self.in_detached
    }
}

/// The half-section mesh.
#[derive(Debug, Clone)]
pub struct Mesh {
    pub eye: Eye,
    pub shape: Shape,
    pub nodes: Vec<[f64; 2]>,
    pub tags: Vec<NodeTags>,
    pub triangles: Vec<Triangle>,
    /// θ = ∂X/∂Rd at every node.
    pub theta: Vec<[f64; 2]>,
    locator: Locator,
}

/// What a mesh covers.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// The eye's half section: S1 and S2 with cell counts `counts` and the cells of each ray and
    /// the refinement towards a (`layout`), as made on this mesh's own eye or replayed from another's.
    Eye { counts: MeshCounts, layout: Layout },
    /// The validation disc of [`Mesh::disc`]: the whole disc |P − C| ≤ 1, one region, held on all
    /// of its wall.
    Disc,
}

/// r of the wall at polar angle φ about O: r² − 2 r d0 cos φ + d0² = 1.
fn wall_radius(d0: f64, phi: f64) -> f64 {
    d0 * phi.cos() + (1.0 - d0 * d0 * phi.sin().powi(2)).sqrt()
}

/// A macro triangle before the split.
struct Macro {
    vertices: [usize; 3],
    region: Region,
}

/// Where a vertex sits in the structured coordinates of each region it belongs to: (r, t) in S1
/// (φ = t φw(r)), (t, s) in S2 (along the ray φ = t φa, s from C4 to the wall). C4 vertices have
/// both; O has (0, t) for any t and a has (t = 1, s) for any s, so those two take the other
/// vertex's t or s.
#[derive(Debug, Clone, Copy)]
struct Vertex {
    attached: Option<[f64; 2]>,
    detached: Option<[f64; 2]>,
}

/// S1's coordinates: φ = t φw(r); the ring's last node lies exactly on C1 (x = 0) or the wall.
fn attached_point(eye: &Eye, r: f64, t: f64) -> [f64; 2] {
    let phi = t * eye.wall_angle(r);
    match (t == 1.0, r <= eye.lens_edge_radius) {
        (true, true) => [0.0, r],
        (true, false) => {
            let on_wall = wall_radius(eye.lens_distance, phi);
            [on_wall * phi.cos(), on_wall * phi.sin()]
        }
        _ => [r * phi.cos(), r * phi.sin()],
    }
}

/// S2's coordinates: the ray at φ = t φa from C4 (s = 0) to the wall (s = 1).
fn detached_point(eye: &Eye, t: f64, s: f64) -> [f64; 2] {
    let phi = t * eye.detachment_point_angle();
    let rd = eye.detachment_radius;
    let r = rd + s * (wall_radius(eye.lens_distance, phi) - rd);
    [r * phi.cos(), r * phi.sin()]
}

/// The topology a mesh keeps when its eye moves (the meshes at Rd ± ε, [`Mesh::moved`]): made on
/// the central eye.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Layout {
    /// Cells along each S2 ray, from φ = 0 towards a: in proportion to the ray's length (at
    /// least one), so the cells along a ray keep about the axis ray's thickness δ/`along_rays`.
    /// Equal counts on every ray made the cells on the short rays near a thinner than the bulge
    /// of their curved C4 edge, which inverted them once the rays had more than a few cells at
    /// large δ — and S2's lowest modes need many (fe ω1 at δ = 0.236, h = 0.06: 1.950, 1.981,
    /// 1.997, 2.004 with 4, 8, 16, 32 cells along the axis ray, converging like 1/cells). They also
    /// made the fan at a a stack of slivers, bisected down to areas of 6e-11 at h = 0.015, where the
    /// shear-only kernel left K + sM too ill-conditioned for the eigensolver (that mesh was refused).
    pub ray_cells: Vec<usize>,
    /// The refinement towards a.
    pub plan: Plan,
}

/// The angular nodes t_j of the rings (t = 1 on the wall or C1; on C4 that node is a).
fn angular_nodes(c: &MeshCounts) -> Vec<f64> {
    graded(c.angular, GRADE_TO_WALL, c.layers)
}

/// [`Layout::ray_cells`] on `eye`.
fn ray_cells(eye: &Eye, c: &MeshCounts) -> Vec<usize> {
    let t = angular_nodes(c);
    let axis = eye.detachment();
    t[..t.len() - 1]
        .iter()
        .map(|&tj| {
            let length = wall_radius(eye.lens_distance, tj * eye.detachment_point_angle()) - eye.detachment_radius;
            ((c.along_rays as f64 * length / axis - 1e-9).ceil() as usize).clamp(1, c.along_rays)
        })
        .collect()
}

/// Vertices (with their coordinates) and macro triangles of the unsplit mesh for `eye`, with
/// `ray_cells` cells along the S2 rays.
fn macro_mesh(eye: &Eye, c: &MeshCounts, ray_cells: &[usize]) -> (Vec<Vertex>, Vec<Macro>) {
    let (d0, rc, rd) = (eye.lens_distance, eye.lens_edge_radius, eye.detachment_radius);
    let mut radii = Vec::new();
    radii.extend((1..=c.inner).map(|k| d0 * (k as f64 / c.inner as f64).powf(GRADE_TO_O)));
    radii.extend((1..=c.middle).map(|k| d0 + (rc - d0) * k as f64 / c.middle as f64));
    radii.extend(graded(c.outer, GRADE_RINGS_TO_C4, c.layers).into_iter().skip(1).map(|u| rc + (rd - rc) * u));
    let nr = radii.len();
    let t = angular_nodes(c);
    let nt = t.len() - 1;
    let mut vertices = vec![Vertex { attached: Some([0.0, 0.0]), detached: None }];
    for (i, &r) in radii.iter().enumerate() {
        for &tj in &t {
            let on_c4 = i + 1 == nr;
            vertices.push(Vertex { attached: Some([r, tj]), detached: on_c4.then_some([tj, 0.0]) });
        }
    }
    let ring = |i: usize, j: usize| 1 + (i - 1) * (nt + 1) + j;
    // Along each ray, clustered towards C4 (s = 0).
    let along: Vec<Vec<f64>> = ray_cells.iter().map(|&m| graded(m, GRADE_RAYS_TO_C4, 0).iter().rev().map(|u| 1.0 - u).collect()).collect();
    let mut first = Vec::with_capacity(nt);
    for (&tj, s) in t[..nt].iter().zip(&along) {
        first.push(vertices.len());
        vertices.extend(s[1..].iter().map(|&sk| Vertex { attached: None, detached: Some([tj, sk]) }));
    }
    let a = ring(nr, nt);
    let ray = |j: usize, k: usize| {
        if j == nt {
            a
        } else if k == 0 {
            ring(nr, j)
        } else {
            first[j] + (k - 1)
        }
    };
    let mut macros = Vec::new();
    let mut push = |v: [usize; 3], region: Region| macros.push(Macro { vertices: v, region });
    for j in 0..nt {
        push([0, ring(1, j), ring(1, j + 1)], Region::Attached);
    }
    for i in 1..nr {
        for j in 0..nt {
            let (p, q, s, u) = (ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
            push([p, q, s], Region::Attached);
            push([p, s, u], Region::Attached);
        }
    }
    for j in 0..nt {
        let m = ray_cells[j];
        if j + 1 == nt {
            for k in 0..m {
                push([ray(j, k), ray(j, k + 1), a], Region::Detached);
            }
            continue;
        }
        // The strip to the next ray, zipped: advance along whichever ray's next node lies
        // nearer C4 (equal counts give the usual pairs of triangles per quadrilateral).
        let (next, s, s_next) = (ray_cells[j + 1], &along[j], &along[j + 1]);
        let (mut k, mut l) = (0, 0);
        while k < m || l < next {
            if k == m || (l < next && s_next[l + 1] <= s[k + 1]) {
                push([ray(j, k), ray(j + 1, l + 1), ray(j + 1, l)], Region::Detached);
                l += 1;
            } else {
                push([ray(j, k), ray(j, k + 1), ray(j + 1, l)], Region::Detached);
                k += 1;
            }
        }
    }
    let position = |v: &Vertex| vertex_position(eye, v);
    // Counter-clockwise orientation.
    for tri in &mut macros {
        let [p, q, s] = tri.vertices.map(|v| position(&vertices[v]));
        if (q[0] - p[0]) * (s[1] - p[1]) - (q[1] - p[1]) * (s[0] - p[0]) < 0.0 {
            tri.vertices.swap(1, 2);
        }
    }
    (vertices, macros)
}

/// How an edge is drawn: straight (interior edges: on straight Alfeld-split triangles the
/// divergence of P2 fields is exactly P1, the Scott–Vogelius pair, which keeps the shear-only
/// law's kernel exact, fe/model.rs), or along the wall or C4, where its P2 midpoint and any
/// bisection point lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum EdgeShape {
    #[default]
    Chord,
    Wall,
    Interface,
}

/// The shape of the macro edge between `p` and `q`: on the wall when both ends are at t = 1 in
/// S1 (beyond the lens plane) or at s = 1 in S2, on C4 when both are at r = Rd.
fn edge_shape(eye: &Eye, p: &Vertex, q: &Vertex, region: Region) -> EdgeShape {
    let rd = eye.detachment_radius;
    match region {
        Region::Attached => {
            let ([rp, tp], [rq, tq]) = (p.attached.expect("S1 vertex"), q.attached.expect("S1 vertex"));
            if rp == rd && rq == rd {
                EdgeShape::Interface
            } else if tp == 1.0 && tq == 1.0 && 0.5 * (rp + rq) > eye.lens_edge_radius {
                EdgeShape::Wall
            } else {
                EdgeShape::Chord
            }
        }
        Region::Detached => {
            let coordinates = |v: &Vertex| v.detached.or(v.attached.map(|[_, t]| [t, 0.0])).expect("S2 vertex");
            let ([tp, sp], [tq, sq]) = (coordinates(p), coordinates(q));
            // a (t = 1) lies on the wall and on C4: its partner says which edge this is.
            let (sp, sq) = if tp == 1.0 {
                (sq, sq)
            } else if tq == 1.0 {
                (sp, sp)
            } else {
                (sp, sq)
            };
            match (sp, sq) {
                (1.0, 1.0) => EdgeShape::Wall,
                (0.0, 0.0) => EdgeShape::Interface,
                _ => EdgeShape::Chord,
            }
        }
    }
}

/// The point halfway along an edge drawn as `shape` from `p` to `q`: the chord's midpoint, or
/// the point of the wall (about its centre C) or of C4 (about O) at the mean angle.
fn halfway(eye: &Eye, shape: EdgeShape, p: [f64; 2], q: [f64; 2]) -> [f64; 2] {
    let mean_angle = |centre: f64| 0.5 * (p[1].abs().atan2(p[0] - centre) + q[1].abs().atan2(q[0] - centre));
    match shape {
        EdgeShape::Chord => [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])],
        EdgeShape::Wall => {
            let angle = mean_angle(eye.lens_distance);
            [eye.lens_distance + angle.cos(), angle.sin()]
        }
        EdgeShape::Interface => {
            let angle = mean_angle(0.0);
            [eye.detachment_radius * angle.cos(), eye.detachment_radius * angle.sin()]
        }
    }
}

/// Local refinement towards a: a cell at distance ρ from a (its nearest vertex's) is bisected
/// until it is no longer than h_a (ρ/R)^(1−μ), h_a the macro mesh's cells at a (∝ h), R =
/// `GRADING_RADIUS`, 1 − μ = `GRADING_EXPONENT`, and no shorter than h_a/2^halvings. Where the
/// retina changes from attached to detached (a free wall) the stresses at a are singular like a
/// crack tip's (displacements ~ ρ^(1/2)); a mesh graded like this with μ < 1/4 keeps P2's order
/// there (Babuška's graded meshes), and since every size scales with h the error falls with h
/// (a fixed ratio size/ρ stalled: the free-wall ω1 error stayed at 3e-4 from h = 0.06 to 0.03).
/// Measured against scikit-fem (tests/fe.rs, isotropic S2, free wall): ω1 to 2.8e-4 at δ = 0.236,
/// 1.2e-4 at h = 0.03.
const GRADING_RADIUS: f64 = 0.2;
const GRADING_EXPONENT: f64 = 0.8;

/// The refinement stops after the pass that takes the cell count past this multiple of the
/// macro mesh's: for a thin detachment (δ ≲ 0.05) the wall, C4 and the rings meet at a at a few
/// degrees, the cells there are slivers, and grading them to 2^−6 would multiply the mesh
/// (measured with a fixed ratio size/ρ = 0.7: 50 k nodes instead of 8 k at δ = 0.01, h = 0.06);
/// the regular range (δ = 0.1–0.45) completes every halving within it.
const REFINEMENT_BUDGET: f64 = 2.0;

/// The refinement towards a of the macro mesh, on the central eye (`Mesh::new` replays it on
/// the meshes at Rd ± ε).
fn refinement_plan(eye: &Eye, counts: &MeshCounts, ray_cells: &[usize]) -> Result<Plan> {
    let (vertices, macros) = macro_mesh(eye, counts, ray_cells);
    let (mut cells, rotations) = bisection(eye, &vertices, &macros, None);
    let a = attached_point(eye, eye.detachment_radius, 1.0);
    let distance = |x: [f64; 2]| distance_between(x, a);
    let longest = |mesh: &Bisection<EdgeShape>, v: [usize; 3]| (0..3).map(|k| distance_between(mesh.points[v[k]], mesh.points[v[(k + 1) % 3]])).fold(0.0, f64::max);
    let at_a = cells.cells().filter(|(_, c)| c.vertices.iter().any(|&v| distance(cells.points[v]) == 0.0)).map(|(_, c)| longest(&cells, c.vertices)).fold(0.0, f64::max);
    let finest = at_a * 0.5_f64.powi(counts.halvings_at_a as i32);
    let place = |shape, p, q| halfway(eye, shape, p, q);
    let target = |near: f64| (at_a * (near / GRADING_RADIUS).powf(GRADING_EXPONENT)).max(finest);
    let mut refined = Vec::new();
    let budget = REFINEMENT_BUDGET * macros.len() as f64;
    while (cells.cells().count() as f64) < budget {
        let marked: Vec<usize> = cells
            .cells()
            .filter(|(_, c)| {
                let near = c.vertices.iter().map(|&v| distance(cells.points[v])).fold(f64::INFINITY, f64::min);
                longest(&cells, c.vertices) > target(near) * (1.0 + 1e-9)
            })
            .map(|(k, _)| k)
            .collect();
        if marked.is_empty() {
            break;
        }
        for k in marked {
            if cells.is_live(k) {
                cells.refine(k, &place)?;
                refined.push(k);
            }
        }
    }
    Ok(Plan { rotations, refined })
}

fn distance_between(p: [f64; 2], q: [f64; 2]) -> f64 {
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// The macro mesh as a triangulation under bisection, with its edges' shapes.
fn bisection(eye: &Eye, vertices: &[Vertex], macros: &[Macro], rotations: Option<&[usize]>) -> (Bisection<EdgeShape>, Vec<usize>) {
    let points = vertices.iter().map(|v| vertex_position(eye, v)).collect();
    let cells: Vec<Cell> = macros.iter().map(|m| Cell { vertices: m.vertices, region: m.region }).collect();
    Bisection::new(points, &cells, rotations, |p, q, region| edge_shape(eye, &vertices[p], &vertices[q], region))
}

fn vertex_position(eye: &Eye, v: &Vertex) -> [f64; 2] {
    match (v.attached, v.detached) {
        (Some([r, t]), _) => attached_point(eye, r, t),
        (None, Some([t, s])) => detached_point(eye, t, s),
        (None, None) => unreachable!("every vertex belongs to a region"),
    }
}

impl Mesh {
    /// The split P2 mesh of `eye` with counts `counts`, with θ = ∂X/∂Rd.
    pub fn new(eye: &Eye, counts: MeshCounts) -> Result<Self> {
        let ray_cells = ray_cells(eye, &counts);
        let plan = refinement_plan(eye, &counts, &ray_cells)?;
        Self::with_layout(eye, counts, Layout { ray_cells, plan })
    }

    /// The same cells on another eye (another δ): the same counts and refinement, so the node
    /// positions move smoothly (two static solutions a small step apart, the compliance method).
    pub fn moved(&self, eye: &Eye) -> Result<Self> {
        match &self.shape {
            Shape::Eye { counts, layout } => Self::with_layout(eye, *counts, layout.clone()),
            Shape::Disc => Err(VitreousError::invalid("detachment", "the validation disc has no detachment to move")),
        }
    }

    fn with_layout(eye: &Eye, counts: MeshCounts, layout: Layout) -> Result<Self> {
        let (nodes, triangles) = Self::split(eye, &counts, &layout)?;
        // θ by central differences of the node positions at Rd ± ε (same topology). ε is far
        // inside the geometric limits r_c < Rd < R0 even at the ends of the accepted range.
        let eps = 1e-6 * eye.detachment().min(eye.detachment_radius - eye.lens_edge_radius);
        let shifted = |by: f64| Eye { detachment_radius: eye.detachment_radius + by, ..*eye };
        let (plus, _) = Self::split(&shifted(eps), &counts, &layout)?;
        let (minus, _) = Self::split(&shifted(-eps), &counts, &layout)?;
        let theta = plus.iter().zip(&minus).map(|(p, q)| [(p[0] - q[0]) / (2.0 * eps), (p[1] - q[1]) / (2.0 * eps)]).collect();
        let d0 = eye.lens_distance;
        let rd = eye.detachment_radius;
        let mut tags: Vec<NodeTags> = nodes
            .iter()
            .map(|x| {
                let lens_plane = x[0].abs() < 1e-12;
                let wall = ((x[0] - d0).hypot(x[1]) - 1.0).abs() < 1e-10;
                NodeTags { lens_plane, wall, axis: x[1].abs() < 1e-12, attached: lens_plane || (wall && x[0].hypot(x[1]) <= rd + 1e-12), in_attached: false, in_detached: false }
            })
            .collect();
        for t in &triangles {
            for &n in &t.nodes {
                match t.region {
                    Region::Attached => tags[n].in_attached = true,
                    Region::Detached => tags[n].in_detached = true,
                }
            }
        }
        check_orientation(&nodes, &triangles)?;
        let locator = Locator::new(&nodes, &triangles);
        Ok(Self { eye: *eye, shape: Shape::Eye { counts, layout }, nodes, tags, triangles, theta, locator })
    }

    /// The validation disc (docs/VALIDATION.md, "Against measurements and exact solutions"): the
    /// upper half of the whole disc |P − C| ≤ 1 about the eye centre C of `eye`, one homogeneous
    /// region (S1's material) held on all of its wall — no lens plane, no detachment — with
    /// edges of about `h`. Under the eye's rotation load its only moving modes are the torsional
    /// ones, v = J₁(j_n ρ) about C with J₁(j_n) = 0, and its wall shear has a closed form
    /// (tests/disc.rs against tests/fixtures/disc/). θ is zero: it has no detachment to extend.
    ///
    /// Rings ρ_i = i/n about C, each with ⌈πρ_i/h⌉ (≥ 2) equal arcs, neighbouring rings zipped
    /// by angle; a fan closes C; wall edges have their midpoints on the wall.
    pub fn disc(eye: &Eye, h: f64) -> Result<Self> {
        if !(h.is_finite() && h > 0.0 && h <= 0.5) {
            return Err(VitreousError::invalid("mesh_size", format!("the validation disc needs a mesh size in (0, 0.5] (got {h})")));
        }
        let c = eye.lens_distance;
        let rings = (1.0 / h).ceil() as usize;
        let arcs = |i: usize| ((std::f64::consts::PI * i as f64 / (rings as f64 * h)).ceil() as usize).max(2);
        let mut points = vec![[c, 0.0]];
        // first[i]: the index of ring i's vertex at angle 0 (ring 0 is C alone).
        let mut first = vec![0];
        for i in 1..=rings {
            first.push(points.len());
            let rho = i as f64 / rings as f64;
            points.extend((0..=arcs(i)).map(|k| {
                let angle = std::f64::consts::PI * k as f64 / arcs(i) as f64;
                [c + rho * angle.cos(), rho * angle.sin()]
            }));
        }
        let mut cells = Vec::new();
        for i in 1..=rings {
            let (outer, m_out) = (first[i], arcs(i));
            if i == 1 {
                cells.extend((0..m_out).map(|k| ([0, outer + k, outer + k + 1], Region::Attached)));
                continue;
            }
            let (inner, m_in) = (first[i - 1], arcs(i - 1));
            let (mut a, mut b) = (0, 0);
            while a < m_in || b < m_out {
                // Advance on the ring whose next vertex comes first in angle.
                if b < m_out && (a == m_in || (b + 1) as f64 / m_out as f64 <= (a + 1) as f64 / m_in as f64) {
                    cells.push(([inner + a, outer + b, outer + b + 1], Region::Attached));
                    b += 1;
                } else {
                    cells.push(([inner + a, outer + b, inner + a + 1], Region::Attached));
                    a += 1;
                }
            }
        }
        let on_wall = |k: usize| k >= first[rings];
        let (nodes, triangles) = alfeld_split(points, &cells, |i, j, p, q| {
            let shape = if on_wall(i) && on_wall(j) { EdgeShape::Wall } else { EdgeShape::Chord };
            halfway(eye, shape, p, q)
        });
        let tags = nodes
            .iter()
            .map(|x| {
                let wall = ((x[0] - c).hypot(x[1]) - 1.0).abs() < 1e-10;
                NodeTags { lens_plane: false, wall, axis: x[1].abs() < 1e-12, attached: wall, in_attached: true, in_detached: false }
            })
            .collect();
        check_orientation(&nodes, &triangles)?;
        let locator = Locator::new(&nodes, &triangles);
        let theta = vec![[0.0; 2]; nodes.len()];
        Ok(Self { eye: *eye, shape: Shape::Disc, nodes, tags, triangles, theta, locator })
    }

    /// The mesh for target edge length `h`: [`MeshCounts::for_size`], refined where that leaves an
    /// inverted cell. Near a the wall meets the rings at an angle that vanishes with δ, so a thin
    /// detachment on a coarse mesh (δ = 0.001 with h ≥ 0.12) has slivers whose curved edges fold
    /// them; doubling the ring cells on [r_c, Rd] (then the angular and ray cells) mends them,
    /// and where that does not suffice (δ = 0.001 at h = 0.25), geometric layers towards C4 and
    /// the wall shorten the wall edges between the last rings.
    pub fn for_size(eye: &Eye, h: f64) -> Result<Self> {
        let base = MeshCounts::for_size(eye, h);
        let mut failure = None;
        let refinements = [(1, 1, 1), (2, 1, 1), (2, 2, 1), (4, 2, 2), (4, 4, 2)];
        for (layers, (outer, angular, rays)) in [0, FALLBACK_LAYERS, 2 * FALLBACK_LAYERS].into_iter().flat_map(|l| refinements.map(|r| (l, r))) {
            let counts = MeshCounts { outer: outer * base.outer, angular: angular * base.angular, along_rays: rays * base.along_rays, layers, ..base };
            match Self::new(eye, counts) {
                Ok(mesh) => return Ok(mesh),
                Err(e) => failure = Some(e),
            }
        }
        Err(VitreousError::invalid(
            "mesh_size",
            format!("no valid finite-element mesh of size {h} at δ = {:.4} ({}); use a smaller mesh size", eye.detachment(), failure.map_or_else(String::new, |e| e.to_string())),
        ))
    }

    /// Node positions and P2 triangles of `layout` and the Alfeld split (node order independent
    /// of Rd).
    fn split(eye: &Eye, counts: &MeshCounts, layout: &Layout) -> Result<(Vec<[f64; 2]>, Vec<Triangle>)> {
        let (vertices, macros) = macro_mesh(eye, counts, &layout.ray_cells);
        let (mut cells, _) = bisection(eye, &vertices, &macros, Some(&layout.plan.rotations));
        let place = |shape, p, q| halfway(eye, shape, p, q);
        for &k in &layout.plan.refined {
            if !cells.is_live(k) {
                return Err(VitreousError::NonConvergence("the mesh refinement towards a cannot be replayed".into()));
            }
            cells.refine(k, &place)?;
        }
        let live: Vec<([usize; 3], Region)> = cells.cells().map(|(_, c)| (c.vertices, c.region)).collect();
        Ok(alfeld_split(cells.points.clone(), &live, |i, j, p, q| halfway(eye, cells.shape(i, j), p, q)))
    }

    /// The six node positions of triangle `t`.
    pub fn geometry(&self, t: usize) -> [[f64; 2]; 6] {
        self.triangles[t].nodes.map(|n| self.nodes[n])
    }

    /// The cell of the half mesh holding location `at` (either half of the section: a point with
    /// φ < 0 is sited at its mirror image), its reference coordinates, and whether it was mirrored.
    pub fn site(&self, at: &Location) -> Option<(usize, [f64; 2], bool)> {
        let (x, y) = Eye::position(at.r, at.mapped_angle / self.eye.angle_scale(at.r).s);
        self.locate([x, y.abs()], at.region).map(|(t, xi)| (t, xi, y < 0.0))
    }

    /// The triangle of `region` containing point `x` (y ≥ 0) and its reference coordinates; a
    /// point just outside the curved boundary (the P2 wall is exact to O(h³)) is taken from the
    /// nearest triangle, at the nearest point of its edges. "Just outside" is measured in physical
    /// distance (below [`BOUNDARY_GAP`] of the cell), not in reference coordinates: the thin cells where the
    /// wall is nearly tangent to the rings put a wall point 3e-6 outside at −1.6e-3 in ξ.
    pub fn locate(&self, x: [f64; 2], region: Region) -> Option<(usize, [f64; 2])> {
        let candidates: Vec<usize> = self.locator.candidates(x).iter().copied().filter(|&t| self.triangles[t].region == region).collect();
        // Inside a cell: the common case. First one Newton solve from the centroid per cell whose
        // straight-sided triangle is near the point (the curved edges bulge by O(h²), far less
        // than the margin); then, should that find none (Newton can diverge from the centroid on a
        // curved sliver), every start of the full inverse map.
        let near = |t: usize| {
            let [a, b, c] = [0, 1, 2].map(|k| self.nodes[self.triangles[t].nodes[k]]);
            let det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
            let l1 = ((x[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (x[1] - a[1])) / det;
            let l2 = ((b[0] - a[0]) * (x[1] - a[1]) - (x[0] - a[0]) * (b[1] - a[1])) / det;
            element::outside(&[l1, l2]) <= 0.5
        };
        let first = candidates
            .iter()
            .filter(|&&t| near(t))
            .find_map(|&t| element::newton_inverse(&self.geometry(t), x, [1.0 / 3.0, 1.0 / 3.0]).filter(|xi| element::outside(xi) <= 0.0).map(|xi| (t, xi)));
        if first.is_some() {
            return first;
        }
        for &t in &candidates {
            if let Some(xi) = element::inverse_map(&self.geometry(t), x, f64::INFINITY)
                && element::outside(&xi) <= 0.0
            {
                return Some((t, xi));
            }
        }
        // Just outside the P2 boundary: the nearest edge point of the nearest cell (relative to its
        // diameter). The costly search runs only for such points, and only in the cells that can
        // be the nearest: a curved edge lies within its bulge (|midpoint node − chord midpoint|)
        // of its chord, so the distance to a cell's edges is its chords' ± the largest bulge.
        let bounds: Vec<(usize, f64, f64, f64)> = candidates
            .iter()
            .map(|&t| {
                let g = self.geometry(t);
                let diameter = diameter(&g);
                let (chords, bulge) = [(0, 1, 3), (1, 2, 4), (2, 0, 5)].iter().fold((f64::INFINITY, 0.0_f64), |(d, b), &(i, j, m)| {
                    let middle = [0.5 * (g[i][0] + g[j][0]), 0.5 * (g[i][1] + g[j][1])];
                    (d.min(segment_distance(x, g[i], g[j])), b.max(distance_between(g[m], middle)))
                });
                (t, diameter, (chords - bulge) / diameter, (chords + bulge) / diameter)
            })
            .collect();
        let ceiling = bounds.iter().map(|b| b.3).fold(f64::INFINITY, f64::min);
        let mut best: Option<(f64, usize, [f64; 2])> = None;
        for &(t, diameter, _, _) in bounds.iter().filter(|b| b.2 <= ceiling) {
            let (distance, nearest) = self.nearest_on_edges(t, x);
            let gap = distance / diameter;
            if best.is_none_or(|b| gap < b.0) {
                best = Some((gap, t, nearest));
            }
        }
        best.filter(|b| b.0 < BOUNDARY_GAP).map(|(_, t, xi)| (t, xi))
    }

    /// The point of triangle `t`'s edges nearest to `x` in physical space: its distance and
    /// reference coordinates (each edge sampled, then refined by golden-section search).
    fn nearest_on_edges(&self, t: usize, x: [f64; 2]) -> (f64, [f64; 2]) {
        let edges: [fn(f64) -> [f64; 2]; 3] = [|s| [s, 0.0], |s| [1.0 - s, s], |s| [0.0, 1.0 - s]];
        let distance = |xi: [f64; 2]| self.map(t, xi).map_or(f64::INFINITY, |m| (m.x[0] - x[0]).hypot(m.x[1] - x[1]));
        let mut best = (f64::INFINITY, [1.0 / 3.0, 1.0 / 3.0]);
        const SAMPLES: usize = 16;
        for edge in edges {
            let at = |s: f64| distance(edge(s));
            let k = (0..=SAMPLES).min_by(|&i, &j| at(i as f64 / SAMPLES as f64).total_cmp(&at(j as f64 / SAMPLES as f64))).unwrap_or(0);
            let (mut lo, mut hi) = ((k.saturating_sub(1)) as f64 / SAMPLES as f64, ((k + 1).min(SAMPLES)) as f64 / SAMPLES as f64);
            let golden = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..40 {
                let (a, b) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
                if at(a) < at(b) { hi = b } else { lo = a }
            }
            let s = 0.5 * (lo + hi);
            if at(s) < best.0 {
                best = (at(s), edge(s));
            }
        }
        best
    }

    /// The map of triangle `t` at reference point `xi`.
    pub fn map(&self, t: usize, xi: [f64; 2]) -> Option<MappedPoint> {
        element::map(&self.geometry(t), xi[0], xi[1])
    }
}

/// An error unless every cell's map has a positive Jacobian at every quadrature point.
fn check_orientation(nodes: &[[f64; 2]], triangles: &[Triangle]) -> Result<()> {
    for t in triangles {
        let p: [[f64; 2]; 6] = t.nodes.map(|n| nodes[n]);
        for &(xi, eta, _) in &element::quadrature(element::Rule::Degree6) {
            if !element::map(&p, xi, eta).is_some_and(|m| m.det > 0.0) {
                return Err(VitreousError::NonConvergence("the finite-element mesh has an inverted cell; use a smaller mesh size".into()));
            }
        }
    }
    Ok(())
}

/// The P2 triangles of straight or curved macro cells (`cells`: vertices and region over
/// `points`) with every cell split at its centroid (Alfeld split, for the Scott–Vogelius pair):
/// `midpoint(i, j, p, q)` places the node halfway along the edge between vertices i and j (at p
/// and q), on the curve that edge follows. Nodes are numbered in the order of `cells`.
fn alfeld_split(points: Vec<[f64; 2]>, cells: &[([usize; 3], Region)], midpoint: impl Fn(usize, usize, [f64; 2], [f64; 2]) -> [f64; 2]) -> (Vec<[f64; 2]>, Vec<Triangle>) {
    let mut nodes = points;
    let mut edges: HashMap<(usize, usize), usize> = HashMap::new();
    let mut triangles = Vec::with_capacity(3 * cells.len());
    for &(v, region) in cells {
        let mut mid = [0usize; 3];
        for (e, (i, j)) in [(0, 1), (1, 2), (2, 0)].into_iter().enumerate() {
            let key = (v[i].min(v[j]), v[i].max(v[j]));
            mid[e] = *edges.entry(key).or_insert_with(|| {
                nodes.push(midpoint(v[i], v[j], nodes[v[i]], nodes[v[j]]));
                nodes.len() - 1
            });
        }
        let geometry: [[f64; 2]; 6] = [nodes[v[0]], nodes[v[1]], nodes[v[2]], nodes[mid[0]], nodes[mid[1]], nodes[mid[2]]];
        let at = |xi: f64, eta: f64| {
            let (n, _) = element::shape(xi, eta);
            let mut x = [0.0; 2];
            for a in 0..6 {
                x[0] += n[a] * geometry[a][0];
                x[1] += n[a] * geometry[a][1];
            }
            x
        };
        let third = 1.0 / 3.0;
        let centroid = nodes.len();
        nodes.push(at(third, third));
        // Midpoints of the vertex–centroid edges, in the macro element's map.
        let reference = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
        let spokes: Vec<usize> = reference
            .iter()
            .map(|r| {
                nodes.push(at(0.5 * (r[0] + third), 0.5 * (r[1] + third)));
                nodes.len() - 1
            })
            .collect();
        for k in 0..3 {
            let l = (k + 1) % 3;
            triangles.push(Triangle { nodes: [v[k], v[l], centroid, mid[k], spokes[l], spokes[k]], region });
        }
    }
    (nodes, triangles)
}

/// How far a point on the true boundary may lie outside the P2 boundary and still be located (in
/// the nearest cell, at its nearest edge point), as a fraction of that cell's diameter: the P2
/// chord error of the wall and of C4 is a small fraction of the cell (O(h³) against h), up to
/// 3e-3 of R̄ for the long wall edges of the coarsest accepted mesh.
const BOUNDARY_GAP: f64 = 0.02;

/// The largest distance between two of a cell's six nodes.
fn diameter(g: &[[f64; 2]; 6]) -> f64 {
    g.iter().flat_map(|&p| g.iter().map(move |&q| distance_between(p, q))).fold(0.0, f64::max)
}

/// The distance from `x` to the segment from `a` to `b`.
fn segment_distance(x: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (d, w) = ([b[0] - a[0], b[1] - a[1]], [x[0] - a[0], x[1] - a[1]]);
    let s = ((w[0] * d[0] + w[1] * d[1]) / (d[0] * d[0] + d[1] * d[1])).clamp(0.0, 1.0);
    (w[0] - s * d[0]).hypot(w[1] - s * d[1])
}

/// A uniform bucket grid over the triangles' bounding boxes, for point location.
#[derive(Debug, Clone)]
struct Locator {
    origin: [f64; 2],
    cell: f64,
    columns: usize,
    rows: usize,
    buckets: Vec<Vec<usize>>,
}

impl Locator {
    fn new(nodes: &[[f64; 2]], triangles: &[Triangle]) -> Self {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in nodes {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let side = ((triangles.len() as f64).sqrt().ceil() as usize).max(1);
        let cell = ((hi[0] - lo[0]).max(hi[1] - lo[1]) / side as f64).max(1e-12);
        let columns = ((hi[0] - lo[0]) / cell).ceil() as usize + 1;
        let rows = ((hi[1] - lo[1]) / cell).ceil() as usize + 1;
        let mut buckets = vec![Vec::new(); columns * rows];
        for (t, tri) in triangles.iter().enumerate() {
            let (mut a, mut b) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for &n in &tri.nodes {
                for k in 0..2 {
                    a[k] = a[k].min(nodes[n][k]);
                    b[k] = b[k].max(nodes[n][k]);
                }
            }
            // Curved edges bulge at most a little beyond their nodes' box: widen by a fraction.
            let pad = 0.1 * (b[0] - a[0]).max(b[1] - a[1]) + 1e-9;
            let (c0, c1) = (((a[0] - pad - lo[0]) / cell).floor().max(0.0) as usize, (((b[0] + pad - lo[0]) / cell).floor() as usize).min(columns - 1));
            let (r0, r1) = (((a[1] - pad - lo[1]) / cell).floor().max(0.0) as usize, (((b[1] + pad - lo[1]) / cell).floor() as usize).min(rows - 1));
            for r in r0..=r1 {
                for c in c0..=c1 {
                    buckets[r * columns + c].push(t);
                }
            }
        }
        Self { origin: lo, cell, columns, rows, buckets }
    }

    fn candidates(&self, x: [f64; 2]) -> &[usize] {
        let c = (((x[0] - self.origin[0]) / self.cell).floor().max(0.0) as usize).min(self.columns - 1);
        let r = (((x[1] - self.origin[1]) / self.cell).floor().max(0.0) as usize).min(self.rows - 1);
        &self.buckets[r * self.columns + c]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Metric;

    fn mesh(delta: f64, h: f64) -> Mesh {
        let eye = Eye::new(4.8 / 11.0, delta, Metric::True).unwrap();
        Mesh::new(&eye, MeshCounts::for_size(&eye, h)).unwrap()
    }

    #[test]
    fn the_mesh_covers_the_half_section_and_each_region_exactly() {
        // The isoparametric wall and C4 are exact to O(h³) per edge: the areas converge at 4th order.
        for delta in [0.036, 0.236, 0.436] {
            let errors: Vec<[f64; 2]> = [0.08, 0.04]
                .iter()
                .map(|&h| {
                    let m = mesh(delta, h);
                    let d0 = m.eye.lens_distance;
                    // Area of the half section: (π − (acos d0 − d0 sqrt(1 − d0²)))/2; of its S2 part: ∫ r φw(r) dr over [Rd, R0].
                    let exact = 0.5 * (std::f64::consts::PI - (d0.acos() - d0 * (1.0 - d0 * d0).sqrt()));
                    let rule = crate::physics::geometry::radial_rule(&m.eye, Region::Detached, 48);
                    let s2: f64 = rule.iter().map(|&(r, w)| w * r * m.eye.wall_angle(r)).sum();
                    let mut area = [0.0; 2];
                    for (t, tri) in m.triangles.iter().enumerate() {
                        for &(xi, eta, w) in &element::quadrature(element::Rule::Degree6) {
                            area[usize::from(tri.region == Region::Detached)] += w * m.map(t, [xi, eta]).unwrap().det;
                        }
                    }
                    [(area[0] + area[1] - exact).abs() / exact, (area[1] - s2).abs() / s2]
                })
                .collect();
            for k in 0..2 {
                assert!(errors[1][k] < 2e-6, "δ {delta}: relative area error {:e}", errors[1][k]);
                assert!(errors[1][k] < errors[0][k] / 8.0 || errors[1][k] < 1e-10, "δ {delta}: area errors {:e} → {:e}", errors[0][k], errors[1][k]);
            }
        }
    }

    #[test]
    fn theta_moves_c4_by_one_unit_and_slides_along_the_boundary() {
        let m = mesh(0.236, 0.08);
        let rd = m.eye.detachment_radius;
        for (x, (th, tag)) in m.nodes.iter().zip(m.theta.iter().zip(&m.tags)) {
            let r = x[0].hypot(x[1]);
            if (r - rd).abs() < 1e-10 {
                let radial = (th[0] * x[0] + th[1] * x[1]) / r;
                assert!((radial - 1.0).abs() < 1e-6, "θ·e_r = {radial} on C4");
            }
            if tag.lens_plane {
                assert!(th[0].abs() < 1e-9, "θ leaves the lens plane");
            }
            if tag.axis {
                assert!(th[1].abs() < 1e-9, "θ leaves the axis");
            }
            if tag.wall {
                let normal = [x[0] - m.eye.lens_distance, x[1]];
                assert!((th[0] * normal[0] + th[1] * normal[1]).abs() < 1e-6, "θ leaves the wall");
            }
        }
    }

    #[test]
    fn a_point_just_outside_the_wall_goes_to_the_nearest_cell_of_every_candidate() {
        // The bulge bound only skips cells that cannot be the nearest: the search over every
        // candidate cell (as before the bound) picks the same cell and point.
        let m = mesh(0.236, 0.06);
        let (c, rd) = (m.eye.lens_distance, m.eye.detachment_radius);
        let top = (-c).acos();
        let mut checked = 0;
        for k in 0..=120 {
            for lift in [1e-7, 1e-5, 1e-3] {
                let alpha = top * k as f64 / 120.0;
                let x = [c + (1.0 + lift) * alpha.cos(), (1.0 + lift) * alpha.sin()];
                let region = if x[0].hypot(x[1]) > rd { Region::Detached } else { Region::Attached };
                let Some(found) = m.locate(x, region) else { continue };
                let candidates = m.locator.candidates(x).iter().copied().filter(|&t| m.triangles[t].region == region);
                let inside = candidates.clone().any(|t| element::inverse_map(&m.geometry(t), x, f64::INFINITY).is_some_and(|xi| element::outside(&xi) <= 0.0));
                if inside {
                    continue;
                }
                let gap = |t: usize| m.nearest_on_edges(t, x).0 / diameter(&m.geometry(t));
                let every = candidates.min_by(|&a, &b| gap(a).total_cmp(&gap(b))).expect("a candidate");
                assert_eq!(found, (every, m.nearest_on_edges(every, x).1), "α = {alpha}, lift {lift}");
                checked += 1;
            }
        }
        assert!(checked > 50, "only {checked} points outside the P2 wall");
    }

    #[test]
    fn points_are_located_in_their_region() {
        let m = mesh(0.236, 0.08);
        let rd = m.eye.detachment_radius;
        // Inside a region the located point maps back exactly; on C4 (true arc, P2 interface
        // exact to O(h³)) within that error.
        for (r, phi, region, tol) in [
            (0.3, 0.4, Region::Attached, 1e-12),
            (1.3, 0.1, Region::Detached, 1e-12),
            (rd - 0.01, 0.2, Region::Attached, 1e-12),
            (rd, 0.2, Region::Attached, 1e-4),
            (rd, 0.2, Region::Detached, 1e-4),
        ] {
            let x = [r * f64::cos(phi), r * f64::sin(phi)];
            let (t, xi) = m.locate(x, region).expect("located");
            assert_eq!(m.triangles[t].region, region);
            let p = m.map(t, xi).unwrap().x;
            assert!((p[0] - x[0]).hypot(p[1] - x[1]) < tol, "{r} {phi}: off by {}", (p[0] - x[0]).hypot(p[1] - x[1]));
        }
    }
}
