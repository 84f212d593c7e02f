//! Breakaway aerostat with emergency deflation valves (seed 000): 6-DOF ascent with added
//! mass, cross-fin aerodynamics and a ballonet-held hull pressure; point-mass (or 6-DOF)
//! descent on a flaccid hull. Physics as small pure functions, composed in [`dynamics`].
//!
//! * [`added_mass`]: Lamb's k-factors (Fossen's form), M_A, C_A(ν);
//! * [`hull`]: hull profile trait (default: 40 m × 13 m ellipsoid, the GNVR polynomial was
//!   not available) and the Jones & DeLaurier hull integrals with Hopkins' x0;
//! * [`aero`]: cross-fin aerodynamics (Jones & DeLaurier / Mueller / Li & Nahon) with
//!   Jorgensen's cross-flow, per-fin local velocities, valid for any flow direction;
//! * [`gas`]: helium, ballonet superpressure, hole hydrostatics, orifice flow, valve ramp;
//! * [`rigid_body`]: Fossen M_RB/C_RB about the CV with the CG offset, quaternions;
//! * [`params`]: Table 1 and the model's own (calibrated) parameters;
//! * [`dynamics`]: the ODE (state layout, phases, events, outputs);
//! * [`simulate`]: breakage-to-touchdown run with the crate's DOPRI5 integrator.
//!
//! # Calibration (examples/breakaway_calibration.rs, through the FMU's `Model`)
//! Calibrated on Table 3's configurations 1 and 2 only (3–8 are held out), reading "time
//! to descend" as breakage → ground contact: from the apex it would need a mean descent
//! rate (5664 m/1497 s = 3.8 m/s, 4194 m/911 s = 4.6 m/s) below the terminal velocity at
//! the ground (4.9, 6.1 m/s), impossible for a constant net weight and drag area since the
//! fall is faster in thinner air. Values: `hole_diameter` 0.25 m (C_d 0.6),
//! `hull_superpressure` 30 Pa, `fin_efficiency` η_f 0.45, `descent_drag_area` 110 m² and
//! the HWM-93 Mumbai *spring* profile (the paper does not name its season: choosing it on
//! configurations 1–2 is part of the calibration), and `descent_vent_factor` 0.25 (top
//! holes on the flaccid hull vent a quarter of their taut discharge: slack fabric folds
//! over the valve; without it, 1.0, config 2 lands at 9.1 m/s, +50 %). Result (asserted
//! in tests/breakaway_table3.rs): config 1: 5567 m (paper 5664, −1.7 %), 1480 s (1497,
//! −1.1 %), drift 4280 m (3977, +7.6 %), 4.86 m/s (4.9, −0.8 %); config 2: 4568 m (4194,
//! +8.9 %), 1024 s (911, +12.4 %), drift 2876 m (3451, −16.7 %), 6.81 m/s (6.1, +11.6 %).
//! Still short: configuration 2's time to descend and terminal velocity, which the vent
//! factor trades against each other (balanced at ≈ +12 % each), and above all its drift,
//! set in the ascent: configuration 2 reaches its steep nose-up climb earlier and drifts
//! less; no setting of the calibration parameters brings the ratio of the two drifts
//! (model 0.67) near the paper's 0.87, and the drift is extremely sensitive to η_f
//! (config 1: 2870 m at 0.43, 5860 m at 0.47).

pub mod added_mass;
pub mod aero;
pub mod dynamics;
pub mod fmu;
pub mod gas;
pub mod hull;
pub mod params;
pub mod rigid_body;
pub mod simulate;
