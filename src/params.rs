//! Inputs as a user gives them (dimensional), their validation, and the nondimensional
//! parameters the solver works with (§2.2, §3.3.1). Dimensional ⇄ nondimensional conversion lives
//! here and nowhere else.

use serde::{Deserialize, Serialize};

use crate::catalog::input;
use crate::error::{Result, VitreousError};

/// Reference shear modulus Ḡ_ref = 10 Pa: Nickerson et al.'s storage modulus (§3.3.1). Moduli are
/// scaled by this fixed value, so the seed's parameter study G1 = G2 ∈ {0.5, 1, 2} keeps one time scale.
pub const REFERENCE_SHEAR_MODULUS_PA: f64 = 10.0;
/// Reference density ρ̄_ref = 1000 kg/m³ (water, §3.3.1).
pub const REFERENCE_DENSITY_KG_M3: f64 = 1000.0;
/// Default bond energy γ (J/m²). No measurement exists (§3.3.6); this value puts the constrained
/// model's critical amplitude at δ = 0.136 at the seed's quoted 28.08°, with the seed's other
/// defaults (see docs/MODEL.md, "Bond energy"). It is a calibration, not a measurement.
pub const DEFAULT_BOND_ENERGY_J_M2: f64 = 3.087e-3;

crate::choices! {
    /// Which model produces the modal basis.
    pub enum ModelKind for "model" {
        Constrained = "constrained", "Constrained (Ch. 3)",
            "u ≡ 0: circumferential motion only, closed-form separable modes (the seed's Chapter 3).";
        Full = "full", "Full Ritz (Ch. 4)",
            "Radial and circumferential motion by Rayleigh–Ritz over the seed's trial functions (Chapter 4).";
        Vonly = "vonly", "v-only Ritz",
            "Rayleigh–Ritz with the circumferential trials only: the constrained model made consistent on the true eye shape.";
        Fe = "fe", "Finite elements (converged)",
            "Radial and circumferential motion by finite elements on the eye's true section, converged in the mesh: the same equations as the seed's, solved without its trial functions.";
        FeVonly = "fe-vonly", "Finite elements, u ≡ 0",
            "The constrained problem (circumferential motion only) solved by finite elements on the true section.";
    }
}

impl ModelKind {
    /// Whether the trial-function counts apply: v_n, v_j, u_n, u_j for the Ritz models, v_n and v_j
    /// (the orders n and roots j of its separable modes) for the constrained model.
    pub fn uses_basis(self) -> bool {
        matches!(self, Self::Constrained | Self::Full | Self::Vonly)
    }

    /// Whether the mesh inputs (mesh size, number of modes) apply.
    pub fn uses_mesh(self) -> bool {
        matches!(self, Self::Fe | Self::FeVonly)
    }

    /// Whether the model has radial displacement u.
    pub fn radial_motion(self) -> bool {
        matches!(self, Self::Full | Self::Fe)
    }

    /// Whether its answers are converged (in the mesh), not properties of a fixed small basis.
    pub fn converged(self) -> bool {
        self.uses_mesh()
    }

