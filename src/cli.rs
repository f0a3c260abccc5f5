//! The `vitreous` command line (src/bin/vitreous.rs): the solver's calls with JSON output that scripts can rely on.

use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use serde_json::{Value, json};

use crate::error::{Result, VitreousError};
use crate::fields::{FieldGrid, Quantity};
use crate::params::{BasisSize, DetachedLaw, Inputs, Metric, ModelKind};
use crate::saccade::Saccade;
use crate::solver::{Solver, progression, threshold_row, threshold_stability};

#[derive(Parser)]
#[command(name = "vitreous", version, about = "Vitreous motion and detachment during a saccade (constrained and full 2D models)")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Args, Clone)]
struct Material {
    /// Model: constrained, full or vonly
    #[arg(long, default_value = "constrained", value_parser = parse_model)]
    model: ModelKind,
    /// Eye radius (mm)
    #[arg(long, default_value_t = 11.0)]
    eye_radius: f64,
    /// Distance from the eye centre to the posterior lens point (mm)
    #[arg(long, default_value_t = 4.8)]
    lens_distance: f64,
    /// Shear modulus of the attached gel (Pa)
    #[arg(long, default_value_t = 10.0)]
    shear_modulus: f64,
    /// Shear modulus of the detached region (Pa); defaults to --shear-modulus
    #[arg(long)]
    detached_shear_modulus: Option<f64>,
    /// Density (kg/m³)
    #[arg(long, default_value_t = 1000.0)]
    density: f64,
    /// Poisson ratio (0 ≤ ν < 0.5)
    #[arg(long, default_value_t = 0.49)]
    poisson: f64,
    /// Damping μ (nondimensional)
    #[arg(long, default_value_t = 0.354)]
    damping: f64,
    /// Bond energy γ (J/m²); the critical level is 4γ
    #[arg(long, default_value_t = crate::params::DEFAULT_BOND_ENERGY_J_M2)]
    bond_energy: f64,
    /// Peak saccade velocity (°/s); default: minimum jerk
    #[arg(long)]
    peak_velocity: Option<f64>,
    /// Ritz basis: "v_n,v_j,u_n,u_j"
    #[arg(long, default_value = "6,3,6,4", value_parser = parse_basis)]
    basis: BasisSize,
    /// Metric of the Ritz models: true or mapped
    #[arg(long, default_value = "true", value_parser = parse_metric)]
    metric: Metric,
    /// Law of the detached region: shear or isotropic
    #[arg(long, default_value = "shear", value_parser = parse_law)]
    detached_law: DetachedLaw,
}

#[derive(Subcommand)]
enum Command {
    /// The saccade profile (Eqs. 2.7–2.10)
    Saccade {
        #[arg(long)]
        amplitude: f64,
        #[arg(long)]
        peak_velocity: Option<f64>,
        #[arg(long)]
        json: bool,
    },
    /// Natural frequencies, damping ratios and participations
    Modes {
        #[arg(long, default_value_t = 0.236)]
        detachment: f64,
        #[command(flatten)]
        material: Material,
        #[arg(long)]
        json: bool,
    },
    /// Energy release rate against time
    Err {
        #[arg(long, default_value_t = 0.236)]
        detachment: f64,
        #[arg(long, default_value_t = 20.0)]
        amplitude: f64,
        #[command(flatten)]
        material: Material,
        #[arg(long)]
        json: bool,
    },
    /// G_max over detachment sizes and amplitudes, critical amplitudes and stability
    Threshold {
        /// Detachment sizes: "start:stop:count" or a comma list
        #[arg(long, default_value = "0.036:0.436:21")]
        detachments: String,
        /// Amplitudes (°), comma list
        #[arg(long, default_value = "10,15,20,25,30,35,40,45,50")]
        amplitudes: String,
        #[command(flatten)]
        material: Material,
        #[arg(long)]
        json: bool,
    },
    /// Growth of a detachment under one saccade amplitude
    Progression {
        #[arg(long, default_value_t = 0.136)]
        detachment: f64,
        #[arg(long, default_value_t = 30.0)]
        amplitude: f64,
        #[arg(long, default_value_t = 0.01)]
        step: f64,
        #[command(flatten)]
        material: Material,
        #[arg(long)]
        json: bool,
    },
    /// Fields on a polar grid of the true eye shape
    Fields {
        #[arg(long, default_value_t = 0.236)]
        detachment: f64,
        #[arg(long, default_value_t = 20.0)]
        amplitude: f64,
        /// Time (ms)
        #[arg(long)]
        time_ms: f64,
        /// v, u, magnitude, sigma_phiphi, sigma_rr, sigma_rphi or lambda (default: all)
        #[arg(long)]
        quantity: Option<String>,
        #[arg(long, default_value_t = 33)]
        nr: usize,
        #[arg(long, default_value_t = 33)]
        nphi: usize,
        #[command(flatten)]
        material: Material,
        #[arg(long)]
        json: bool,
        #[arg(long)]
        csv: bool,
    },
}

