//! Prints configuration 1 and 2 maximum altitudes over a small grid of hole diameter and
//! bottom superpressure (exploration aid for the calibration).
use aerostat_fmu::breakaway::params::BreakawayParams;
use aerostat_fmu::breakaway::simulate::simulate_flight;

fn main() {
    let wind = |_h: f64| (0.0, 0.0);
    for dp in [0.0, 100.0, 200.0, 400.0] {
        for d in [0.22, 0.26, 0.30, 0.34, 0.38] {
            let p = BreakawayParams {
                hole_diameter: d,
                hull_superpressure: dp,
                ..BreakawayParams::default()
            };
            let a = simulate_flight(
                &BreakawayParams {
                    holes_top: 0,
                    ..p.clone()
                },
                &wind,
            );
            let b = simulate_flight(&BreakawayParams { holes_top: 1, ..p }, &wind);
            let f = |r: Result<aerostat_fmu::breakaway::simulate::FlightSummary, String>| {
                r.map(|s| {
                    format!(
                        "{:5.0} m @{:4.0} s He {:3.0}",
                        s.max_altitude, s.apex_time, s.helium_apex
                    )
                })
                .unwrap_or_else(|e| e)
            };
            println!("dp {dp:4.0} d {d:.2}: c1 {} | c2 {}", f(a), f(b));
        }
    }
}