    /// What the model assumes beyond the seed's equations (for the page's result card).
    pub fn assumptions(self) -> &'static str {
        match self {
            Self::Constrained => "No radial motion (u ≡ 0); separable modes that are exact on a mapped half-disk, not on the eye's shape; 18 modes.",
            Self::Full => "The seed's 42 trial functions (one coefficient drives u on both sides of C4); far from converged.",
            Self::Vonly => "No radial motion (u ≡ 0); the seed's 18 circumferential trials on the true shape.",
            Self::Fe => "None beyond the seed's equations: mesh-converged finite elements (mixed, locking-free) on the true section.",
            Self::FeVonly => "No radial motion (u ≡ 0); mesh-converged finite elements on the true section.",
        }
    }

    /// One sentence on why its answers differ from the converged model's (for the result card).
    pub fn why_it_differs(self) -> &'static str {
        match self {
            Self::Constrained => "Its modes are exact on a mapped half-disk, not on the eye's shape (ω1 9–31 % off), and its point formula for G takes the singular stresses at a (G grows without bound with more modes).",
            Self::Full => "The seed's 42 trial functions are far from converged (ω1 still falls by 10 % and more with a larger basis) and one coefficient drives u on both sides of C4.",
            Self::Vonly => "With u ≡ 0 and the seed's trials it is close to the converged constrained problem (fe-vonly), but without radial motion.",
            Self::Fe => "It is the reference: mesh-converged, with the energy-derivative release rate.",
            Self::FeVonly => "Converged, but without radial motion (u ≡ 0): the constrained problem solved on the true shape.",
        }
    }

    /// Whether the model can represent `law` in the detached region.
    pub fn supports_law(self, law: DetachedLaw) -> bool {
        match self {
            Self::Constrained => law == DetachedLaw::Shear,
            Self::Full | Self::Vonly | Self::FeVonly => law != DetachedLaw::Incompressible,
            Self::Fe => true,
        }
    }

    /// Why the model cannot represent some detached-region laws (for messages).
    pub fn law_limitation(self) -> &'static str {
        match self {
            Self::Constrained => "its closed-form modes assume the shear-only law (2.5)",
            Self::Full | Self::Vonly => "its trials cannot keep the volume of S2 constant: an incompressible S2 locks them",
            Self::FeVonly => "with u ≡ 0 an incompressible S2 could not move at all",
            Self::Fe => "",
        }
    }

    /// Whether the model can let the detached region slide along the retina (a free wall).
    pub fn supports_free_wall(self) -> bool {
        self.uses_mesh()
    }

    /// Whether the model carries the centripetal load (it needs the other symmetry family, which
    /// only the finite-element models solve with a load of its own).
    pub fn supports_centripetal_load(self) -> bool {
        self.uses_mesh()
    }
}

crate::choices! {
    /// How derivatives and areas are measured for the Ritz models.
    pub enum Metric for "metric" {
        True = "true", "true eye shape",
            "The eye's true shape: chain rule through φ*(r, φ), dA = r dr dφ (the seed's statement).";
        Mapped = "mapped", "mapped half-disk",
            "φ* treated as the polar angle on the half-disk r ≤ R0 (the problem the separable modes solve exactly; a diagnostic).";
    }
}

crate::choices! {
    /// Constitutive law of the detached region S2.
    pub enum DetachedLaw for "detached_law" {
        Shear = "shear", "shear only (Eq. 2.5)", "Eq. (2.5): the detached region resists shear only.";
        Isotropic = "isotropic", "plane-strain isotropic",
            "The plane-strain law (2.4) with G2, ν2: a variant, not the seed's model.";
        Incompressible = "incompressible", "incompressible (liquefied)",
            "Shear modulus G2 and no volume change: liquefied vitreous (finite-element models only).";
    }
}

crate::choices! {
    /// The body force of the frame's motion, −ρ ü_o g (Eq. 2.24 with the printed g = f of 2.13).
    pub enum LoadField for "load" {
        Printed = "printed", "as printed (Eq. 2.13)",
            "g = f of (2.13): a unit vector field; every point gets the speed of O (the seed's model).";
        Rotation = "rotation", "rigid rotation about the eye centre",
            "g = ẑ × (P − C)/d0: the inertial (Euler) load of the eye-fixed frame; the centripetal ψ̇² term is left out (it acts on the other symmetry family; see rotation-centripetal).";
        RotationCentripetal = "rotation-centripetal", "rigid rotation + centripetal term (no Coriolis)",
            "The Euler load plus the centripetal load ρψ̇²(P − C), which moves the other symmetry family (finite-element models only; both families are solved). The Coriolis force, of the same order, is not kept (docs/MODEL.md): a measurement of the centripetal term, not a complete second-order model.";
    }
}

