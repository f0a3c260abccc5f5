//! One definition of every list the command line, the page and the docs show: the named choices
//! (models, variants, field quantities) and the inputs (name, unit, range, default, help).
//!
//! A choice list is declared once with [`choices!`]: the enum, its names (what the CLI, JSON and
//! URLs spell), labels and help texts, parsing with a suggestion for a misspelling, and serde
//! through the same names. The inputs are [`inputs()`]: `params.rs` validates against their
//! ranges, `cli.rs` builds its flags from them, and the page builds its controls from
//! [`Catalog`] (the wasm export `catalog()`).

use std::sync::LazyLock;

use serde::Serialize;

use crate::error::{Result, VitreousError};
use crate::params::Inputs;

/// A named choice: one of a fixed list, spelled the same everywhere.
pub trait Choice: Copy + Eq + Sized + 'static {
    /// Every value, in display order.
    const ALL: &'static [Self];
    /// The input this choice is (its key in [`Inputs`], its name in errors).
    const INPUT: &'static str;
    /// The name the CLI, JSON and URLs use.
    fn name(self) -> &'static str;
    /// A short label for menus.
    fn label(self) -> &'static str;
    /// One sentence on what it means.
    fn help(self) -> &'static str;

    /// The value called `name`, or an error listing the names (and the nearest one).
    fn parse(name: &str) -> Result<Self> {
        Self::ALL.iter().copied().find(|c| c.name() == name).ok_or_else(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|c| c.name()).collect();
            VitreousError::invalid(Self::INPUT, format!("unknown value '{}'{}; use one of {}", clip(name), suggestion(name, &names), names.join(", ")))
        })
    }

    /// Name, label and help of every value (for the catalog).
    fn options() -> Vec<ChoiceInfo> {
        Self::ALL.iter().map(|c| ChoiceInfo { name: c.name(), label: c.label(), help: c.help() }).collect()
    }
}

/// One value of a choice list, as the catalog shows it.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ChoiceInfo {
    pub name: &'static str,
    pub label: &'static str,
    pub help: &'static str,
}

/// Declares a choice enum once: `Variant = "name", "label", "help";` per value. Implements
/// [`Choice`], `Default` (the first value), `Display` (the name), `FromStr` and serde by name.
#[macro_export]
macro_rules! choices {
    ($(#[$meta:meta])* pub enum $name:ident for $input:literal {
        $($(#[$vmeta:meta])* $variant:ident = $text:literal, $label:literal, $help:literal;)+
    }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        pub enum $name {
            #[default]
            $($(#[$vmeta])* $variant,)+
        }

        // Its TypeScript type in www/pkg/vitreous.d.ts: the union of the names.
        #[cfg(target_arch = "wasm32")]
        const _: () = {
            #[::wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
            const TYPESCRIPT: &'static str = concat!("export type ", stringify!($name), " = ", $("\"", $text, "\" | ",)+ "never;");
        };

        impl $crate::catalog::Choice for $name {
            const ALL: &'static [Self] = &[$(Self::$variant),+];
            const INPUT: &'static str = $input;
            fn name(self) -> &'static str {
                match self { $(Self::$variant => $text),+ }
            }
            fn label(self) -> &'static str {
                match self { $(Self::$variant => $label),+ }
            }
            fn help(self) -> &'static str {
                match self { $(Self::$variant => $help),+ }
            }
        }

        // Inherent twins, so callers need not import the trait.
        #[allow(dead_code)]
        impl $name {
            /// Every value, in display order.
            pub const ALL: &'static [Self] = <Self as $crate::catalog::Choice>::ALL;
            /// The name the CLI, JSON and URLs use.
            pub fn name(self) -> &'static str {
                <Self as $crate::catalog::Choice>::name(self)
            }
            /// A short label for menus.
            pub fn label(self) -> &'static str {
                <Self as $crate::catalog::Choice>::label(self)
            }
            /// One sentence on what it means.
            pub fn help(self) -> &'static str {
                <Self as $crate::catalog::Choice>::help(self)
            }
            /// The value called `name`, or an error listing the names (and the nearest one).
            pub fn parse(name: &str) -> $crate::error::Result<Self> {
                <Self as $crate::catalog::Choice>::parse(name)
            }
        }

        impl ::std::fmt::Display for $name {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str($crate::catalog::Choice::name(*self))
            }
        }

        impl ::std::str::FromStr for $name {
            type Err = $crate::error::VitreousError;
            fn from_str(s: &str) -> ::std::result::Result<Self, Self::Err> {
                <Self as $crate::catalog::Choice>::parse(s)
            }
        }

        impl ::serde::Serialize for $name {
            fn serialize<S: ::serde::Serializer>(&self, s: S) -> ::std::result::Result<S::Ok, S::Error> {
                s.serialize_str($crate::catalog::Choice::name(*self))
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $name {
            fn deserialize<D: ::serde::Deserializer<'de>>(d: D) -> ::std::result::Result<Self, D::Error> {
                let text = <::std::borrow::Cow<'de, str> as ::serde::Deserialize>::deserialize(d)?;
                <Self as $crate::catalog::Choice>::parse(&text).map_err(|e| ::serde::de::Error::custom(e.detail()))
            }
        }
    };
}

