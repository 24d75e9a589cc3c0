//! The algebra core: dual numbers, quaternions, dual quaternions and screw geometry.
//!
//! This module knows nothing of the language: every type is a small `Copy` struct with the
//! standard operator traits, and every domain error is an [`AlgebraError`].

pub mod vector;

pub use vector::{Vec2, Vec3};
mod stub_types;
pub use stub_types::*;