crate::choices! {
    /// The retina beyond the detachment points, where the cortex has come off.
    pub enum DetachedWall for "detached_wall" {
        Clamped = "clamped", "clamped (the seed's trials)",
            "Zero displacement on the whole retina: what the seed's separable modes and Ritz trials satisfy.";
        Free = "free", "traction-free (Eqs. 3.7′–3.8′)",
            "The detached region slides along the retina: the boundary condition the seed states (finite-element models only).";
    }
}

crate::choices! {
    /// How the energy release rate is evaluated.
    pub enum ReleaseRate for "release_rate" {
        Point = "point", "point values at a and b (Eq. 2.38)",
            "The seed's formula: strain-energy and kinetic terms at the detachment points plus the C4 term. Does not converge: the stresses at a are singular.";
        Domain = "domain", "energy derivative (domain integral)",
            "−dΠ/da as a domain integral around C4, a and b (virtual extension of the detachment, docs/MODEL.md): converges with basis and mesh.";
    }
}

crate::choices! {
    /// Where the virtual extension θ of the energy-derivative release rate is non-zero. With the
    /// viscous work's term (D3) and the truncated modes' residual (D4) subtracted, G does not depend
    /// on the support but for the mesh error of θ's hat (docs/MODEL.md), which the spread between
    /// the two measures: an uncertainty of the domain G (docs/VALIDATION.md §17).
    pub enum DomainSupport for "domain_support" {
        Widest = "widest", "the model's widest",
            "θ = ∂X/∂Rd in all of S1 for the finite-element models; the seed models integrate the band.";
        Band = "band", "a band around C4",
            "θ also falls to zero inside S1, at Rd − min(0.1, (Rd − r_c)/2), for every model (the seed models' support).";
    }
}

/// Number of trial functions in each family (Eqs. 4.24–4.27).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct BasisSize {
    /// Circumferential trials: n = 1..=v_n.
    pub v_n: usize,
    /// Circumferential trials: j = 1..=v_j.
    pub v_j: usize,
    /// Radial trials: n = 1..=u_n.
    pub u_n: usize,
    /// Radial trials: j = 1..=u_j.
    pub u_j: usize,
}

impl Default for BasisSize {
    /// The seed's basis (§4.1.1): v n ≤ 6, j ≤ 3; u n ≤ 6, j ≤ 4.
    fn default() -> Self {
        Self { v_n: 6, v_j: 3, u_n: 6, u_j: 4 }
    }
}

/// Everything a user can set, in the units a user thinks in.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Inputs {
    pub model: ModelKind,
    /// Detachment size δ = (R0 − Rd)/R̄, nondimensional.
    pub detachment: f64,
    /// Saccade amplitude A (degrees).
    pub amplitude_deg: f64,
    /// Peak angular velocity Ωp (deg/s); `None` picks the minimum-jerk member (MODEL.md §3).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "number | null"))]
    pub peak_velocity_deg_s: Option<f64>,
    /// Eye radius R̄ (mm).
    pub eye_radius_mm: f64,
    /// Distance d̄0 from the eye centre to the posterior lens point O (mm).
    pub lens_distance_mm: f64,
    /// Shear modulus of the attached gel Ḡ1 (Pa).
    pub shear_modulus_pa: f64,
    /// Shear modulus of the detached region Ḡ2 (Pa).
    pub detached_shear_modulus_pa: f64,
    /// Density ρ̄1 = ρ̄2 (kg/m³).
    pub density_kg_m3: f64,
    /// Poisson ratio ν1 = ν2.
    pub poisson: f64,
    /// Damping μ1 = μ2 (nondimensional; viscous stress = μ × elastic law of the strain rate, Eq. 2.29).
    pub damping: f64,
    /// Bond energy γ (J/m²); the critical level is 2γ at a plus 2γ at b.
    pub bond_energy_j_m2: f64,
    /// Trial-function counts of the Ritz models.
    pub basis: BasisSize,
    pub metric: Metric,
    pub detached_law: DetachedLaw,
    pub detached_wall: DetachedWall,
    pub load: LoadField,
    pub release_rate: ReleaseRate,
    /// The support of the domain release rate's virtual extension.
    pub domain_support: DomainSupport,
    /// Target edge length of the finite-element mesh, as a fraction of the eye radius.
    pub mesh_size: f64,
    /// Modes the finite-element models keep per symmetry family.
    pub fe_modes: usize,
    /// Which symmetry families the finite-element models compute.
    pub fe_families: FeFamilies,
}

