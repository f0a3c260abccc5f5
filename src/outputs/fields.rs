//! Displacement, stress and constraint-force fields on a polar grid that follows the eye's own
//! outline (§3.3.5, §4.2.4): node (i, k) at r_i = R0·i/(nr − 1), φ*_k = −π/2 + π k/(nphi − 1).
//! Radial and angular parts of the trial functions are evaluated once per grid; a new time only
//! recombines them with the trial coefficients of the modal state.

use serde::Serialize;


use crate::error::{Result, VitreousError};
use crate::physics::geometry::{Eye, Region};
use crate::modal::{Displacement, EvaluationPlan, Location, ModalBasis, ModeState, total_stress};
use crate::params::{ModelKind, Scales};
use crate::physics::continuum::{density, viscous_factor};

crate::choices! {
    /// A field quantity.
    pub enum Quantity for "quantity" {
        V = "v", "circumferential displacement v", "Displacement along e_φ, the direction of the saccade's rotation about O.";
        U = "u", "radial displacement u", "Displacement along e_r, away from O (zero in the constrained model).";
        Magnitude = "magnitude", "displacement magnitude |d|", "Length of the displacement vector (u, v).";
        SigmaPhiphi = "sigma_phiphi", "hoop stress σφφ", "Total normal stress along e_φ (elastic + viscous, without the intraocular pressure).";
        SigmaRr = "sigma_rr", "normal stress σrr", "Total normal stress along e_r (elastic + viscous, without the intraocular pressure).";
        SigmaRphi = "sigma_rphi", "shear stress σrφ", "Total shear stress (elastic + viscous).";
        Lambda = "lambda", "constraint force λ",
            "Body force that keeps u ≡ 0 in the constrained model (Eq. 3.9): how far that assumption is from free motion.";
    }
}

impl Quantity {
    /// Kind of unit: displacement, stress or body force.
    pub fn kind(self) -> QuantityKind {
        match self {
            Self::V | Self::U | Self::Magnitude => QuantityKind::Displacement,
            Self::Lambda => QuantityKind::BodyForce,
            _ => QuantityKind::Stress,
        }
    }

    /// The symbol a chart or colour bar shows.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::V => "v",
            Self::U => "u",
            Self::Magnitude => "|d|",
            Self::SigmaPhiphi => "σφφ",
            Self::SigmaRr => "σrr",
            Self::SigmaRphi => "σrφ",
            Self::Lambda => "λ",
        }
    }

    /// Whether the colour map is diverging (signed values around 0) or sequential (|d| ≥ 0).
    pub fn colour_map(self) -> ColourMap {
        if self == Self::Magnitude { ColourMap::Sequential } else { ColourMap::Diverging }
    }

    /// Whether `model` has this quantity (λ exists only where u ≡ 0 is a constraint).
    pub fn available_in(self, model: ModelKind) -> bool {
        self != Self::Lambda || model.caps().constraint_force
    }

    /// Everything the page shows about the quantity.
    pub fn info(self) -> QuantityInfo {
        QuantityInfo {
            name: self.name(),
            label: self.label(),
            help: self.help(),
            symbol: self.symbol(),
            unit: self.kind().unit(),
            colour_map: self.colour_map(),
            models: ModelKind::ALL.iter().filter(|&&m| self.available_in(m)).map(|m| m.name()).collect(),
        }
    }
}

/// The colour map a quantity is drawn with.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ColourMap {
    Diverging,
    Sequential,
}

/// A quantity as the catalog lists it.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuantityInfo {
    pub name: &'static str,
    pub label: &'static str,
    pub help: &'static str,
    pub symbol: &'static str,
    /// SI unit of its values.
    pub unit: &'static str,
    pub colour_map: ColourMap,
    /// The models that have it.
    pub models: Vec<&'static str>,
}

/// What a quantity measures (for units).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QuantityKind {
    Displacement,
    Stress,
    BodyForce,
}

