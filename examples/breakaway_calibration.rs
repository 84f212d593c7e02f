//! Calibration of the breakaway model on configurations 1 and 2 of the paper's Table 3
//! (5 bottom holes; 5 bottom + 1 top), and the printout of both against the paper.
//!
//! `cargo run --release --example breakaway_calibration [grid] [trace] [season]`
//! * default: runs both configurations with `BreakawayParams::default()` and prints them;
//! * `grid`: searches hole diameter × bottom superpressure for the two maximum altitudes,
//!   then scales the descent drag area to config 1's terminal velocity;
//! * `trace`: prints the time history;
//! * season: one of the shipped HWM-93 Mumbai profiles (default `mumbai_winter`) for the
//!   drift; the paper does not say which season its Table 3 uses.

use aerostat_fmu::breakaway::params::BreakawayParams;
use aerostat_fmu::breakaway::simulate::{simulate_flight_with, FlightSummary, SimOptions};
use aerostat_fmu::wind::WindProfile;

const PAPER: [(u32, u32, f64, f64, f64, f64); 2] = [
    (5, 0, 5664.0, 1497.0, 3977.0, 4.9),
    (5, 1, 4194.0, 911.0, 3451.0, 6.1),
];

fn run(p: &BreakawayParams, wind: &WindProfile, trace: bool) -> Result<FlightSummary, String> {
    let mut k = 0usize;
    simulate_flight_with(p, wind, &SimOptions::default(), |t, o| {
        if trace && (k % 20 == 0 || t < 20.0) {
            println!(
                "  t {t:7.1} h {:7.1} vz {:6.2} V {:5.2} pitch {:6.1} aoa {:6.1} mHe {:6.1} dp {:6.1} vent {:6.3} lift {:8.0}",
                o.altitude,
                o.vertical_velocity,
                o.airspeed,
                o.pitch.to_degrees(),
                o.angle_of_attack.to_degrees(),
                o.helium_mass,
                o.superpressure,
                o.vent_rate,
                o.net_lift
            );
        }
        k += 1;
    })
}

fn config(base: &BreakawayParams, bottom: u32, top: u32) -> BreakawayParams {
    BreakawayParams {
        holes_bottom: bottom,
        holes_top: top,
        ..base.clone()
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let trace = args.iter().any(|a| a == "trace");
    let grid = args.iter().any(|a| a == "grid");
    let season = args
        .iter()
        .skip(1)
        .find(|a| a.starts_with("mumbai_"))
        .cloned()
        .unwrap_or_else(|| "mumbai_winter".into());
    let path = format!("{}/resources/wind/{season}.csv", env!("CARGO_MANIFEST_DIR"));
    let profile = WindProfile::from_file(std::path::Path::new(&path)).expect("wind profile");
    let wind = profile;
    let mut base = BreakawayParams::default();
    if grid {
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for i in 0..=40 {
            let d = 0.20 + 0.005 * i as f64;
            for j in 0..=20 {
                let dp = 5.0 * j as f64;
                let p = BreakawayParams {
                    hole_diameter: d,
                    hull_superpressure: dp,
                    ..base.clone()
                };
                let a = run(&config(&p, 5, 0), &wind, false);
                let b = run(&config(&p, 5, 1), &wind, false);
                if let (Ok(a), Ok(b)) = (a, b) {
                    let err = ((a.max_altitude - 5664.0) / 5664.0).powi(2)
                        + ((b.max_altitude - 4194.0) / 4194.0).powi(2);
                    if err < best.0 {
                        best = (err, d, dp);
                    }
                }
            }
        }
        println!(
            "grid best: hole_diameter {:.3} m, hull_superpressure {:.0} Pa (rms rel err {:.4})",
            best.1,
            best.2,
            (best.0 / 2.0).sqrt()
        );
        base.hole_diameter = best.1;
        base.hull_superpressure = best.2;
        for _ in 0..4 {
            if let Ok(s) = run(&config(&base, 5, 0), &wind, false) {
                if s.impact_velocity.is_finite() && s.impact_velocity > 0.0 {
                    base.descent_drag_area *= (s.impact_velocity / 4.9).powi(2);
                }
            }
        }
        println!("descent_drag_area {:.1} m²", base.descent_drag_area);
    }
    println!(
        "params: hole_diameter {:.3} m, hull_superpressure {:.0} Pa, descent_drag_area {:.1} m², wind {season}",
        base.hole_diameter, base.hull_superpressure, base.descent_drag_area
    );
    for (bottom, top, h, t, d, v) in PAPER {
        match run(&config(&base, bottom, top), &wind, trace) {
            Ok(s) => println!(
                "config {bottom}b+{top}t: max alt {:.0} (paper {h}), time {:.0} (paper {t}), drift {:.0} (paper {d}), vel {:.2} (paper {v}); apex t {:.0}, He {:.0}/{:.0}/{:.0} kg, max dp {:.0} Pa, max climb {:.1} m/s, max thrust {:.1} N",
                s.max_altitude,
                s.landing_time,
                s.drift,
                s.impact_velocity,
                s.apex_time,
                s.helium_initial,
                s.helium_apex,
                s.helium_landing,
                s.max_superpressure,
                s.max_climb_rate,
                s.max_valve_thrust
            ),
            Err(e) => println!("config {bottom}b+{top}t failed: {e}"),
        }
    }
}