/// At most 40 characters of a user's text, for messages (a 10 kB value is not echoed whole).
pub fn clip(text: &str) -> String {
    let mut chars = text.chars();
    let head: String = chars.by_ref().take(40).collect();
    if chars.next().is_some() { format!("{head}…") } else { head }
}

/// " (did you mean 'x'?)" for the known name nearest to `given` by edit distance, if close.
pub fn suggestion(given: &str, known: &[&str]) -> String {
    let nearest = known.iter().map(|k| (edit_distance(given, k), *k)).min();
    match nearest {
        Some((d, k)) if d <= 2.max(k.len() / 3) && d > 0 => format!(" (did you mean '{k}'?)"),
        _ => String::new(),
    }
}

/// Levenshtein distance (insertions, deletions, substitutions) between two short strings.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitute = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = substitute.min(row[j] + 1).min(diagonal + 1);
        }
    }
    row[b.len()]
}

/// What kind of value an input takes and where it is valid.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum InputKind {
    /// A finite number in [min, max] (the bounds may depend on other inputs: `rule` then says how).
    Number { min: f64, max: f64 },
    /// A number that may be left out (null: `absent` says what happens then).
    OptionalNumber { min: f64, max: f64, absent: &'static str },
    /// A whole number in [min, max].
    Count { min: usize, max: usize },
    /// One of a list of names.
    Choice { options: Vec<ChoiceInfo> },
}

/// One input a user can set. (Its TypeScript type is written out below: tsify renders the
/// flattened `kind` as `extends` of a union, which TypeScript rejects.)
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputSpec {
    /// Its key in [`Inputs`] (dotted for nested ones: "basis.v_n"); errors name this.
    pub key: &'static str,
    /// The command-line flag (`--flag`), or "" where another flag carries it.
    pub flag: &'static str,
    /// The page's URL key.
    pub url: &'static str,
    pub label: &'static str,
    /// The symbol the dissertation uses.
    pub symbol: &'static str,
    /// SI unit ("" when dimensionless).
    pub unit: &'static str,
    #[serde(flatten)]
    pub kind: InputKind,
    /// When the bounds depend on other inputs: how (shown in help and errors).
    pub rule: &'static str,
    /// Why values beyond the bounds are refused (appended to the range message).
    pub reason: &'static str,
    pub help: &'static str,
    /// The range the model's empirical laws were fitted on, if narrower than the accepted one
    /// (the page warns outside it).
    pub fitted: Option<[f64; 2]>,
}

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
const INPUT_SPEC_TYPESCRIPT: &'static str = r#"
/** One input a user can set: its key in Inputs, CLI flag, URL key, label, symbol, SI unit, kind and range, and texts. */
export type InputSpec = { key: string; flag: string; url: string; label: string; symbol: string; unit: string; rule: string; reason: string; help: string; fitted: [number, number] | null } & InputKind;
"#;

impl InputSpec {
    /// `value` if it is finite and inside [min, max], else the error naming this input.
    pub fn check_number(&self, value: f64) -> Result<f64> {
        let (min, max) = match self.kind {
            InputKind::Number { min, max } | InputKind::OptionalNumber { min, max, .. } => (min, max),
            _ => unreachable!("{} is not a number input", self.key),
        };
        self.check_between(value, min, max)
    }

