//! sin and cos of joint angles, one state or several in SIMD lanes, with the
//! same bits in every lane, on the host and on a microcontroller.
//!
//! libm's `sincos` is exact to within an ulp but scalar, with branches per
//! argument: a batch of states would take it lane by lane. Here the angle is
//! reduced by Cody and Waite's method, q = k·π/2 + r with |r| ≤ π/4, and sin r
//! and cos r are their Taylor series, which at |r| ≤ π/4 are within 0.03 ulp
//! of the function after the terms kept; the quadrant k mod 4 then swaps and
//! negates them. Only additions, multiplications and selections are used, so
//! every lane computes what a lone f64 does. Angles beyond ±2¹⁹·π/2 (about
//! 8·10⁵ rad), infinities and NaN go to libm.

use nalgebra::SimdBool;

use crate::workspace::Lanes;

/// The numbers of scara's sine and cosine, for code that must compute them
/// as the library does (the files `scara-codegen` writes): π/2 in three
/// parts, the largest |q| reduced, and the series' coefficients in z = r²,
/// summed by Estrin's scheme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SinCosSeries {
    /// π/2 = P1 + P2 + P3, P1 and P2 of 33 significant bits, so that k·P1
    /// and k·P2 are exact for |k| ≤ 2¹⁹.
    pub half_pi: [f64; 3],
    /// The largest |q| reduced; beyond it (and for infinities and NaN), libm.
    pub limit: f64,
    /// sin r = r + r z (c₀ + c₁z + …): 1/n! for the odd n from 3 to 17, signs alternating.
    pub sin: [f64; 8],
    /// cos r = 1 − (z/2 − z² (c₀ + c₁z + …)): 1/n! for the even n from 4 to
    /// 16, signs alternating, the last coefficient zero.
    pub cos: [f64; 8],
}

/// The one set of numbers the library's and the generated sine and cosine use.
pub const SIN_COS_SERIES: SinCosSeries = SinCosSeries {
    half_pi: [1.5707963267341256, 6.077100506303966e-11, 2.0222662487959506e-21],
    limit: 524288.0 * core::f64::consts::FRAC_PI_2,
    sin: [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362880.0,
        -1.0 / 39916800.0,
        1.0 / 6227020800.0,
        -1.0 / 1307674368000.0,
        1.0 / 355687428096000.0,
    ],
    cos: [
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40320.0,
        -1.0 / 3628800.0,
        1.0 / 479001600.0,
        -1.0 / 87178291200.0,
        1.0 / 20922789888000.0,
        0.0,
    ],
};

const P1: f64 = SIN_COS_SERIES.half_pi[0];
const P2: f64 = SIN_COS_SERIES.half_pi[1];
const P3: f64 = SIN_COS_SERIES.half_pi[2];
const LIMIT: f64 = SIN_COS_SERIES.limit;
/// Adding and subtracting 1.5·2⁵² rounds a float of magnitude below 2⁵¹ to
/// the nearest integer.
const ROUND: f64 = 6755399441055744.0;
/// c₀ + c₁z + … + c₇z⁷ by Estrin's scheme, (c₀ + c₁z) + z²(c₂ + c₃z) +
/// z⁴((c₄ + c₅z) + z²(c₆ + c₇z)): its chain of dependent operations is
/// half as long as Horner's rule's, and the sin and cos of the joint angles
/// are on the critical path of every algorithm.
#[inline(always)]
fn polynomial<T: Lanes>(z: T, c: &[f64; 8]) -> T {
    let z2 = z * z;
    let z4 = z2 * z2;
    let (low, high) =
        (linear(c[0], c[1], z) + z2 * linear(c[2], c[3], z), linear(c[4], c[5], z) + z2 * linear(c[6], c[7], z));
    low + z4 * high
}

/// a + b z.
#[inline(always)]
fn linear<T: Lanes>(a: f64, b: f64, z: T) -> T {
    T::splat(a) + T::splat(b) * z
}

/// The nearest integer to x (|x| < 2⁵¹), ties to even.
#[inline(always)]
fn round<T: Lanes>(x: T) -> T {
    (x + T::splat(ROUND)) - T::splat(ROUND)
}

