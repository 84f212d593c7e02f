//! Exploration aid: sensitivity of configurations 1 and 2 to a few model choices
//! (fin efficiency, descent model), with the calibrated defaults otherwise.
use aerostat_fmu::breakaway::params::{BreakawayParams, DescentModel};
use aerostat_fmu::breakaway::simulate::{simulate_flight, FlightSummary};

fn show(name: &str, p: &BreakawayParams) {
    let wind = |_h: f64| (0.0, 2.5);
    let f = |r: Result<FlightSummary, String>| {
        r.map(|s| {
            format!(
                "{:5.0} m, apex {:4.0} s, land {:5.0} s, drift {:5.0} m, {:4.1} m/s",
                s.max_altitude, s.apex_time, s.landing_time, s.drift, s.impact_velocity
            )
        })
        .unwrap_or_else(|e| e)
    };
    let a = simulate_flight(
        &BreakawayParams {
            holes_top: 0,
            ..p.clone()
        },
        &wind,
    );
    let b = simulate_flight(
        &BreakawayParams {
            holes_top: 1,
            ..p.clone()
        },
        &wind,
    );
    println!("{name:>18}: c1 {} | c2 {}", f(a), f(b));
}

fn main() {
    let base = BreakawayParams::default();
    show("defaults", &base);
    for eta in [0.3, 0.5, 0.6] {
        let mut p = base.clone();
        p.aero.eta_f = eta;
        show(&format!("eta_f {eta}"), &p);
    }
    show(
        "6-DOF descent",
        &BreakawayParams {
            descent_model: DescentModel::SixDof,
            ..base.clone()
        },
    );
    show(
        "jet thrust on",
        &BreakawayParams {
            include_jet_thrust: true,
            ..base.clone()
        },
    );
}
