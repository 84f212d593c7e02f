//! Breakaway aerostat with emergency deflation valves (seed 000): 6-DOF ascent with added
//! mass, cross-fin aerodynamics and a ballonet-held hull pressure; point-mass (or 6-DOF)
//! descent on a flaccid hull. Physics as small pure functions, composed in [`dynamics`].

pub mod added_mass;
pub mod aero;
pub mod dynamics;
pub mod gas;
pub mod hull;
pub mod params;
pub mod rigid_body;
pub mod simulate;
