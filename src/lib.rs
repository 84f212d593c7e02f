//! Aerostat flight dynamics exported as FMI 2.0 co-simulation slaves.
//!
//! One shared library holds every model (see [`models`]); the FMI 2.0 layer ([`fmi2`]) is
//! written once and driven by each model's variable table ([`variables`]).

pub mod atmosphere;
pub mod breakaway;
pub mod codec;
pub mod fmi2;
pub mod integrator;
pub mod mission;
pub mod model;
pub mod models;
pub mod roots;
pub mod tensegrity;
pub mod uri;
pub mod variables;
pub mod wind;
pub mod xml;
