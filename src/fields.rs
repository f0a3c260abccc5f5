//! Displacement, stress and constraint-force fields on a polar grid that follows the eye's own
//! outline (§3.3.5, §4.2.4): node (i, k) at r_i = R0·i/(nr − 1), φ*_k = −π/2 + π k/(nphi − 1).
//! Radial and angular parts of the trial functions are evaluated once per grid; a new time only
//! recombines them with the trial coefficients of the modal state.

use serde::Serialize;


use crate::error::{Result, VitreousError};
use crate::geometry::{AngleScale, Eye, Region};
use crate::modal::{Displacement, ModalBasis, total_stress};
use crate::oscillator::State;
use crate::params::{ModelKind, Scales};
use crate::trial::{Angular, Component, RadialValue, TrialValue, damping, density};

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
        self != Self::Lambda || model == ModelKind::Constrained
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

/// One ring of the grid: radius, region, angle scale and every trial's radial part there.
#[derive(Debug, Clone)]
struct Ring {
    r: f64,
    region: Region,
    scale: AngleScale,
    radial: Vec<RadialValue>,
}

/// The polar grid with the trial functions' radial parts (per ring) and angular parts (per angle
/// and order) evaluated on it; a time only needs the trial coefficients Σ_m c_m η_m(t).
#[derive(Debug, Clone)]
pub struct FieldGrid {
    pub radial_nodes: usize,
    pub angular_nodes: usize,
    rings: Vec<Ring>,
    angles: Vec<f64>,
    /// angular[k][n] = (Φn, Φn′, Φn″) at angle k.
    angular: Vec<Vec<(f64, f64, f64)>>,
    /// Node positions (x, y), node (i, k) at i·nphi + k.
    positions: Vec<(f64, f64)>,
}

impl FieldGrid {
    /// Grid of `radial_nodes` × `angular_nodes` (each 2..=512). The centre and the posterior pole
    /// are evaluated a hair inside the domain (the mapped angle is singular exactly there).
    pub fn new(basis: &ModalBasis, radial_nodes: usize, angular_nodes: usize) -> Result<Self> {
        for (field, n) in [("nr", radial_nodes), ("nphi", angular_nodes)] {
            if !(2..=512).contains(&n) {
                return Err(VitreousError::invalid(field, format!("grid size must be from 2 to 512 (got {n})")));
            }
        }
        let eye: &Eye = &basis.eye;
        let half_pi = std::f64::consts::FRAC_PI_2;
        let angles: Vec<f64> = (0..angular_nodes).map(|k| -half_pi + std::f64::consts::PI * k as f64 / (angular_nodes - 1) as f64).collect();
        let n_max = basis.trials.iter().map(|t| t.n).max().unwrap_or(0);
        let angular = angles.iter().map(|&x| (0..=n_max).map(|n| Angular { n }.eval(x)).collect()).collect();
        let radii: Vec<f64> = (0..radial_nodes)
            .map(|i| (eye.max_radius * i as f64 / (radial_nodes - 1) as f64).clamp(1e-6 * eye.max_radius, eye.max_radius * (1.0 - 1e-6)))
            .collect();
        let mut rings: Vec<Ring> = radii.iter().map(|&r| Ring { r, region: eye.region(r), scale: eye.angle_scale(r), radial: Vec::new() }).collect();
        // Radial parts region by region, each trial marched along the ascending radii.
        let attached = rings.iter().take_while(|ring| ring.region == Region::Attached).count();
        for (range, region) in [(0..attached, Region::Attached), (attached..radial_nodes, Region::Detached)] {
            for t in &basis.trials {
                for (ring, v) in rings[range.clone()].iter_mut().zip(t.radial.eval_along(eye, &radii[range.clone()], region)?) {
                    ring.radial.push(RadialValue { value: v.value * t.scale, slope: v.slope * t.scale });
                }
            }
        }
        let positions = rings.iter().flat_map(|ring: &Ring| angles.iter().map(move |&x| Eye::position(ring.r, x / ring.scale.s))).collect();
        Ok(Self { radial_nodes, angular_nodes, rings, angles, angular, positions })
    }

    /// Node positions (x, y), nondimensional, x towards the posterior pole; node (i, k) at i·nphi + k.
    pub fn positions(&self) -> &[(f64, f64)] {
        &self.positions
    }

