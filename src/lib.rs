//! Aerostat flight dynamics exported as FMI 2.0 co-simulation slaves.

pub mod atmosphere;
pub mod breakaway;
pub mod integrator;
pub mod wind;