impl QuantityKind {
    /// The SI unit its values are reported in.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Displacement => "µm",
            Self::Stress => "Pa",
            Self::BodyForce => "N/m³",
        }
    }

    /// Factor from the nondimensional value to µm, Pa or N/m³.
    pub fn si_factor(self, scales: &Scales) -> f64 {
        match self {
            Self::Displacement => scales.displacement_um(),
            Self::Stress => scales.modulus_pa,
            Self::BodyForce => scales.body_force_n_m3(),
        }
    }
}

/// A polar grid that follows the eye's outline, prepared for repeated evaluation of the basis's
/// shapes: a time only needs the coefficients Σ_m c_m η_m(t).
#[derive(Debug)]
pub struct FieldGrid {
    pub radial_nodes: usize,
    pub angular_nodes: usize,
    locations: Vec<Location>,
    plan: Box<dyn EvaluationPlan>,
    /// Node positions (x, y), node (i, k) at i·nphi + k.
    positions: Vec<(f64, f64)>,
}

/// Largest grid size in each direction.
pub const MAX_GRID_NODES: usize = 512;

/// The nodes of a polar grid of `radial_nodes` × `angular_nodes` on the true eye shape: radii
/// uniform on [0, R0] (kept 1e-6 inside it), mapped angles uniform on [−π/2, π/2]; node (i, k) at
/// i·angular_nodes + k, each with the region its radius lies in.
pub fn grid_locations(eye: &Eye, radial_nodes: usize, angular_nodes: usize) -> Vec<Location> {
    let half_pi = std::f64::consts::FRAC_PI_2;
    let angles: Vec<f64> = (0..angular_nodes).map(|k| -half_pi + std::f64::consts::PI * k as f64 / (angular_nodes - 1) as f64).collect();
    let radii: Vec<f64> = (0..radial_nodes)
        .map(|i| (eye.max_radius * i as f64 / (radial_nodes - 1) as f64).clamp(1e-6 * eye.max_radius, eye.max_radius * (1.0 - 1e-6)))
        .collect();
    radii.iter().flat_map(|&r| angles.iter().map(move |&mapped_angle| Location { r, mapped_angle, region: eye.region(r) })).collect()
}

impl FieldGrid {
    /// Grid of `radial_nodes` × `angular_nodes` (each 2..=512). The centre and the posterior pole
    /// are evaluated a hair inside the domain (the mapped angle is singular exactly there).
    pub fn new(basis: &ModalBasis, radial_nodes: usize, angular_nodes: usize) -> Result<Self> {
        for (field, n) in [("nr", radial_nodes), ("nphi", angular_nodes)] {
            if !(2..=MAX_GRID_NODES).contains(&n) {
                return Err(VitreousError::invalid(field, format!("grid size must be from 2 to {MAX_GRID_NODES} (got {n})")));
            }
        }
        let eye: &Eye = &basis.eye;
        let locations = grid_locations(eye, radial_nodes, angular_nodes);
        let positions = locations.iter().map(|at| Eye::position(at.r, at.mapped_angle / eye.angle_scale(at.r).s)).collect();
        let plan = basis.shapes.plan(&locations)?;
        Ok(Self { radial_nodes, angular_nodes, locations, plan, positions })
    }

    /// Node positions (x, y), nondimensional, x towards the posterior pole; node (i, k) at i·nphi + k.
    pub fn positions(&self) -> &[(f64, f64)] {
        &self.positions
    }

