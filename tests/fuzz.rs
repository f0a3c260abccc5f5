//! Seeded fuzzing of the library API and the CLI (docs/RELIABILITY.md).
//!
//! Quick mode (the default, part of `cargo test`): 10⁵ single-input mutations through the
//! validator, the accepted ones among a sample of them computed, and a few hundred CLI runs.
//! Long mode: `FUZZ_CASES=1000000 cargo test --release --test fuzz -- --nocapture` (the CLI and
//! compute shares scale with it). `FUZZ_SEED` picks another sequence.
//!
//! Invariants: no panic; a refused input names the input it belongs to (the mutated one, or an
//! input whose rule depends on it); every accepted input computes a finite G(t) and field; the CLI
//! never exits with a panic (status 101) and never runs without end.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use vitreous::app::catalog::{InputKind, inputs};
use vitreous::outputs::fields::{FieldGrid, Quantity};
use vitreous::app::inputs::Inputs;
use vitreous::app::solver::{Solver, check};

/// xorshift64*: deterministic, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

fn cases() -> usize {
    std::env::var("FUZZ_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(100_000)
}

fn seed() -> u64 {
    std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x5EED_1234_ABCD_0001)
}

/// Text a user (or an attacker) might type for an input of `kind`.
fn text_for(rng: &mut Rng, kind: &InputKind) -> String {
    const HOSTILE: [&str; 16] = ["NaN", "inf", "-inf", "", " ", "1e309", "-1e-309", "1e-320", "0", "-0", "-1", "abc", "1,5", "0x10", "9999999999999999999999", "½"];
    if rng.below(4) == 0 {
        return rng.pick(&HOSTILE).to_string();
    }
    match kind {
        InputKind::Number { min, max } | InputKind::OptionalNumber { min, max, .. } => {
            let (lo, hi) = (min.max(-1e6), max.min(1e6));
            // Inside, at the ends, or just beyond.
            match rng.below(4) {
                0 => format!("{}", lo + (hi - lo) * rng.unit()),
                1 => format!("{lo}"),
                2 => format!("{hi}"),
                _ => format!("{}", if rng.below(2) == 0 { lo - 1e-3 * (1.0 + lo.abs()) } else { hi + 1e-3 * (1.0 + hi.abs()) }),
            }
        }
        InputKind::Count { min, max } => format!("{}", (*min as i64 - 2 + rng.below(max - min + 5) as i64)),
        InputKind::Choice { options } => {
            if rng.below(5) == 0 {
                format!("{}x", options[rng.below(options.len())].name)
            } else {
                options[rng.below(options.len())].name.to_string()
            }
        }
    }
}

/// Inputs whose rule depends on `key`, so that a refusal may name them instead.
fn dependents(key: &str) -> &'static [&'static str] {
    match key {
        "eye_radius_mm" => &["lens_distance_mm", "detachment"],
        "lens_distance_mm" => &["detachment"],
        // the smooth onset fixes the whole profile: a peak velocity given is refused under its own name
        "saccade_onset" => &["peak_velocity_deg_s"],
        // A model, wall or law changes which others are representable (solver::check names the rule's inputs).
        "model" | "detached_law" | "detached_wall" | "load" | "release_rate" => &["model", "detached_law", "detached_wall", "load", "release_rate", "lens_distance_mm"],
        _ => &[],
    }
}

/// Builds the solver and computes G(t) and one field: every output finite. The FE models on a
/// fine mesh cost seconds, so the computed sample keeps their mesh at 0.1 or coarser.
fn computes(inputs: &Inputs) -> Result<(), String> {
    let solver = Solver::new(inputs).map_err(|e| format!("accepted but not computed: {e}"))?;
    let g = solver.energy_release(inputs.amplitude_deg).map_err(|e| format!("G(t): {e}"))?;
    if !g.g.iter().chain([&g.g_max]).all(|x| x.is_finite()) {
        return Err("G(t) not finite".into());
    }
    let grid = FieldGrid::new(&solver.basis, 9, 7).map_err(|e| format!("grid: {e}"))?;
    let states = solver.response(inputs.amplitude_deg).map_err(|e| format!("response: {e}"))?.states(0.2);
    let field = grid.evaluate(&solver.basis, &states, 0.0, Quantity::V).map_err(|e| format!("field: {e}"))?;
    if !field.values.iter().all(|x| x.is_finite()) {
        return Err("field not finite".into());
    }
    Ok(())
}

#[test]
fn every_single_input_mutation_is_refused_by_name_or_computes() {
    let mut rng = Rng(seed());
    let specs = inputs();
    let total = cases();
    let compute_every = 100; // one accepted case in 100 is computed in full
    let (mut refused, mut accepted, mut computed) = (0usize, 0usize, 0usize);
    let mut failures: Vec<String> = Vec::new();
    let started = Instant::now();
    for case in 0..total {
        let spec = &specs[rng.below(specs.len())];
        let text = text_for(&mut rng, &spec.kind);
        let mut inputs = Inputs::default();
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            let set = inputs.apply(spec.key, &text);
            set.and_then(|_| check(&inputs).map(|_| ()))
        }));
        let what = format!("case {case}: {} = {text:?}", spec.key);
        match outcome {
            Err(_) => failures.push(format!("{what}: panicked")),
            Ok(Err(e)) => {
                refused += 1;
                match e.field() {
                    Some(f) if f == spec.key || dependents(spec.key).contains(&f) => {}
                    other => failures.push(format!("{what}: refused under {other:?}: {e}")),
                }
            }
            Ok(Ok(())) => {
                accepted += 1;
                let cheap = !inputs.model.caps().uses_mesh || inputs.mesh_size >= 0.1;
                if accepted % compute_every == 0 && cheap {
                    computed += 1;
                    match catch_unwind(AssertUnwindSafe(|| computes(&inputs))) {
                        Err(_) => failures.push(format!("{what}: panicked while computing")),
                        Ok(Err(e)) => failures.push(format!("{what}: {e}")),
                        Ok(Ok(())) => {}
                    }
                }
            }
        }
        if failures.len() > 20 {
            break;
        }
    }
    eprintln!(
        "library fuzz: {total} cases ({refused} refused, {accepted} accepted, {computed} computed) in {:.1} s, {} failures",
        started.elapsed().as_secs_f64(),
        failures.len()
    );
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
    assert!(refused > total / 10 && accepted > total / 10, "the generator should both pass and break the validator");
}

