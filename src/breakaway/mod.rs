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
//! # Calibration (examples/breakaway_calibration.rs)
//! Calibrated on Table 3's configurations 1 and 2 only, with the HWM-93 Mumbai winter
//! profile: `hole_diameter` 0.265 m and `hull_superpressure` 10 Pa by a grid search on the
//! two maximum altitudes, then `descent_drag_area` 105 m² on configuration 1's terminal
//! velocity. Result (winter): config 1: 5707 m (paper 5664), 1679 s (1497), 4.90 m/s (4.9);
//! config 2: 4130 m (4194), 899 s (911), 9.4 m/s (6.1). Drift depends on the season, which
//! the paper does not state. The results are sensitive to the fin efficiency η_f (ascent
//! attitude sets the holes' heights); see the example `breakaway_scan`.

pub mod added_mass;
pub mod aero;
pub mod dynamics;
pub mod fmu;
pub mod gas;
pub mod hull;
pub mod params;
pub mod rigid_body;
pub mod simulate;