    /// `value` if it is finite and inside [min, max] (bounds computed by the caller from `rule`).
    pub fn check_between(&self, value: f64, min: f64, max: f64) -> Result<f64> {
        let unit = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
        if !value.is_finite() {
            return Err(VitreousError::invalid(self.key, format!("must be a finite number (got {})", number_text(value))));
        }
        if value < min || value > max {
            let reason = if self.reason.is_empty() { String::new() } else { format!("; {}", self.reason) };
            return Err(VitreousError::invalid(
                self.key,
                format!("must lie between {}{unit} and {}{unit} (got {}{unit}){reason}", number_text(min), number_text(max), number_text(value)),
            ));
        }
        Ok(value)
    }

    /// `count` if it is inside the spec's range, else the error naming this input.
    pub fn check_count(&self, count: usize) -> Result<usize> {
        let InputKind::Count { min, max } = self.kind else { unreachable!("{} is not a count input", self.key) };
        if !(min..=max).contains(&count) {
            return Err(VitreousError::invalid(self.key, format!("must be a whole number from {min} to {max} (got {count})")));
        }
        Ok(count)
    }
}

/// A number as a message shows it: at most 7 significant digits, so a 309-digit input is not
/// echoed whole (and 0.535593 is not rounded to a bound it lies below).
pub fn number_text(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x != 0.0 && (x.abs() >= 1e7 || x.abs() < 1e-4) {
        return format!("{x:.6e}").replace("0e", "e").trim_end_matches('.').to_string().replace(".0e", "e");
    }
    let text = format!("{}", (x * 1e6).round() / 1e6);
    if text.len() > 12 { format!("{x:.6e}") } else { text }
}

use crate::params::{DetachedLaw, DetachedWall, DomainSupport, FeFamilies, LoadField, Metric, ModelKind, ReleaseRate};