fn parse_model(s: &str) -> std::result::Result<ModelKind, String> {
    match s {
        "constrained" => Ok(ModelKind::Constrained),
        "full" => Ok(ModelKind::Full),
        "vonly" => Ok(ModelKind::Vonly),
        _ => Err(format!("unknown model '{s}': use constrained, full or vonly")),
    }
}

fn parse_metric(s: &str) -> std::result::Result<Metric, String> {
    match s {
        "true" => Ok(Metric::True),
        "mapped" => Ok(Metric::Mapped),
        _ => Err(format!("unknown metric '{s}': use true or mapped")),
    }
}

fn parse_law(s: &str) -> std::result::Result<DetachedLaw, String> {
    match s {
        "shear" => Ok(DetachedLaw::Shear),
        "isotropic" => Ok(DetachedLaw::Isotropic),
        _ => Err(format!("unknown law '{s}': use shear or isotropic")),
    }
}

fn parse_basis(s: &str) -> std::result::Result<BasisSize, String> {
    let parts: Vec<usize> = s.split(',').map(|p| p.trim().parse::<usize>()).collect::<std::result::Result<_, _>>().map_err(|e| format!("basis '{s}': {e}"))?;
    match parts[..] {
        [v_n, v_j, u_n, u_j] => Ok(BasisSize { v_n, v_j, u_n, u_j }),
        _ => Err(format!("basis '{s}': give four counts v_n,v_j,u_n,u_j")),
    }
}

fn parse_list(field: &'static str, s: &str) -> Result<Vec<f64>> {
    let number = |p: &str| p.trim().parse::<f64>().map_err(|_| VitreousError::invalid(field, format!("'{p}' is not a number")));
    if let [start, stop, count] = s.split(':').collect::<Vec<_>>()[..] {
        let (start, stop) = (number(start)?, number(stop)?);
        let count: usize = count.trim().parse().map_err(|_| VitreousError::invalid(field, format!("'{count}' is not a count")))?;
        if !(2..=400).contains(&count) {
            return Err(VitreousError::invalid(field, "the count must be from 2 to 400"));
        }
        return Ok((0..count).map(|k| start + (stop - start) * k as f64 / (count - 1) as f64).collect());
    }
    s.split(',').map(number).collect()
}

fn inputs(material: &Material, detachment: f64, amplitude: f64) -> Inputs {
    Inputs {
        model: material.model,
        detachment,
        amplitude_deg: amplitude,
        peak_velocity_deg_s: material.peak_velocity,
        eye_radius_mm: material.eye_radius,
        lens_distance_mm: material.lens_distance,
        shear_modulus_pa: material.shear_modulus,
        detached_shear_modulus_pa: material.detached_shear_modulus.unwrap_or(material.shear_modulus),
        density_kg_m3: material.density,
        poisson: material.poisson,
        damping: material.damping,
        bond_energy_j_m2: material.bond_energy,
        basis: material.basis,
        metric: material.metric,
        detached_law: material.detached_law,
    }
}

fn saccade_json(s: &Saccade) -> Value {
    json!({
        "duration_s": s.duration_s,
        "peak_time_s": s.peak_time_s,
        "peak_velocity_deg_s": s.peak_velocity_deg_s(),
        "coefficients": s.coefficients,
    })
}

