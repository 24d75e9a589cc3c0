// TEMPORARY stub (not committed): replaced by the algebra branch.
use std::ops::*;
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dual {
    pub a: f64,
    pub b: f64,
}
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Quat {
    pub w: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DualQuat {
    pub q: Quat,
    pub qo: Quat,
}
#[derive(Clone, Debug, PartialEq)]
pub struct AlgebraError {
    pub message: String,
}
impl std::fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}
impl Dual {
    pub fn new(a: f64, b: f64) -> Self {
        Dual { a, b }
    }
    pub fn inverse(self) -> Result<Dual, AlgebraError> {
        Ok(self)
    }
    pub fn checked_div(self, o: Dual) -> Result<Dual, AlgebraError> {
        Ok(self * o)
    }
    pub fn powi(self, _n: i64) -> Result<Dual, AlgebraError> {
        Ok(self)
    }
    pub fn powf(self, _n: f64) -> Result<Dual, AlgebraError> {
        Ok(self)
    }
}
impl Quat {
    pub fn new(w: f64, x: f64, y: f64, z: f64) -> Self {
        Quat { w, x, y, z }
    }
    pub fn inverse(self) -> Result<Quat, AlgebraError> {
        Ok(self)
    }
    pub fn powi(self, _n: i64) -> Result<Quat, AlgebraError> {
        Ok(self)
    }
    pub fn from_parts(w: f64, v: super::Vec3) -> Self {
        Quat {
            w,
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
    pub fn pure(v: super::Vec3) -> Self {
        Self::from_parts(0.0, v)
    }
}
impl DualQuat {
    pub fn new(q: Quat, qo: Quat) -> Self {
        DualQuat { q, qo }
    }
    pub fn inverse(self) -> Result<DualQuat, AlgebraError> {
        Ok(self)
    }
    pub fn powi(self, _n: i64) -> Result<DualQuat, AlgebraError> {
        Ok(self)
    }
    pub fn checked_div_dual(self, _d: Dual) -> Result<DualQuat, AlgebraError> {
        Ok(self)
    }
}
macro_rules! ops {
    ($t:ty) => {
        impl Add for $t {
            type Output = $t;
            fn add(self, _o: $t) -> $t {
                self
            }
        }
        impl Sub for $t {
            type Output = $t;
            fn sub(self, _o: $t) -> $t {
                self
            }
        }
        impl Mul for $t {
            type Output = $t;
            fn mul(self, _o: $t) -> $t {
                self
            }
        }
        impl Mul<f64> for $t {
            type Output = $t;
            fn mul(self, _o: f64) -> $t {
                self
            }
        }
        impl Div<f64> for $t {
            type Output = $t;
            fn div(self, _o: f64) -> $t {
                self
            }
        }
        impl Neg for $t {
            type Output = $t;
            fn neg(self) -> $t {
                self
            }
        }
    };
}
ops!(Dual);
ops!(Quat);
ops!(DualQuat);
impl Div for Dual {
    type Output = Dual;
    fn div(self, _o: Dual) -> Dual {
        self
    }
}
