//! 2-D arrays as matrices, as Asymptote has them: `transpose`, `identity`, `inverse`,
//! `solve` and `determinant`, by Gaussian elimination with partial pivoting.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::Builtin;
use crate::runtime::{RtError, Runtime};
use crate::value::{Array, Value};

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Matrices", table())]
}

/// The size of a square matrix, or an error naming `what` needs one.
fn square(a: &[Vec<f64>], what: &str) -> Result<usize, RtError> {
    let n = a.len();
    match a.iter().find(|r| r.len() != n) {
        Some(r) => Err(RtError::new(format!(
            "{what} needs a square matrix, found a row of {} in a matrix of {n} row{}",
            r.len(),
            if n == 1 { "" } else { "s" }
        ))),
        None => Ok(n),
    }
}

/// Reserves and charges the work of eliminating an n×n matrix with `cols` right-hand sides.
fn charge_elimination(m: &mut dyn Runtime, n: usize, cols: usize) -> Result<(), RtError> {
    m.check_array_len(n.saturating_mul(n.saturating_add(cols)))?;
    m.charge(
        (n as u64)
            .saturating_mul(n as u64)
            .saturating_mul((n + cols) as u64),
    )
}

/// Solves a·x = b for the columns of b (n×k, row-major), or says the matrix is singular: a
/// pivot below n·ε times the largest entry counts as zero, since the result would be noise.
fn solve_columns(
    mut a: Vec<Vec<f64>>,
    mut b: Vec<Vec<f64>>,
    what: &str,
) -> Result<Vec<Vec<f64>>, RtError> {
    let n = a.len();
    let scale = a.iter().flatten().fold(0.0_f64, |s, x| s.max(x.abs()));
    let tiny = scale * f64::EPSILON * n as f64;
    for col in 0..n {
        let pivot_row = (col..n)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        let pivot = a[pivot_row][col];
        // A NaN pivot is singular too.
        if pivot.abs() <= tiny || pivot.is_nan() {
            return Err(RtError::new(format!("{what}: the matrix is singular")));
        }
        a.swap(col, pivot_row);
        b.swap(col, pivot_row);
        for row in col + 1..n {
            let factor = a[row][col] / pivot;
            if factor == 0.0 {
                continue;
            }
            let (upper, lower) = a.split_at_mut(row);
            for (x, p) in lower[0][col..].iter_mut().zip(&upper[col][col..]) {
                *x -= factor * p;
            }
            let (upper, lower) = b.split_at_mut(row);
            for (x, p) in lower[0].iter_mut().zip(&upper[col]) {
                *x -= factor * p;
            }
        }
    }
    // Back substitution.
    for col in (0..n).rev() {
        for k in 0..b[col].len() {
            let mut x = b[col][k];
            for j in col + 1..n {
                x -= a[col][j] * b[j][k];
            }
            b[col][k] = x / a[col][col];
        }
    }
    Ok(b)
}

fn identity_matrix(n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| (0..n).map(|j| if i == j { 1.0 } else { 0.0 }).collect())
        .collect()
}