fn modes_json(solver: &Solver) -> Value {
    let modes: Vec<Value> = solver
        .basis
        .modes
        .iter()
        .map(|m| {
            let largest = m.coefficients.iter().fold(0.0_f64, |a, c| a.max(c.abs()));
            json!({
                "n": m.dominant.n, "j": m.dominant.j, "omega": m.omega, "zeta": m.zeta,
                "frequency_hz": solver.problem.scales.frequency_hz(m.omega),
                "modal_mass": 1.0, "participation": m.participation, "rayleigh_quotient_true_domain": m.rayleigh_quotient, "symmetric": m.symmetric,
                "dominant": m.dominant,
                "coefficients": m.coefficients.iter().map(|c| c / largest).collect::<Vec<_>>(),
            })
        })
        .collect();
    let trials: Vec<Value> = solver.basis.trials.iter().map(|t| json!({"field": t.component, "n": t.n, "j": t.j})).collect();
    json!({"model": solver.problem.model.name(), "detachment": solver.problem.detachment, "modes": modes, "trials": trials})
}

fn run(cli: Cli) -> Result<String> {
    match cli.command {
        Command::Saccade { amplitude, peak_velocity, json } => {
            let s = Saccade::new(amplitude, peak_velocity)?;
            Ok(if json {
                saccade_json(&s).to_string()
            } else {
                format!(
                    "A = {amplitude}°: duration {:.4} s, peak velocity {:.1} °/s at {:.4} s\ncoefficients (deg, s): {:?}",
                    s.duration_s, s.peak_velocity_deg_s(), s.peak_time_s, s.coefficients
                )
            })
        }
        Command::Modes { detachment, material, json } => {
            let solver = Solver::new(&inputs(&material, detachment, 20.0))?;
            Ok(if json {
                modes_json(&solver).to_string()
            } else {
                let mut out = format!("{} model, δ = {detachment}\n  #   field n j   omega      zeta     participation\n", solver.problem.model.name());
                for (k, m) in solver.basis.modes.iter().enumerate() {
                    out += &format!("{:3}   {:?} {} {} {:9.5} {:9.5} {:+.5e}\n", k + 1, m.dominant.field, m.dominant.n, m.dominant.j, m.omega, m.zeta, m.participation);
                }
                out
            })
        }
        Command::Err { detachment, amplitude, material, json } => {
            let solver = Solver::new(&inputs(&material, detachment, amplitude))?;
            let curve = solver.energy_release(amplitude)?;
            let t0 = solver.problem.scales.time_s;
            Ok(if json {
                json!({
                    "time_s": curve.time.iter().map(|t| t * t0).collect::<Vec<_>>(),
                    "G": curve.g, "G_max": curve.g_max, "time_of_max_s": curve.time_of_max * t0,
                    "G_scale_j_m2": solver.problem.scales.energy_release_j_m2,
                    "critical_G": solver.problem.critical_energy_release,
                })
                .to_string()
            } else {
                format!("G_max = {:.6e} (×{:.4} J/m²) at t = {:.4} s; critical 4γ = {:.6e}", curve.g_max, solver.problem.scales.energy_release_j_m2, curve.time_of_max * t0, solver.problem.critical_energy_release)
            })
        }
        Command::Threshold { detachments, amplitudes, material, json } => {
            let detachments = parse_list("detachments", &detachments)?;
            let amplitudes = parse_list("amplitudes", &amplitudes)?;
            let base = inputs(&material, detachments[0], 20.0);
            base.problem()?;
            let rows = detachments.iter().map(|&d| threshold_row(&base, d, &amplitudes)).collect::<Result<Vec<_>>>()?;
            let critical: Vec<Option<f64>> = rows.iter().map(|r| r.critical_amplitude_deg).collect();
            let stability = threshold_stability(&detachments, &critical);
            let per_bond = 1.0 / (4.0 * material.bond_energy);
            Ok(if json {
                json!({
                    "model": material.model.name(), "detachment": detachments, "amplitudes": amplitudes,
                    "G_max": rows.iter().map(|r| r.g_max.clone()).collect::<Vec<_>>(),
                    "critical_amplitude": critical, "stability": stability,
                    "critical_amplitude_per_bond_energy": critical.iter().map(|c| c.map(|a| a * per_bond)).collect::<Vec<_>>(),
                    "bond_energy_j_m2": material.bond_energy,
                })
                .to_string()
            } else {
                let mut out = String::from("  delta   A_cr(°)   stability\n");
                for ((d, c), s) in detachments.iter().zip(&critical).zip(&stability) {
                    out += &format!("{d:7.4}  {:>8}   {s}\n", c.map(|a| format!("{a:.3}")).unwrap_or_else(|| "none".into()));
                }
                out
            })
        }
        Command::Progression { detachment, amplitude, step, material, json } => {
            if !(step > 0.0 && step < 0.2) {
                return Err(VitreousError::invalid("step", "must lie between 0 and 0.2"));
            }
            let p = progression(&inputs(&material, detachment, amplitude), step)?;
            Ok(if json { serde_json::to_string(&p).expect("serialisable") } else { format!("{:?} at δ = {:.4} after {:?}", p.reason, p.stopped_at, p.detachment) })
        }
        Command::Fields { detachment, amplitude, time_ms, quantity, nr, nphi, material, json, csv } => {
            let solver = Solver::new(&inputs(&material, detachment, amplitude))?;
            if !time_ms.is_finite() || time_ms < 0.0 {
                return Err(VitreousError::invalid("time_ms", "must be a time ≥ 0"));
            }
            let t = time_ms * 1e-3 / solver.problem.scales.time_s;
            let response = solver.response(amplitude)?;
            let states = response.states(t);
            let grid = FieldGrid::new(&solver.basis, nr, nphi)?;
            let quantities: Vec<Quantity> = match &quantity {
                Some(q) => vec![Quantity::parse(q)?],
                None => Quantity::ALL.into_iter().filter(|&q| q != Quantity::Lambda || material.model == ModelKind::Constrained).collect(),
            };
            let scales = solver.problem.scales;
            let unit = |q: Quantity| {
                let name = match q.kind() {
                    crate::fields::QuantityKind::Displacement => "um",
                    crate::fields::QuantityKind::Stress => "Pa",
                    crate::fields::QuantityKind::BodyForce => "N/m^3",
                };
                (name, q.kind().si_factor(&scales))
            };
            let positions = grid.positions();
            let mut columns = Vec::new();
            for &q in &quantities {
                let (name, factor) = unit(q);
                let values = grid.evaluate(&solver.basis, &states, response.frame.acceleration_at(t), q)?.values;
                columns.push((q.name(), name, values.into_iter().map(|v| v * factor).collect::<Vec<_>>()));
            }
            let mm = scales.length_m * 1e3;
            if csv && !json {
                let mut out = String::from("x_mm,y_mm");
                for (name, unit, _) in &columns {
                    out += &format!(",{name}_{unit}");
                }
                out.push('\n');
                for (k, (x, y)) in positions.iter().enumerate() {
                    out += &format!("{:.9e},{:.9e}", x * mm, y * mm);
                    for (_, _, values) in &columns {
                        out += &format!(",{:.9e}", values[k]);
                    }
                    out.push('\n');
                }
                out.pop();
                Ok(out)
            } else {
                let fields: serde_json::Map<String, Value> = columns.iter().map(|(n, u, v)| (n.to_string(), json!({"unit": u, "values": v}))).collect();
                Ok(json!({
                    "model": material.model.name(), "detachment": detachment, "amplitude_deg": amplitude, "time_ms": time_ms,
                    "nr": nr, "nphi": nphi,
                    "x_mm": positions.iter().map(|p| p.0 * mm).collect::<Vec<_>>(),
                    "y_mm": positions.iter().map(|p| p.1 * mm).collect::<Vec<_>>(),
                    "fields": fields,
                })
                .to_string())
            }
        }
    }
}

/// Parses the arguments, runs the command, prints its output or the error (exit code 2).
pub fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(out) => {
            println!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
