//! Perception-integrated planning (Duff, Erdem & Patoglu): the manipulation domain's problems,
//! the integration modes, plan replay and validation on true geometry.

pub mod modes;
pub mod nogood;
pub mod plan;
pub mod problem;
pub mod replay;
pub mod run;
pub mod validate;