/// The determinant by elimination: the product of the pivots, with the sign of the row swaps
/// (0 when a column has no pivot, as in Asymptote: no error).
fn determinant_of(mut a: Vec<Vec<f64>>) -> f64 {
    let n = a.len();
    let mut det = 1.0;
    for col in 0..n {
        let pivot_row = (col..n)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        let pivot = a[pivot_row][col];
        if pivot == 0.0 {
            return 0.0;
        }
        if pivot_row != col {
            a.swap(col, pivot_row);
            det = -det;
        }
        det *= pivot;
        for row in col + 1..n {
            let factor = a[row][col] / pivot;
            let (upper, lower) = a.split_at_mut(row);
            for (x, p) in lower[0][col..].iter_mut().zip(&upper[col][col..]) {
                *x -= factor * p;
            }
        }
    }
    det
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("T[][] transpose(T[][] a)", "The transpose of a rectangular matrix: row i of the result is column i of a.", m; |a: Array| {
            let rows: Vec<Vec<Value>> = a.borrow().iter().map(|r| r.as_array().unwrap_or_default()).collect();
            let cols = rows.first().map_or(0, Vec::len);
            if let Some(r) = rows.iter().find(|r| r.len() != cols) {
                return Err(RtError::new(format!("transpose needs a rectangular matrix, found rows of {cols} and of {}", r.len())));
            }
            m.check_array_len(rows.len().saturating_mul(cols))?;
            Ok::<_, RtError>(Value::array((0..cols).map(|j| Value::array(rows.iter().map(|r| r[j].clone()).collect())).collect()))
        }),
        builtin!("real[][] identity(int n)", "The n×n identity matrix.", m; |n: i64| {
            let n = usize::try_from(n).map_err(|_| RtError::new(format!("identity({n}): the size must be ≥ 0")))?;
            m.check_array_len(n.saturating_mul(n))?;
            Ok::<_, RtError>(identity_matrix(n))
        }),
        builtin!("real[][] inverse(real[][] a)", "The inverse of a square matrix (an error if it is singular).", m; |a: Vec<Vec<f64>>| {
            let n = square(&a, "inverse")?;
            charge_elimination(m, n, n)?;
            solve_columns(a, identity_matrix(n), "inverse")
        }),
        builtin!("real[] solve(real[][] a, real[] b)", "The x with a·x = b, for a square a (an error if it is singular).", m; |a: Vec<Vec<f64>>, b: Vec<f64>| {
            let n = square(&a, "solve")?;
            if b.len() != n {
                return Err(RtError::new(format!("solve: a has {n} rows but b has {} elements", b.len())));
            }
            charge_elimination(m, n, 1)?;
            let x = solve_columns(a, b.into_iter().map(|x| vec![x]).collect(), "solve")?;
            Ok::<_, RtError>(x.into_iter().map(|r| r[0]).collect::<Vec<f64>>())
        }),
        builtin!("real[][] solve(real[][] a, real[][] b)", "The x with a·x = b for each column of b, for a square a (an error if it is singular).", m; |a: Vec<Vec<f64>>, b: Vec<Vec<f64>>| {
            let n = square(&a, "solve")?;
            let k = b.first().map_or(0, Vec::len);
            if b.len() != n || b.iter().any(|r| r.len() != k) {
                return Err(RtError::new(format!("solve: a has {n} rows but b is not a matrix of {n} rows of equal length")));
            }
            charge_elimination(m, n, k)?;
            solve_columns(a, b, "solve")
        }),
        builtin!("real determinant(real[][] a)", "The determinant of a square matrix.", m; |a: Vec<Vec<f64>>| {
            let n = square(&a, "determinant")?;
            charge_elimination(m, n, 0)?;
            Ok::<_, RtError>(determinant_of(a))
        }),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// Deterministic pseudo-random entries in [-1, 1) (a 64-bit LCG).
    fn random_matrix(seed: &mut u64, rows: usize, cols: usize) -> Vec<Vec<f64>> {
        let mut next = || {
            *seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (*seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        (0..rows)
            .map(|_| (0..cols).map(|_| next()).collect())
            .collect()
    }

    fn to_na(a: &[Vec<f64>]) -> DMatrix<f64> {
        DMatrix::from_fn(a.len(), a[0].len(), |i, j| a[i][j])
    }

    fn close(a: &[Vec<f64>], b: &DMatrix<f64>) -> bool {
        a.iter().enumerate().all(|(i, r)| {
            r.iter()
                .enumerate()
                .all(|(j, x)| (x - b[(i, j)]).abs() <= 1e-9 * (1.0 + b[(i, j)].abs()))
        })
    }

    #[test]
    fn elimination_agrees_with_nalgebra_on_random_matrices() {
        let mut seed = 14;
        for n in 1..=7 {
            for _ in 0..5 {
                let a = random_matrix(&mut seed, n, n);
                let b = random_matrix(&mut seed, n, 3);
                let na = to_na(&a);
                let inv = solve_columns(a.clone(), identity_matrix(n), "inverse").unwrap();
                assert!(close(&inv, &na.clone().try_inverse().unwrap()), "{a:?}");
                let x = solve_columns(a.clone(), b.clone(), "solve").unwrap();
                let nx = na.clone().lu().solve(&to_na(&b)).unwrap();
                assert!(close(&x, &nx), "{a:?}");
                let det = determinant_of(a.clone());
                assert!((det - na.determinant()).abs() <= 1e-12 * (1.0 + det.abs()));
            }
        }
    }

    #[test]
    fn singular_matrices_are_an_error_and_have_determinant_zero() {
        // Rows dependent exactly, and up to rounding (the third row is the sum of the others).
        let exact = vec![vec![1.0, 2.0], vec![2.0, 4.0]];
        let rounded = vec![
            vec![0.1, 0.2, 0.3],
            vec![0.7, 0.5, 0.3],
            vec![0.8, 0.7, 0.6],
        ];
        for a in [exact.clone(), rounded] {
            let e = solve_columns(a.clone(), identity_matrix(a.len()), "inverse").unwrap_err();
            assert_eq!(e.message, "inverse: the matrix is singular");
        }
        assert_eq!(determinant_of(exact), 0.0);
    }

    #[test]
    fn a_permutation_has_the_sign_of_its_swaps() {
        let p = vec![
            vec![0.0, 1.0, 0.0],
            vec![1.0, 0.0, 0.0],
            vec![0.0, 0.0, 1.0],
        ];
        assert_eq!(determinant_of(p.clone()), -1.0);
        assert_eq!(
            solve_columns(p.clone(), identity_matrix(3), "inverse").unwrap(),
            p
        );
    }
}