static INPUTS: LazyLock<Vec<InputSpec>> = LazyLock::new(|| vec![
    InputSpec {
        key: "model",
        flag: "model",
        url: "model",
        label: "Model",
        symbol: "",
        unit: "",
        kind: InputKind::Choice { options: ModelKind::options() },
        rule: "",
        reason: "",
        help: "Which model produces the modes.",
        fitted: None,
    },
    InputSpec {
        key: "detachment",
        flag: "detachment",
        url: "delta",
        label: "Detachment size δ",
        symbol: "δ",
        unit: "",
        kind: InputKind::Number { min: 1e-3, max: f64::INFINITY },
        rule: "0.001 ≤ δ ≤ R0 − r_c − 0.001 (points a and b must lie on the retina); R0 − r_c = 0.5366 for the default eye",
        reason: "",
        help: "Thickness of the detached layer at the posterior pole, over the eye radius: δ = (R0 − Rd)/R̄ (its length in mm is δ·R̄).",
        fitted: None,
    },
    InputSpec {
        key: "amplitude_deg",
        flag: "amplitude",
        url: "A",
        label: "Saccade amplitude A",
        symbol: "A",
        unit: "°",
        kind: InputKind::Number { min: 1.0, max: crate::saccade::LARGEST_AMPLITUDE_DEG },
        rule: "the saccade law (2.7)–(2.8) is fitted on 10°–50°; above 67.4° its minimum-jerk profile runs backwards (the eye would turn back), so larger amplitudes are refused",
        reason: "",
        help: "Angle the eye turns through in one saccade.",
        fitted: Some([10.0, 50.0]),
    },
    InputSpec {
        key: "peak_velocity_deg_s",
        flag: "peak-velocity",
        url: "vp",
        label: "Peak saccade velocity Ω̄p",
        symbol: "Ωp",
        unit: "°/s",
        kind: InputKind::OptionalNumber { min: 1.0, max: 5000.0, absent: "the minimum-jerk saccade" },
        rule: "",
        reason: "",
        help: "Peak angular velocity of the saccade (Eq. 2.10e); leave it out for the minimum-jerk profile.",
        fitted: None,
    },
    InputSpec {
        key: "eye_radius_mm",
        flag: "eye-radius",
        url: "R",
        label: "Eye radius R̄",
        symbol: "R̄",
        unit: "mm",
        kind: InputKind::Number { min: 1.0, max: 50.0 },
        rule: "",
        reason: "",
        help: "Radius of the eye; every length is scaled by it.",
        fitted: None,
    },
    InputSpec {
        key: "lens_distance_mm",
        flag: "lens-distance",
        url: "d0",
        label: "Lens distance d̄₀",
        symbol: "d̄₀",
        unit: "mm",
        kind: InputKind::Number { min: 0.0, max: f64::INFINITY },
        rule: "5 % to 90 % of the eye radius",
        reason: "",
        help: "Distance from the eye centre to O, the posterior point of the lens.",
        fitted: None,
    },
    InputSpec {
        key: "shear_modulus_pa",
        flag: "shear-modulus",
        url: "G1",
        label: "Shear modulus Ḡ₁ (attached gel, S1)",
        symbol: "Ḡ₁",
        unit: "Pa",
        kind: InputKind::Number { min: 1e-3, max: 1e6 },
        rule: "",
        reason: "",
        help: "Storage modulus of the attached gel (Nickerson et al.: 10 Pa).",
        fitted: None,
    },
    InputSpec {
        key: "detached_shear_modulus_pa",
        flag: "detached-shear-modulus",
        url: "G2",
        label: "Shear modulus Ḡ₂ (detached region, S2)",
        symbol: "Ḡ₂",
        unit: "Pa",
        kind: InputKind::Number { min: 1e-3, max: 1e6 },
        rule: "",
        reason: "",
        help: "Shear modulus of the detached region (the CLI's default: the same as --shear-modulus).",
        fitted: None,
    },
    InputSpec {
        key: "density_kg_m3",
        flag: "density",
        url: "rho",
        label: "Density ρ̄ (both regions)",
        symbol: "ρ̄",
        unit: "kg/m³",
        kind: InputKind::Number { min: 1.0, max: 1e5 },
        rule: "",
        reason: "",
        help: "Density of the vitreous (water: 1000 kg/m³).",
        fitted: None,
    },
    InputSpec {
        key: "poisson",
        flag: "poisson",
        url: "nu",
        label: "Poisson ratio ν",
        symbol: "ν",
        unit: "",
        kind: InputKind::Number { min: 0.0, max: 0.499 },
        rule: "",
        reason: "ν must stay below 0.5: the plane-strain law (2.4) divides by 1 − 2ν (ν = 0.5 is incompressible)",
        help: "Poisson ratio of both regions (nearly incompressible gel: 0.49).",
        fitted: None,
    },
    InputSpec {
        key: "damping",
        flag: "damping",
        url: "mu",
        label: "Damping μ",
        symbol: "μ",
        unit: "",
        kind: InputKind::Number { min: 0.0, max: 10.0 },
        rule: "",
        reason: "",
        help: "Viscous stress = μ × the elastic law of the strain rate (Eq. 2.29), nondimensional (0.354 from the loss modulus).",
        fitted: None,
    },
    InputSpec {
        key: "bond_energy_j_m2",
        flag: "bond-energy",
        url: "gamma",
        label: "Bond energy γ",
        symbol: "γ",
        unit: "J/m²",
        kind: InputKind::Number { min: 1e-12, max: 1e3 },
        rule: "",
        reason: "",
        help: "Energy to detach a unit area of cortex from the retina; the critical level is 4γ (2γ at a and at b). Not measured: the default is a calibration.",
        fitted: None,
    },
    InputSpec {
        key: "basis.v_n",
        flag: "",
        url: "vn",
        label: "Basis: v functions in φ (v_n)",
        symbol: "v_n",
        unit: "",
        kind: InputKind::Count { min: 1, max: 16 },
        rule: "",
        reason: "",
        help: "Circumferential orders n = 1..v_n of the v-trials (constrained modes).",
        fitted: None,
    },
    InputSpec {
        key: "basis.v_j",
        flag: "",
        url: "vj",
        label: "Basis: v functions in r (v_j)",
        symbol: "v_j",
        unit: "",
        kind: InputKind::Count { min: 1, max: 16 },
        rule: "",
        reason: "",
        help: "Radial orders j = 1..v_j of the v-trials.",
        fitted: None,
    },
    InputSpec {
        key: "basis.u_n",
        flag: "",
        url: "un",
        label: "Basis: u functions in φ (u_n)",
        symbol: "u_n",
        unit: "",
        kind: InputKind::Count { min: 1, max: 16 },
        rule: "",
        reason: "",
        help: "Circumferential orders of the u-trials (full model).",
        fitted: None,
    },
    InputSpec {
        key: "basis.u_j",
        flag: "",
        url: "uj",
        label: "Basis: u functions in r (u_j)",
        symbol: "u_j",
        unit: "",
        kind: InputKind::Count { min: 1, max: 16 },
        rule: "",
        reason: "",
        help: "Radial orders of the u-trials (full model).",
        fitted: None,
    },
    InputSpec {
        key: "metric",
        flag: "metric",
        url: "metric",
        label: "Ritz metric",
        symbol: "",
        unit: "",
        kind: InputKind::Choice { options: Metric::options() },
        rule: "",
        reason: "",
        help: "How the Ritz models measure derivatives and areas.",
        fitted: None,
    },
    InputSpec {
        key: "detached_law",
        flag: "detached-law",
        url: "law",
        label: "Law of the detached region S2",
        symbol: "",
        unit: "",
        kind: InputKind::Choice { options: DetachedLaw::options() },
        rule: "",
        reason: "",
        help: "Constitutive law of the detached region.",
        fitted: None,
    },
    InputSpec {
        key: "detached_wall",
        flag: "detached-wall",
        url: "wall",
        label: "Retina beyond the detachment",
        symbol: "",
        unit: "",
        kind: InputKind::Choice { options: DetachedWall::options() },
        rule: "",
        reason: "",
        help: "Whether the detached region is held on the retina or slides along it.",
        fitted: None,
    },
    InputSpec {
        key: "load",
        flag: "load",
        url: "load",
        label: "Load of the eye's rotation",
        symbol: "",
        unit: "",
        kind: InputKind::Choice { options: LoadField::options() },
        rule: "",
        reason: "",
        help: "The body force the saccade puts on the gel.",
        fitted: None,
    },
    InputSpec {
        key: "release_rate",
        flag: "err",
        url: "err",
        label: "Energy release rate",
        symbol: "G",
        unit: "",
        kind: InputKind::Choice { options: ReleaseRate::options() },
        rule: "",
        reason: "",
        help: "How G, the energy released per unit growth of the detachment, is computed.",
        fitted: None,
    },
    InputSpec {
        key: "domain_support",
        flag: "domain-support",
        url: "supp",
        label: "Support of the virtual extension",
        symbol: "θ",
        unit: "",
        kind: InputKind::Choice { options: DomainSupport::options() },
        rule: "",
        reason: "",
        help: "Where the energy-derivative G integrates (energy-derivative G only). Exact fields give the same G on either; the difference is an uncertainty of the discrete G.",
        fitted: None,
    },
    InputSpec {
        key: "mesh_size",
        flag: "mesh-size",
        url: "h",
        label: "Finite-element mesh size h",
        symbol: "h",
        unit: "",
        kind: InputKind::Number { min: 0.015, max: 0.25 },
        rule: "",
        reason: "below 0.015 a basis takes tens of seconds and hundreds of MB",
        help: "Target edge length of the finite-element mesh, as a fraction of the eye radius (finite-element models only).",
        fitted: None,
    },
    InputSpec {
        key: "fe_modes",
        flag: "fe-modes",
        url: "nm",
        label: "Finite-element modes per family",
        symbol: "",
        unit: "",
        kind: InputKind::Count { min: 2, max: 200 },
        rule: "",
        reason: "",
        help: "How many of the lowest modes the finite-element models keep (docs/VALIDATION.md: the modal sum's truncation error).",
        fitted: None,
    },
    InputSpec {
        key: "fe_families",
        flag: "fe-families",
        url: "fam",
        label: "Finite-element symmetry families",
        symbol: "",
        unit: "",
        kind: InputKind::Choice { options: FeFamilies::options() },
        rule: "",
        reason: "",
        help: "The other family is not moved by the Euler load of a saccade; compute it to see its modes (the centripetal term of the rotation-centripetal load moves it, and it is then always computed).",
        fitted: None,
    },
]);