/// (sin q, cos q) in every lane.
#[inline(always)]
pub(crate) fn sin_cos<T: Lanes>(q: T) -> (T, T) {
    let k = round(q * T::splat(core::f64::consts::FRAC_2_PI));
    let r = ((q - k * T::splat(P1)) - k * T::splat(P2)) - k * T::splat(P3);
    let z = r * r;
    let s = r + r * z * polynomial(z, &SIN_COS_SERIES.sin);
    let c = T::one() - (T::splat(0.5) * z - z * z * polynomial(z, &SIN_COS_SERIES.cos));
    // m = k mod 4, in {−2, −1, 0, 1, 2} (±2 alike): q is m quarter turns past r.
    let m = k - T::splat(4.0) * round(k * T::splat(0.25));
    let odd = m.simd_abs().simd_eq(T::one());
    let (sin, cos) = (s.select(!odd, c), c.select(!odd, s));
    let sin_positive = m.simd_ge(T::zero()) & m.simd_le(T::one());
    let cos_positive = m.simd_ge(-T::one()) & m.simd_le(T::zero());
    let (mut sin, mut cos) = (sin.select(sin_positive, -sin), cos.select(cos_positive, -cos));
    let far = (!q.simd_abs().simd_le(T::splat(LIMIT))).bitmask();
    if far != 0 {
        for lane in (0..T::LANES).filter(|&lane| far >> lane & 1 == 1) {
            let (s, c) = libm::sincos(q.extract(lane));
            sin.replace(lane, s);
            cos.replace(lane, c);
        }
    }
    (sin, cos)
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;
    use simba::simd::WideF64x4;

    /// The distance from a to b in units in the last place of b.
    fn ulps(a: f64, b: f64) -> f64 {
        let ulp = f64::from_bits(b.abs().to_bits() + 1) - b.abs();
        (a - b).abs() / ulp.max(f64::MIN_POSITIVE)
    }

    fn angles() -> impl Iterator<Item = f64> {
        // A grid with every quadrant boundary and its neighbours, and large angles.
        let grid = (-40_000..=40_000).map(|k| k as f64 * 1e-3);
        let quarters = (-64..=64).flat_map(|k| {
            let x = k as f64 * core::f64::consts::FRAC_PI_4;
            [x, f64::from_bits(x.to_bits() + 1), f64::from_bits(x.to_bits().saturating_sub(1)), x + 1e-9, x - 1e-9]
        });
        let large = (0..2000).map(|k| (k as f64 * 977.123).powf(1.5) * if k % 2 == 0 { 1.0 } else { -1.0 });
        grid.chain(quarters).chain(large).chain([0.0, -0.0, 1e-300, -1e-20, LIMIT, -LIMIT, 1e6, -3e9, 1e300])
    }

    #[test]
    fn within_an_ulp_or_two_of_libm() {
        let mut worst = 0.0f64;
        for q in angles() {
            let (s, c) = sin_cos(q);
            let (ls, lc) = libm::sincos(q);
            // Both are within about an ulp of the truth, near the zeros too.
            for (a, b) in [(s, ls), (c, lc)] {
                let e = ulps(a, b);
                worst = worst.max(e);
                assert!(e <= 2.0, "q = {q:e}: {a:e} against libm's {b:e}, {e} ulps apart");
            }
        }
        assert!(worst > 0.0, "the comparison saw no difference at all, so it tested nothing new");
    }

    /// sin_cos of the lanes of `T` equals, lane by lane, that of a lone f64.
    fn lanes_are_lone_f64s<T: Lanes>(from: impl Fn([f64; 4]) -> T) {
        let q: alloc::vec::Vec<f64> = angles().chain([f64::INFINITY, f64::NAN, -f64::INFINITY]).collect();
        for four in q.chunks_exact(4) {
            let (s, c) = sin_cos(from([four[0], four[1], four[2], four[3]]));
            for (lane, &q) in four.iter().enumerate() {
                let (ls, lc) = sin_cos(q);
                assert_eq!(s.extract(lane).to_bits(), ls.to_bits(), "sin of {q:e} in lane {lane}");
                assert_eq!(c.extract(lane).to_bits(), lc.to_bits(), "cos of {q:e} in lane {lane}");
            }
        }
    }

    #[test]
    fn every_lane_is_a_lone_f64() {
        lanes_are_lone_f64s(simba::simd::AutoSimd::<[f64; 4]>);
        lanes_are_lone_f64s(WideF64x4::from_arr);
    }

    #[test]
    fn exact_where_the_functions_are() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(core::f64::consts::FRAC_PI_2);
        assert_eq!(s, 1.0);
        assert!(c.abs() < 1e-16);
        let (s, c) = sin_cos(-core::f64::consts::PI);
        assert!(s.abs() < 1e-15);
        assert_eq!(c, -1.0);
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }
}