crate::choices! {
    /// The symmetry families the finite-element models compute.
    pub enum FeFamilies for "fe_families" {
        Excited = "excited", "the excited family only",
            "v even in φ: the only family the Euler load moves (the other has zero participation; under rotation-centripetal both are solved).";
        Both = "both", "both families", "Also the modes with v odd in φ (for the mode table and shapes; twice the cost).";
    }
}

/// The finite-element models' default mesh size (docs/VALIDATION.md: ω1 and G_max converged
/// there to the stated tolerance; docs/PERFORMANCE.md: its cost).
pub const DEFAULT_MESH_SIZE: f64 = 0.06;

impl Default for Inputs {
    fn default() -> Self {
        Self {
            model: ModelKind::Constrained,
            detachment: 0.236,
            amplitude_deg: 20.0,
            peak_velocity_deg_s: None,
            eye_radius_mm: 11.0,
            lens_distance_mm: 4.8,
            shear_modulus_pa: 10.0,
            detached_shear_modulus_pa: 10.0,
            density_kg_m3: REFERENCE_DENSITY_KG_M3,
            poisson: 0.49,
            damping: 0.354,
            bond_energy_j_m2: DEFAULT_BOND_ENERGY_J_M2,
            basis: BasisSize::default(),
            metric: Metric::True,
            detached_law: DetachedLaw::Shear,
            detached_wall: DetachedWall::Clamped,
            load: LoadField::Printed,
            release_rate: ReleaseRate::Point,
            domain_support: DomainSupport::Widest,
            mesh_size: DEFAULT_MESH_SIZE,
            fe_modes: 12,
            fe_families: FeFamilies::Excited,
        }
    }
}

/// The finite-element settings of a problem.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FeSettings {
    pub mesh_size: f64,
    pub modes: usize,
    pub families: FeFamilies,
}

/// Nondimensional material parameters of the two regions (k = 1: attached S1, k = 2: detached S2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Material {
    pub g1: f64,
    pub g2: f64,
    pub rho1: f64,
    pub rho2: f64,
    pub nu1: f64,
    pub nu2: f64,
    pub mu1: f64,
    pub mu2: f64,
    pub detached_law: DetachedLaw,
}

/// Scales between nondimensional and SI quantities (§2.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Scales {
    /// R̄ in metres.
    pub length_m: f64,
    /// Ḡ_ref in pascals.
    pub modulus_pa: f64,
    /// T0 = R̄ sqrt(ρ̄_ref/Ḡ_ref) in seconds, Eq. (2.1).
    pub time_s: f64,
    /// Ḡ_ref·R̄ in J/m² (energy release rate per unit depth).
    pub energy_release_j_m2: f64,
}

impl Scales {
    /// Scales for an eye of radius `eye_radius_mm`.
    pub fn new(eye_radius_mm: f64) -> Self {
        let length_m = eye_radius_mm * 1e-3;
        Self {
            length_m,
            modulus_pa: REFERENCE_SHEAR_MODULUS_PA,
            time_s: length_m * (REFERENCE_DENSITY_KG_M3 / REFERENCE_SHEAR_MODULUS_PA).sqrt(),
            energy_release_j_m2: REFERENCE_SHEAR_MODULUS_PA * length_m,
        }
    }

    /// Force per unit volume scale Ḡ_ref/R̄ (N/m³).
    pub fn body_force_n_m3(&self) -> f64 {
        self.modulus_pa / self.length_m
    }