/// Every input, in the order the page shows them.
pub fn inputs() -> &'static [InputSpec] {
    &INPUTS
}

/// The catalog's own key for the input at `path` ("basis.v_n"), or "inputs" where `path` names
/// none: errors carry a static key, and a path typed by a user is not one.
pub fn key_of(path: &str) -> &'static str {
    INPUTS.iter().map(|s| s.key).find(|k| *k == path).unwrap_or("inputs")
}

/// The spec of input `key` (a key the code names itself: unknown keys are a programming error).
pub fn input(key: &str) -> &'static InputSpec {
    INPUTS.iter().find(|s| s.key == key).unwrap_or_else(|| panic!("no input spec '{key}'"))
}

/// Everything the page needs to build its controls, in one object (the wasm export `catalog()`).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Serialize)]
pub struct Catalog {
    pub inputs: &'static [InputSpec],
    pub defaults: Inputs,
    pub models: Vec<ModelInfo>,
    pub quantities: Vec<crate::fields::QuantityInfo>,
}

/// A model as the page lists it.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Debug, Clone, Serialize)]
pub struct ModelInfo {
    pub name: &'static str,
    pub label: &'static str,
    pub help: &'static str,
    /// Whether the basis counts (v_n, v_j, u_n, u_j) apply.
    pub uses_basis: bool,
    /// Whether the mesh inputs apply.
    pub uses_mesh: bool,
    /// Whether it has radial displacement.
    pub radial_motion: bool,
    /// Whether its answers are converged (not properties of a fixed small basis).
    pub converged: bool,
    /// What it assumes beyond the seed's equations.
    pub assumptions: &'static str,
    /// Why its answers differ from the converged model's.
    pub why_it_differs: &'static str,
    /// Whether a basis takes long enough (≳ 0.1 s) to be built off the page's main thread.
    pub slow: bool,
}

