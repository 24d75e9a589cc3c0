//! DQ: a scripting language in which dual numbers, quaternions and dual quaternions are built-in
//! types, and moving a point, a line or a plane by a screw motion is one call.

pub mod algebra;
pub mod diagnostic;
pub mod render;
pub mod syntax;