    /// Displacement scale R̄ in µm.
    pub fn displacement_um(&self) -> f64 {
        self.length_m * 1e6
    }

    /// Frequency in Hz of a nondimensional angular frequency ω: ω/(2π T0).
    pub fn frequency_hz(&self, omega: f64) -> f64 {
        omega / (2.0 * std::f64::consts::PI * self.time_s)
    }
}

/// Validated, nondimensional problem definition (everything but the saccade amplitude).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Problem {
    pub model: ModelKind,
    /// d0 = d̄0/R̄.
    pub lens_distance: f64,
    pub detachment: f64,
    pub material: Material,
    pub scales: Scales,
    pub basis: BasisSize,
    pub metric: Metric,
    pub detached_wall: DetachedWall,
    pub load: LoadField,
    pub release_rate: ReleaseRate,
    pub domain_support: DomainSupport,
    pub fe: FeSettings,
    /// Critical energy release rate 4γ (2γ at a + 2γ at b), nondimensional.
    pub critical_energy_release: f64,
}

/// Range of detachment sizes δ for which points a and b lie on the retina: 0 < δ < R0 − r_c (§2.1).
/// A margin of 1e-3 keeps both regions non-degenerate.
pub fn detachment_range(lens_distance: f64) -> (f64, f64) {
    let r0 = 1.0 + lens_distance;
    let rc = (1.0 - lens_distance * lens_distance).sqrt();
    (1e-3, r0 - rc - 1e-3)
}

/// Validates the saccade amplitude (degrees). The seed's saccade law (2.7)–(2.8) is fitted on 10°–50°.
pub fn validate_amplitude(amplitude_deg: f64) -> Result<f64> {
    input("amplitude_deg").check_number(amplitude_deg)
}

impl Inputs {
    /// Inputs from a JSON object, the form the wasm boundary receives (serde's `deny_unknown_fields`
    /// does not reach through serde-wasm-bindgen, and its type errors name no key). Missing keys
    /// take their defaults; a non-object, an unknown key (with the nearest known one) or a value
    /// of the wrong type is an error naming the key.
    pub fn from_json(value: serde_json::Value) -> Result<Self> {
        use serde_json::Value;
        let defaults = serde_json::to_value(Self::default()).map_err(|e| VitreousError::invalid("inputs", e.to_string()))?;
        let kind = |v: &Value| match v {
            Value::Null => "null",
            Value::Bool(_) => "a boolean",
            Value::Number(_) => "a number",
            Value::String(_) => "a string",
            Value::Array(_) => "an array",
            Value::Object(_) => "an object",
        };
        let Value::Object(given) = &value else {
            return Err(VitreousError::invalid("inputs", format!("expected an object of inputs (as defaultInputs() returns), got {}", kind(&value))));
        };
        let known = |within: &Value| -> Vec<String> { within.as_object().map(|o| o.keys().cloned().collect()).unwrap_or_default() };
        let mut merged = defaults.clone();
        for (key, item) in given {
            let Some(default) = defaults.get(key) else {
                let names = known(&defaults);
                let names: Vec<&str> = names.iter().map(String::as_str).collect();
                return Err(VitreousError::invalid("inputs", format!("unknown input '{}'{}", crate::catalog::clip(key), crate::catalog::suggestion(key, &names))));
            };
            if let (Value::Object(nested), Value::Object(_)) = (item, default) {
                for (inner, inner_item) in nested {
                    let path = format!("{key}.{inner}");
                    if default.get(inner).is_none() {
                        let names = known(default);
                        let names: Vec<&str> = names.iter().map(String::as_str).collect();
                        return Err(VitreousError::invalid("inputs", format!("unknown input '{}'{}", crate::catalog::clip(&path), crate::catalog::suggestion(inner, &names))));
                    }
                    merged[key.as_str()][inner.as_str()] = inner_item.clone();
                    Self::deserialize_one(&merged, crate::catalog::key_of(&path), inner_item, &kind)?;
                }
            } else {
                merged[key.as_str()] = item.clone();
                Self::deserialize_one(&merged, crate::catalog::key_of(key), item, &kind)?;
            }
        }
        serde_json::from_value(merged).map_err(|e| VitreousError::invalid("inputs", e.to_string()))
    }