/// clap's words for an argument it could not parse (it names the argument itself).
const CLAP_WORDS: [&str; 6] = ["unexpected argument", "invalid value", "unrecognized subcommand", "a value is required", "cannot be used multiple times", "required arguments were not provided"];

/// Runs the CLI with a time limit; (status, stderr).
/// Runs the CLI: its exit code and stderr, or — past `limit` — stderr of the stopped run if it
/// was reporting progress (`Ok((None, …))`: long work that shows it is alive, bounded by the
/// validator's steps), else an error.
fn run_cli(args: &[String], limit: Duration) -> Result<(Option<i32>, String), String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_vitreous"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| e.to_string())?;
    let started = Instant::now();
    let read_stderr = |child: &mut std::process::Child| {
        let mut stderr = String::new();
        use std::io::Read;
        if let Some(mut pipe) = child.stderr.take() {
            let _ = pipe.read_to_string(&mut stderr);
        }
        stderr
    };
    loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            return Ok((status.code(), read_stderr(&mut child)));
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            let stderr = read_stderr(&mut child);
            let progress = format!("{}: ", args[0]);
            return if stderr.lines().any(|l| l.starts_with(&progress)) {
                Ok((None, stderr))
            } else {
                Err(format!("still running after {} s, silently", limit.as_secs()))
            };
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

#[test]
fn the_cli_never_panics_or_hangs_on_random_flags() {
    let mut rng = Rng(seed() ^ 0xC11);
    let runs = (cases() / 300).max(100);
    let specs: Vec<_> = inputs().iter().filter(|s| !s.flag.is_empty()).collect();
    let commands = ["modes", "err", "saccade", "fields", "catalog", "threshold", "progression", "traction", "disc", "bogus"];
    // What a refusal may name: the catalog's inputs and the commands' own arguments.
    let known: Vec<&str> = inputs().iter().map(|s| s.key).chain(["detachments", "amplitudes", "step", "time_ms", "quantity", "nr", "nphi", "points", "samples", "basis", "uncertainty", "inputs"]).collect();
    let mut failures = Vec::new();
    let mut reporting = 0;
    let started = Instant::now();
    for run in 0..runs {
        let command = rng.pick(&commands);
        let mut args = vec![command.to_string()];
        for _ in 0..1 + rng.below(3) {
            let spec = specs[rng.below(specs.len())];
            args.push(format!("--{}", spec.flag));
            args.push(text_for(&mut rng, &spec.kind));
        }
        // Keep the slow commands small (their lists and steps are bounded by the validator anyway).
        match command {
            "saccade" | "err" | "fields" if !args.iter().any(|a| a == "--amplitude") => args.extend(["--amplitude".into(), "20".into()]),
            "threshold" => args.extend(["--detachments".into(), "0.136,0.236".into(), "--amplitudes".into(), "20,40".into()]),
            _ => {}
        }
        if rng.below(2) == 0 {
            args.push("--json".into());
        }
        let heavy = args.windows(2).any(|w| w[0] == "--model" && w[1].starts_with("fe")) || command == "progression";
        let limit = Duration::from_secs(if heavy { 120 } else { 30 });
        match run_cli(&args, limit) {
            Err(e) => failures.push(format!("run {run} {args:?}: {e}")),
            Ok((None, _)) => reporting += 1,
            Ok((code, stderr)) => {
                if code == Some(101) || stderr.contains("panicked") {
                    failures.push(format!("run {run} {args:?}: panic: {}", stderr.lines().next().unwrap_or("")));
                } else if code != Some(0) {
                    // The refusal's line names what to change: an input of the catalog, one of the
                    // command's own arguments, or (clap's own words) the argument it could not parse.
                    let line = stderr.lines().find(|l| l.starts_with("error")).unwrap_or("");
                    let named = line.strip_prefix("error: ").and_then(|rest| rest.split(':').next()).is_some_and(|name| known.contains(&name))
                        || CLAP_WORDS.iter().any(|w| line.contains(w));
                    if line.is_empty() {
                        failures.push(format!("run {run} {args:?}: exit {code:?} without an error line: {stderr}"));
                    } else if !named {
                        failures.push(format!("run {run} {args:?}: the refusal names no input: {line}"));
                    }
                }
            }
        }
    }
    eprintln!("CLI fuzz: {runs} runs in {:.1} s ({reporting} stopped at the time limit while reporting progress), {} failures", started.elapsed().as_secs_f64(), failures.len());
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
