//! Runs configurations 1 and 2 of the breakaway paper's Table 3 and prints the results
//! against the paper. `cargo run --release --example breakaway_calibration [trace]`.

use aerostat_fmu::breakaway::params::BreakawayParams;
use aerostat_fmu::breakaway::simulate::{simulate_flight_with, SimOptions};

fn main() {
    let trace = std::env::args().any(|a| a == "trace");
    // A light constant wind for the drift (the paper's HWM-93 Mumbai profile gives a few m/s).
    let wind = |_h: f64| (0.0, 2.5);
    let paper = [
        (5, 0, 5664.0, 1497.0, 3977.0, 4.9),
        (5, 1, 4194.0, 911.0, 3451.0, 6.1),
    ];
    for (bottom, top, h, t, d, v) in paper {
        let p = BreakawayParams {
            holes_bottom: bottom,
            holes_top: top,
            ..BreakawayParams::default()
        };
        let mut k = 0usize;
        let s = simulate_flight_with(&p, &wind, &SimOptions::default(), |t, o| {
            if trace && (k % 20 == 0 || t < 20.0) {
                println!(
                    "  t {t:7.1} h {:7.1} vz {:6.2} V {:5.2} pitch {:6.1} aoa {:6.1} mHe {:6.1} dp {:6.1} vent {:6.3} lift {:8.0}",
                    o.altitude, o.vertical_velocity, o.airspeed, o.pitch.to_degrees(), o.angle_of_attack.to_degrees(),
                    o.helium_mass, o.superpressure, o.vent_rate, o.net_lift
                );
            }
            k += 1;
        });
        match s {
            Ok(s) => println!(
                "config {bottom}b+{top}t: max alt {:.0} (paper {h}), time {:.0} (paper {t}), drift {:.0} (paper {d}), vel {:.2} (paper {v}); apex t {:.0}, He {:.0}/{:.0}/{:.0} kg, max dp {:.0} Pa, max climb {:.1} m/s, max thrust {:.1} N",
                s.max_altitude, s.landing_time, s.drift, s.impact_velocity, s.apex_time, s.helium_initial, s.helium_apex,
                s.helium_landing, s.max_superpressure, s.max_climb_rate, s.max_valve_thrust
            ),
            Err(e) => println!("config {bottom}b+{top}t failed: {e}"),
        }
    }
}
