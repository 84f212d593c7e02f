//! Benchmarks of the packaged FMUs, loaded as a master loads them (unzip, dlopen, the FMI
//! calls), with the in-process model (no C boundary) as the FMI-overhead baseline.
//!
//! `cargo run --release -p fmu-bench [-- --quick]`, after `cargo run --release -p fmu-build`.
//! `--quick` is CI's smoke mode: one repetition, figures printed but not meaningful.
//! Results are medians over repeated runs.

#[allow(dead_code)] // the generic master exposes more calls than these scenarios use
mod master;

use aerostat_fmu::fmi2::Logger;
use aerostat_fmu::model::{Context, Model, StepResult};
use aerostat_fmu::variables::Values;
use master::Fmu;
use std::path::PathBuf;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace")
        .to_path_buf()
}

/// One breakaway flight result: wall time, outputs, solver work.
struct Flight {
    wall: f64,
    max_altitude: f64,
    landing_time: f64,
    drift: f64,
    impact_velocity: f64,
    steps: i32,
    rhs: i32,
}

/// Configuration 1 from breakage to touchdown through the C ABI at communication step `h`.
fn breakaway_abi(fmu: &Fmu, h: f64) -> Result<Flight, String> {
    let s = fmu.instantiate("bench")?;
    s.setup(0.0, None)?;
    s.enter_init()?;
    s.exit_init()?;
    let landed = fmu.vr("landed");
    let _ = landed;
    let vr = [
        fmu.vr("max_altitude"),
        fmu.vr("landing_time"),
        fmu.vr("drift"),
        fmu.vr("impact_velocity"),
    ];
    let vr_landing = fmu.vr("landing_time");
    let t0 = Instant::now();
    let mut t = 0.0;
    loop {
        s.do_step(t, h);
        t += h;
        // A master polls an output each step; stop once the flight is over.
        if s.get_real(vr_landing)? > 0.0 || t > 10_000.0 {
            break;
        }
    }
    let wall = t0.elapsed().as_secs_f64();
    let mut out = [0.0; 4];
    s.get_reals(&vr, &mut out)?;
    Ok(Flight {
        wall,
        max_altitude: out[0],
        landing_time: out[1],
        drift: out[2],
        impact_velocity: out[3],
        steps: s.get_integer(fmu.vr("solver_steps"))?,
        rhs: s.get_integer(fmu.vr("solver_rhs_evaluations"))?,
    })
}

/// The same flight through the model in process: the FMI layer's cost is what is missing.
fn breakaway_in_process(h: f64) -> Flight {
    use aerostat_fmu::breakaway::fmu::{Breakaway, V, VARIABLES};
    let logger = Logger::silent();
    let res = repo().join("resources");
    let ctx = Context {
        logger: &logger,
        resource_dir: Some(&res),
        tolerance: Some(
            aerostat_fmu::breakaway::fmu::INFO
                .default_experiment
                .tolerance,
        ),
    };
    let mut v = Values::from_table(VARIABLES);
    let mut m = Breakaway::default();
    m.initialize(&ctx, &v, 0.0).expect("initialize");
    let t0 = Instant::now();
    let mut t = 0.0;
    loop {
        let r = m.do_step(&ctx, &v, t, t + h).expect("step");
        assert_eq!(r, StepResult::Completed);
        t += h;
        m.write_outputs(&mut v);
        if v.real(V::LandingTime) > 0.0 || t > 10_000.0 {
            break;
        }
    }
    Flight {
        wall: t0.elapsed().as_secs_f64(),
        max_altitude: v.real(V::MaxAltitude),
        landing_time: v.real(V::LandingTime),
        drift: v.real(V::Drift),
        impact_velocity: v.real(V::ImpactVelocity),
        steps: v.integer(V::SolverSteps),
        rhs: v.integer(V::SolverRhsEvaluations),
    }
}