    /// `quantity` at every node for modal states `states` (η, η̇) and frame acceleration `frame_acceleration`
    /// (nondimensional), with the displacement components (u, v) at every node for arrows.
    pub fn evaluate(&self, basis: &ModalBasis, states: &[State], frame_acceleration: f64, quantity: Quantity) -> Result<FieldValues> {
        if !quantity.available_in(basis.model) {
            return Err(VitreousError::invalid("quantity", format!("the {} exists only in the {} model(s), not in the {} model", quantity.label(), quantity.info().models.join(", "), basis.model.name())));
        }
        // Trial-space coefficients of displacement and rate: a_i = Σ_m c_mi η_m, b_i = Σ_m c_mi η̇_m.
        let mut a = vec![0.0; basis.trials.len()];
        let mut b = vec![0.0; basis.trials.len()];
        for (mode, state) in basis.modes.iter().zip(states) {
            if state.displacement != 0.0 || state.velocity != 0.0 {
                for (i, &c) in mode.coefficients.iter().enumerate() {
                    a[i] += c * state.displacement;
                    b[i] += c * state.velocity;
                }
            }
        }
        // TrialValue::combine is linear in the radial part, so on each ring the trials of one
        // (component, n) are summed first: a node then costs one combination per group, not per trial.
        let mut groups: Vec<(Component, usize)> = Vec::new();
        let mut members: Vec<Vec<usize>> = Vec::new();
        for (i, trial) in basis.trials.iter().enumerate().filter(|&(i, _)| a[i] != 0.0 || b[i] != 0.0) {
            let key = (trial.component, trial.n);
            match groups.iter().position(|&g| g == key) {
                Some(g) => members[g].push(i),
                None => {
                    groups.push(key);
                    members.push(vec![i]);
                }
            }
        }
        let m = &basis.material;
        let count = self.rings.len() * self.angles.len();
        let mut values = Vec::with_capacity(count);
        let mut displacement = Vec::with_capacity(count);
        let sum = |radial: &[RadialValue], indices: &[usize], weights: &[f64]| {
            indices.iter().fold(RadialValue::default(), |acc, &i| RadialValue { value: acc.value + weights[i] * radial[i].value, slope: acc.slope + weights[i] * radial[i].slope })
        };
        for ring in &self.rings {
            let r = ring.r;
            let sums: Vec<(RadialValue, RadialValue)> = members.iter().map(|idx| (sum(&ring.radial, idx, &a), sum(&ring.radial, idx, &b))).collect();
            for (k, &x) in self.angles.iter().enumerate() {
                let mut d = Displacement::default();
                let mut rate = Displacement::default();
                for (&(component, n), &(radial_a, radial_b)) in groups.iter().zip(&sums) {
                    let angular = self.angular[k][n];
                    d.add_trial(component, &TrialValue::combine(radial_a, angular, ring.scale, x), 1.0);
                    rate.add_trial(component, &TrialValue::combine(radial_b, angular, ring.scale, x), 1.0);
                }
                let stress = || total_stress(m, ring.region, r, &d, &rate);
                let value = match quantity {
                    Quantity::V => d.v.value,
                    Quantity::U => d.u.value,
                    Quantity::Magnitude => d.u.value.hypot(d.v.value),
                    Quantity::SigmaRr => stress()[0],
                    Quantity::SigmaPhiphi => stress()[1],
                    Quantity::SigmaRphi => stress()[2],
                    Quantity::Lambda => constraint_force(basis, ring.region, r, x / ring.scale.s, &d, &rate, frame_acceleration),
                };
                values.push(value);
                displacement.push((d.u.value, d.v.value));
            }
        }
        Ok(FieldValues { values, displacement })
    }
}

/// λ = k^(1,2)(v + μ v̇) + ρ f_r ü_o, the force per unit volume that keeps u ≡ 0 (Eq. 3.9a). In S1
/// k^(1,2) w = G1/(1 − 2ν1) (1/r)[(3 − 4ν1) w_φ/r − w_rφ]; in S2 the consistent reading of (3.9b)
/// from (2.26b), k2^(1,2) w = −(G2/r)[w_rφ − w_φ/r] (the printed 1/r² prefactor is dimensionally off).
fn constraint_force(basis: &ModalBasis, region: Region, r: f64, phi: f64, d: &Displacement, rate: &Displacement, frame_acceleration: f64) -> f64 {
    let m = &basis.material;
    let mu = damping(m, region);
    let v_phi = d.v.d_phi + mu * rate.v.d_phi;
    let v_rphi = d.v.d_r_phi + mu * rate.v.d_r_phi;
    let k12 = match region {
        Region::Attached => m.g1 / (1.0 - 2.0 * m.nu1) / r * ((3.0 - 4.0 * m.nu1) * v_phi / r - v_rphi),
        Region::Detached => -m.g2 / r * (v_rphi - v_phi / r),
    };
    let (f_r, _) = basis.eye.loading_direction(r, phi);
    k12 + density(m, region) * f_r * frame_acceleration
}

/// A field at every node (nondimensional) and the displacement (u, v) there.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldValues {
    pub values: Vec<f64>,
    pub displacement: Vec<(f64, f64)>,
}