    /// `quantity` at every node for modal states `states` (η, η̇) and frame acceleration `frame_acceleration`
    /// (nondimensional), with the displacement components (u, v) at every node for arrows.
    pub fn evaluate(&self, basis: &ModalBasis, states: &[ModeState], frame_acceleration: f64, quantity: Quantity) -> Result<FieldValues> {
        if !quantity.available_in(basis.model) {
            return Err(VitreousError::invalid("quantity", format!("the {} exists only in the {} model(s), not in the {} model", quantity.label(), quantity.info().models.join(", "), basis.model.name())));
        }
        let (a, b) = modal_coefficients(basis, states);
        let m = &basis.material;
        let count = self.locations.len();
        let mut values = vec![0.0; count];
        let mut displacement = vec![(0.0, 0.0); count];
        self.plan.for_each(&a, &b, &mut |k, d, viscous| {
            let at = &self.locations[k];
            let stress = || total_stress(m, at.region, at.r, d, viscous);
            values[k] = match quantity {
                Quantity::V => d.v.value,
                Quantity::U => d.u.value,
                Quantity::Magnitude => d.u.value.hypot(d.v.value),
                Quantity::SigmaRr => stress()[0],
                Quantity::SigmaPhiphi => stress()[1],
                Quantity::SigmaRphi => stress()[2],
                Quantity::Lambda => constraint_force(basis, at.region, at.r, at.mapped_angle / basis.eye.angle_scale(at.r).s, d, viscous, frame_acceleration),
            };
            displacement[k] = (d.u.value, d.v.value);
        });
        crate::error::ensure_finite(quantity.label(), values.iter().copied().chain(displacement.iter().flat_map(|&(u, v)| [u, v])))?;
        Ok(FieldValues { values, displacement })
    }
}

/// The coefficients over the basis's shape functions of the displacement and of the viscous field
/// for modal states `states`: a_i = Σ_m c_mi η_m, b_i = Σ_m c_mi w_m (each mode over its family's
/// block: with both families the other half of its coefficients is zero).
fn modal_coefficients(basis: &ModalBasis, states: &[ModeState]) -> (Vec<f64>, Vec<f64>) {
    let dimension = basis.shapes.dimension();
    let mut a = vec![0.0; dimension];
    let mut b = vec![0.0; dimension];
    for (mode, state) in basis.modes.iter().zip(states) {
        if state.displacement != 0.0 || state.viscous != 0.0 {
            let block = basis.shapes.family_block(mode.symmetric);
            for ((a, b), &c) in a[block.clone()].iter_mut().zip(&mut b[block.clone()]).zip(&mode.coefficients[block]) {
                *a += c * state.displacement;
                *b += c * state.viscous;
            }
        }
    }
    (a, b)
}

/// λ = k^(1,2)(v + κ w) + ρ f_r ü_o (Kelvin–Voigt: v + μ v̇), the force per unit volume that keeps u ≡ 0 (Eq. 3.9a). In S1
/// k^(1,2) w = G1/(1 − 2ν1) (1/r)[(3 − 4ν1) w_φ/r − w_rφ]; in S2 the consistent reading of (3.9b)
/// from (2.26b), k2^(1,2) w = −(G2/r)[w_rφ − w_φ/r] (the printed 1/r² prefactor is dimensionally off).
fn constraint_force(basis: &ModalBasis, region: Region, r: f64, phi: f64, d: &Displacement, viscous: &Displacement, frame_acceleration: f64) -> f64 {
    let m = &basis.material;
    let kappa = viscous_factor(m, region);
    let v_phi = d.v.d_phi + kappa * viscous.v.d_phi;
    let v_rphi = d.v.d_r_phi + kappa * viscous.v.d_r_phi;
    let k12 = match region {
        Region::Attached => m.g1 / (1.0 - 2.0 * m.nu1) / r * ((3.0 - 4.0 * m.nu1) * v_phi / r - v_rphi),
        Region::Detached => -m.g2 / r * (v_rphi - v_phi / r),
    };
    let (f_r, _) = basis.eye.load_at(r, phi);
    k12 + density(m, region) * f_r * frame_acceleration
}

/// A field at every node (nondimensional) and the displacement (u, v) there.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldValues {
    pub values: Vec<f64>,
    pub displacement: Vec<(f64, f64)>,
}
