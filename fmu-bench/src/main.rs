//! Benchmarks of the packaged FMUs, loaded as a master loads them.
//!
//! `cargo run --release -p fmu-bench [-- --quick]` (build the FMUs first with
//! `cargo run --release -p fmu-build`). `--quick` is CI's smoke mode: one repetition, no
//! timing claims.

#[allow(dead_code)] // the setters are used by the breakaway scenarios (issue 6)
mod master;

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
        .unwrap()
        .to_path_buf()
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

fn main() -> Result<(), String> {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 1 } else { 21 };
    let work = std::env::temp_dir().join(format!("fmu-bench-{}", std::process::id()));
    let fmu_dir = repo().join("target/fmu");
    let teg = Fmu::load(&fmu_dir.join("TensegrityAerostat.fmu"), &work)?;
    println!("TensegrityAerostat ascent, 3 h simulated, through the C ABI ({reps} runs, median):");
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