    /// Deserialises `merged` after one key changed, naming that key on failure.
    fn deserialize_one(merged: &serde_json::Value, field: &'static str, item: &serde_json::Value, kind: &dyn Fn(&serde_json::Value) -> &'static str) -> Result<()> {
        serde_json::from_value::<Self>(merged.clone()).map(|_| ()).map_err(|e| {
            // serde's own text ("invalid type: string \"x\", expected f64") without its position.
            let detail = e.to_string();
            VitreousError::invalid(field, format!("{} is not accepted here ({})", kind(item), detail.split(" at line").next().unwrap_or(&detail)))
        })
    }

    /// Sets the input `key` (a catalog key, dotted for nested ones) from text as a user typed it:
    /// a number for number and count inputs ("auto" or "" leaves an optional one out), a name for
    /// a choice. The value is checked by [`Inputs::problem`], not here.
    pub fn apply(&mut self, key: &str, text: &str) -> Result<()> {
        use crate::catalog::{InputKind, clip, inputs, suggestion};
        let spec = inputs().iter().find(|s| s.key == key).ok_or_else(|| {
            let keys: Vec<&str> = inputs().iter().map(|s| s.key).collect();
            VitreousError::invalid("inputs", format!("unknown input '{}'{}", clip(key), suggestion(key, &keys)))
        })?;
        let text = text.trim();
        let number = || -> Result<serde_json::Value> {
            let x: f64 = text.parse().map_err(|_| VitreousError::invalid(spec.key, format!("'{}' is not a number", clip(text))))?;
            serde_json::Number::from_f64(x)
                .map(serde_json::Value::Number)
                .ok_or_else(|| VitreousError::invalid(spec.key, format!("must be a finite number (got {})", clip(text))))
        };
        let value = match &spec.kind {
            InputKind::Number { .. } => number()?,
            InputKind::OptionalNumber { .. } if text.is_empty() || text == "auto" => serde_json::Value::Null,
            InputKind::OptionalNumber { .. } => number()?,
            InputKind::Count { .. } => {
                let n: usize = text.parse().map_err(|_| VitreousError::invalid(spec.key, format!("'{}' is not a whole number", clip(text))))?;
                serde_json::Value::from(n)
            }
            InputKind::Choice { .. } => serde_json::Value::from(text),
        };
        let mut tree = serde_json::to_value(&*self).expect("inputs serialise");
        let mut node = &mut tree;
        for part in spec.key.split('.') {
            node = node.get_mut(part).expect("catalog keys are keys of Inputs");
        }
        *node = value;
        *self = serde_json::from_value(tree).map_err(|e| VitreousError::invalid(spec.key, e.to_string()))?;
        Ok(())
    }

