//! Matrix layouts: the core writes column-major (nalgebra), NumPy reads
//! row-major (C order).

/// Copies a column-major `rows × cols` matrix into row-major `out`.
pub fn to_row_major(column_major: &[f64], rows: usize, cols: usize, out: &mut [f64]) {
    for r in 0..rows {
        for c in 0..cols {
            out[r * cols + c] = column_major[c * rows + r];
        }
    }
}

/// Turns a square column-major matrix in place into row-major.
pub fn transpose_square(m: &mut [f64], n: usize) {
    for i in 0..n {
        for j in i + 1..n {
            m.swap(i * n + j, j * n + i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn column_major_to_row_major() {
        // The 2 × 3 matrix [[1, 2, 3], [4, 5, 6]], column after column.
        let mut out = [0.0; 6];
        to_row_major(&[1.0, 4.0, 2.0, 5.0, 3.0, 6.0], 2, 3, &mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let mut square = [1.0, 4.0, 7.0, 2.0, 5.0, 8.0, 3.0, 6.0, 9.0];
        transpose_square(&mut square, 3);
        assert_eq!(square, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    }
}
