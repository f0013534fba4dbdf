//! The reports of `hotadvisor calibrate`: the lab fits ([`lab`]), the friction factor
//! against a depth log ([`friction_factor`]) and against the trips of a WITSML time log
//! ([`trips`]).

pub mod friction_factor;
pub mod lab;
pub mod trips;