/// The tensegrity ascent (2.537 kg, from the ground, 3 h) at a communication step `h`.
fn tensegrity_ascent(fmu: &Fmu, h: f64) -> Result<(f64, f64, i32), String> {
    let s = fmu.instantiate("bench")?;
    s.setup(0.0, Some(3.0 * 3600.0))?;
    s.enter_init()?;
    s.exit_init()?;
    let mut t = 0.0;
    let t0 = Instant::now();
    while t < 3.0 * 3600.0 - 1e-9 {
        s.do_step(t, h);
        t += h;
    }
    let wall = t0.elapsed().as_secs_f64();
    let alt = s.get_real(fmu.vr("altitude"))?;
    let steps = s.get_integer(fmu.vr("solver_steps"))?;
    s.terminate()?;
    Ok((wall, alt, steps))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(1e-300)
}

fn main() -> Result<(), String> {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 1 } else { 15 };
    let work = std::env::temp_dir().join(format!("fmu-bench-{}", std::process::id()));
    let fmu_dir = repo().join("target/fmu");
    let brk = Fmu::load(&fmu_dir.join("BreakawayAerostat.fmu"), &work)?;
    let teg = Fmu::load(&fmu_dir.join("TensegrityAerostat.fmu"), &work)?;
    println!(
        "fmu-bench ({reps} runs each, medians{})",
        if quick { ", --quick: smoke only" } else { "" }
    );

    println!("\nBreakawayAerostat, configuration 1, default wind, breakage to touchdown, C ABI:");
    println!("  step (s)   wall (ms)   RTF      steps   rhs evals   max alt (m)   landing (s)");
    let mut flights = Vec::new();
    for h in [0.1, 1.0, 10.0] {
        let mut walls = Vec::new();
        let mut last = None;
        for _ in 0..reps {
            let f = breakaway_abi(&brk, h)?;
            walls.push(f.wall);
            last = Some(f);
        }
        let f = last.expect("one run");
        let w = median(walls);
        println!(
            "  {h:>8}   {:>9.3}   {:>6.0}   {:>6}   {:>9}   {:>11.3}   {:>11.3}",
            w * 1e3,
            f.landing_time / w,
            f.steps,
            f.rhs,
            f.max_altitude,
            f.landing_time
        );
        flights.push((h, w, f));
    }
    let (a, b) = (&flights[0].2, &flights[2].2);
    let worst = [
        rel(a.max_altitude, b.max_altitude),
        rel(a.landing_time, b.landing_time),
        rel(a.drift, b.drift),
        rel(a.impact_velocity, b.impact_velocity),
    ]
    .into_iter()
    .fold(0.0f64, f64::max);
    println!(
        "  0.1 s against 10 s: largest relative difference of the Table 3 metrics {worst:.1e}"
    );

    let mut walls = Vec::new();
    for _ in 0..reps {
        walls.push(breakaway_in_process(1.0).wall);
    }
    let w_in = median(walls);
    let w_abi = flights[1].1;
    println!(
        "  FMI overhead at a 1 s step: C ABI {:.3} ms against in-process model {:.3} ms: {:+.1} %",
        w_abi * 1e3,
        w_in * 1e3,
        100.0 * (w_abi / w_in - 1.0)
    );

    println!("\nTensegrityAerostat ascent, 3 h simulated, C ABI:");
    for h in [1.0, 10.0, 60.0] {
        let mut walls = Vec::new();
        let mut last = (0.0, 0);
        for _ in 0..reps {
            let (w, alt, steps) = tensegrity_ascent(&teg, h)?;
            walls.push(w);
            last = (alt, steps);
        }
        let w = median(walls);
        println!(
            "  step {h:>5} s: wall {:.3} ms, real-time factor {:.0}, altitude {:.3} m, {} internal steps",
            w * 1e3,
            3.0 * 3600.0 / w,
            last.0,
            last.1
        );
    }
    let _ = std::fs::remove_dir_all(&work);
    Ok(())
}
