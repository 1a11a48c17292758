//! The sine and cosine both languages' files carry, so that a joint's pair
//! costs a few dozen operations inline instead of a library call each (a
//! `sincos` call is about as long as a 6-axis arm's mass matrix): the
//! library's own series ([`scara_core::SIN_COS_SERIES`]), so that f64 code
//! computes the library's bits (but where x·2/π is a half-integer, which
//! the library rounds to even and these away from zero: an ulp at most).
//! The angle x less the nearest
//! multiple k of π/2 (π/2 in three parts, the first two short enough that
//! k times them is exact while |k| < 2¹⁹ in f64, 2¹³ in f32), then the
//! Taylor series of the remainder |r| ≤ π/4 to the term whose successor is
//! below half an ulp (r¹⁷ and r¹⁶ in f64, r⁹ and r¹⁰ in f32), summed by
//! Estrin's scheme (pairs, then pairs of pairs) so that the terms are
//! computed side by side rather than one after another, and the quadrant
//! k mod 4 applied by arithmetic, not a branch: random angles would
//! mispredict it three times in four. k is rounded by a conversion to an
//! integer, not by adding and subtracting 1.5·2⁵² as the library does,
//! which a C compiler told `-ffast-math` would fold away.

use scara_core::SIN_COS_SERIES;

use crate::emit::Syntax;
use crate::options::Scalar;

/// The reduction's constants for `scalar`.
pub(crate) struct Reduction {
    /// |x| below which the result is within about an ulp.
    pub range: f64,
    /// π/2 as head + middle + tail.
    pub parts: [f64; 3],
    /// The series' coefficients of sin (after r³) and cos (after r⁴): the
    /// library's, as many as the scalar's precision needs.
    odd: Vec<f64>,
    even: Vec<f64>,
}

impl Reduction {
    pub(crate) fn of(scalar: Scalar) -> Reduction {
        let series = SIN_COS_SERIES;
        let (range, parts, odd, even) = match scalar {
            Scalar::F64 => (series.limit, series.half_pi, 8, 7),
            Scalar::F32 => (1e4, [1.570_312_5_f32, 4.837_513e-4, 7.549_79e-8].map(f64::from), 4, 4),
        };
        Reduction { range, parts, odd: series.sin[..odd].to_vec(), even: series.cos[..even].to_vec() }
    }
}

/// c₀ + c₁u + c₂u² + … in u = r2 by Estrin's scheme: the lower half plus
/// u^half times the upper half, `half` the largest power of two below the
/// count, u^half named r2, r4, r8.
fn estrin(coefficients: &[String], half: usize) -> String {
    if coefficients.len() <= 1 {
        return coefficients.first().cloned().unwrap_or_default();
    }
    let (low, high) = coefficients.split_at(half);
    let (low, high) = (estrin(low, half / 2), estrin(high, half / 2));
    let power = format!("r{}", 2 * half);
    if high.contains(' ') {
        format!("{low} + {power} * ({high})")
    } else {
        format!("{low} + {power} * {high}")
    }
}

/// The largest power of two below `n` (n ≥ 2), or 1.
fn half_of(n: usize) -> usize {
    let mut half = 1;
    while 2 * half < n {
        half *= 2;
    }
    half
}

/// The statements from `y` (the angle, already within the range) and `k`
/// (the nearest multiple of π/2, as a real) to `s` and `c`, sin and cos of
/// the remainder r, in one language's terms.
pub(crate) fn remainder_sin_cos(scalar: Scalar, syntax: &dyn Syntax) -> Vec<String> {
    let reduction = Reduction::of(scalar);
    let literals = |values: Vec<f64>| -> Vec<String> {
        values
            .into_iter()
            .map(|v| if v < 0.0 { format!("({})", syntax.literal(v)) } else { syntax.literal(v) })
            .collect()
    };
    let [head, middle, tail] = reduction.parts.map(|p| syntax.literal(p));
    let (odd, even) = (literals(reduction.odd), literals(reduction.even));
    let longest = odd.len().max(even.len());
    let mut lines = vec![
        syntax.value("r", &format!("((y - k * {head}) - k * {middle}) - k * {tail}")),
        syntax.value("r2", "r * r"),
    ];
    let mut power = 2;
    while power < longest {
        lines.push(syntax.value(&format!("r{}", 2 * power), &format!("r{power} * r{power}")));
        power *= 2;
    }
    let (half, one) = (syntax.literal(0.5), syntax.literal(1.0));
    lines.extend([
        syntax.value("odd", &estrin(&odd, half_of(odd.len()))),
        syntax.value("even", &estrin(&even, half_of(even.len()))),
        syntax.value("s", "r + r * r2 * odd"),
        syntax.value("c", &format!("{one} - ({half} * r2 - r2 * r2 * even)")),
    ]);
    lines
}

#[cfg(test)]
mod tests {
    use super::{estrin, half_of};

    #[test]
    fn estrin_sums_every_term_once_in_pairs() {
        let names: Vec<String> = (0..8).map(|k| format!("a{k}")).collect();
        assert_eq!(
            estrin(&names, half_of(8)),
            "a0 + r2 * a1 + r4 * (a2 + r2 * a3) + r8 * (a4 + r2 * a5 + r4 * (a6 + r2 * a7))"
        );
        assert_eq!(estrin(&names[..3], half_of(3)), "a0 + r2 * a1 + r4 * a2");
        assert_eq!(estrin(&names[..1], half_of(1)), "a0");
    }
}