    /// Checks every input and returns the nondimensional problem, or the first broken rule.
    pub fn problem(&self) -> Result<Problem> {
        let number = |key: &str, value: f64| input(key).check_number(value);
        let eye_radius = number("eye_radius_mm", self.eye_radius_mm)?;
        let lens_distance = input("lens_distance_mm").check_between(self.lens_distance_mm, 0.05 * eye_radius, 0.9 * eye_radius)? / eye_radius;
        let g1 = number("shear_modulus_pa", self.shear_modulus_pa)?;
        let g2 = number("detached_shear_modulus_pa", self.detached_shear_modulus_pa)?;
        let density = number("density_kg_m3", self.density_kg_m3)?;
        let poisson = number("poisson", self.poisson)?;
        let damping = number("damping", self.damping)?;
        let bond = number("bond_energy_j_m2", self.bond_energy_j_m2)?;
        let (low, high) = detachment_range(lens_distance);
        input("detachment").check_between(self.detachment, low, high)?;
        for (key, count) in [("basis.v_n", self.basis.v_n), ("basis.v_j", self.basis.v_j), ("basis.u_n", self.basis.u_n), ("basis.u_j", self.basis.u_j)] {
            input(key).check_count(count)?;
        }
        if let Some(peak) = self.peak_velocity_deg_s {
            number("peak_velocity_deg_s", peak)?;
        }
        validate_amplitude(self.amplitude_deg)?;
        let mesh_size = number("mesh_size", self.mesh_size)?;
        let fe_modes = input("fe_modes").check_count(self.fe_modes)?;
        let scales = Scales::new(eye_radius);
        let rho = density / REFERENCE_DENSITY_KG_M3;
        Ok(Problem {
            model: self.model,
            lens_distance,
            detachment: self.detachment,
            material: Material {
                g1: g1 / REFERENCE_SHEAR_MODULUS_PA,
                g2: g2 / REFERENCE_SHEAR_MODULUS_PA,
                rho1: rho,
                rho2: rho,
                nu1: poisson,
                nu2: poisson,
                mu1: damping,
                mu2: damping,
                detached_law: self.detached_law,
            },
            scales,
            basis: self.basis,
            metric: self.metric,
            detached_wall: self.detached_wall,
            load: self.load,
            release_rate: self.release_rate,
            domain_support: self.domain_support,
            fe: FeSettings { mesh_size, modes: fe_modes, families: self.fe_families },
            critical_energy_release: 4.0 * bond / scales.energy_release_j_m2,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_seeds() {
        let p = Inputs::default().problem().unwrap();
        assert!((p.lens_distance - 4.8 / 11.0).abs() < 1e-15);
        assert_eq!(p.material.g1, 1.0);
        assert_eq!(p.material.rho1, 1.0);
        assert!((p.scales.time_s - 0.11).abs() < 1e-12);
    }

    #[test]
    fn every_bad_input_names_its_field() {
        let cases: Vec<(Inputs, &str)> = vec![
            (Inputs { poisson: 0.5, ..Default::default() }, "poisson"),
            (Inputs { poisson: f64::NAN, ..Default::default() }, "poisson"),
            (Inputs { shear_modulus_pa: 0.0, ..Default::default() }, "shear_modulus_pa"),
            (Inputs { shear_modulus_pa: -3.0, ..Default::default() }, "shear_modulus_pa"),
            (Inputs { detachment: 0.0, ..Default::default() }, "detachment"),
            (Inputs { detachment: 0.6, ..Default::default() }, "detachment"),
            (Inputs { detachment: f64::INFINITY, ..Default::default() }, "detachment"),
            (Inputs { amplitude_deg: 0.5, ..Default::default() }, "amplitude_deg"),
            (Inputs { amplitude_deg: 95.0, ..Default::default() }, "amplitude_deg"),
            (Inputs { eye_radius_mm: f64::NAN, ..Default::default() }, "eye_radius_mm"),
            (Inputs { lens_distance_mm: 10.5, ..Default::default() }, "lens_distance_mm"),
            (Inputs { damping: -0.1, ..Default::default() }, "damping"),
            (Inputs { bond_energy_j_m2: 0.0, ..Default::default() }, "bond_energy_j_m2"),
            (Inputs { density_kg_m3: 0.0, ..Default::default() }, "density_kg_m3"),
            (Inputs { basis: BasisSize { v_n: 0, ..Default::default() }, ..Default::default() }, "basis.v_n"),
        ];
        for (inputs, field) in cases {
            let err = inputs.problem().unwrap_err();
            assert_eq!(err.field(), Some(field), "{err}");
            assert!(err.to_string().starts_with(field), "{err}");
        }
    }

    #[test]
    fn poisson_message_explains_the_rule() {
        let err = Inputs { poisson: 0.5, ..Default::default() }.problem().unwrap_err();
        assert!(err.to_string().contains("below 0.5"), "{err}");
    }
}