/// The catalog.
pub fn catalog() -> Catalog {
    Catalog {
        inputs: inputs(),
        defaults: Inputs::default(),
        models: ModelKind::ALL
            .iter()
            .map(|&m| ModelInfo {
                name: m.name(),
                label: m.label(),
                help: m.help(),
                uses_basis: m.uses_basis(),
                uses_mesh: m.uses_mesh(),
                radial_motion: m.radial_motion(),
                converged: m.converged(),
                assumptions: m.assumptions(),
                why_it_differs: m.why_it_differs(),
                slow: m.uses_mesh(),
            })
            .collect(),
        quantities: crate::fields::Quantity::ALL.iter().map(|&q| q.info()).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choices_round_trip_through_serde_and_parse() {
        for &m in ModelKind::ALL {
            let text = serde_json::to_string(&m).unwrap();
            assert_eq!(text, format!("\"{}\"", m.name()));
            assert_eq!(serde_json::from_str::<ModelKind>(&text).unwrap(), m);
            assert_eq!(m.name().parse::<ModelKind>().unwrap(), m);
        }
    }

    #[test]
    fn a_misspelt_choice_suggests_the_nearest_name() {
        let err = ModelKind::parse("constraned").unwrap_err();
        assert_eq!(err.field(), Some("model"));
        assert!(err.to_string().contains("did you mean 'constrained'"), "{err}");
        assert!(!ModelKind::parse("zzzzzzzz").unwrap_err().to_string().contains("did you mean"));
    }

    #[test]
    fn every_input_key_is_unique_and_reaches_inputs() {
        let defaults = serde_json::to_value(Inputs::default()).unwrap();
        for (k, spec) in inputs().iter().enumerate() {
            assert!(inputs()[..k].iter().all(|s| s.key != spec.key && s.url != spec.url), "{} repeated", spec.key);
            let mut node = &defaults;
            for part in spec.key.split('.') {
                node = node.get(part).unwrap_or_else(|| panic!("{} is not a key of Inputs", spec.key));
            }
        }
    }

    #[test]
    fn messages_show_numbers_briefly() {
        assert_eq!(number_text(0.535593), "0.535593");
        assert_eq!(number_text(0.49), "0.49");
        assert_eq!(number_text(3.087e-3), "0.003087");
        assert!(number_text(1e308).len() < 14, "{}", number_text(1e308));
        assert_eq!(clip(&"x".repeat(100)).chars().count(), 41);
    }
}
