//! Floating-point helpers of the hot loops.
//!
//! `f64::max` and `f64::min` return the other operand when one is NaN, which costs a NaN
//! test and a blend on every call (five instructions on x86-64 instead of one). The pair loop
//! evaluates them several times per pair on values that are finite whenever the state is
//! (the update rejects a non-finite state before the next step), so it uses the plain
//! comparisons below: the same result for numbers, one `maxsd`/`minsd`.

/// `a` if `a > b`, else `b` (so `b` when either is NaN): max(a, b) for numbers.
#[inline(always)]
pub(crate) fn fmax(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// `a` if `a < b`, else `b` (so `b` when either is NaN): min(a, b) for numbers.
#[inline(always)]
pub(crate) fn fmin(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agree_with_std_on_numbers_and_fall_back_to_the_second_operand() {
        let xs = [-2.5, -0.0, 0.0, 1e-300, 3.0, f64::INFINITY, f64::NEG_INFINITY];
        for &a in &xs {
            for &b in &xs {
                // ±0 compare equal: either is a valid max/min.
                if a == b {
                    assert_eq!(fmax(a, b), a.max(b));
                    continue;
                }
                assert_eq!(fmax(a, b).to_bits(), a.max(b).to_bits(), "max({a}, {b})");
                assert_eq!(fmin(a, b).to_bits(), a.min(b).to_bits(), "min({a}, {b})");
            }
        }
        assert_eq!(fmax(f64::NAN, 0.0), 0.0);
        assert!(fmax(0.0, f64::NAN).is_nan());
        assert_eq!(fmin(f64::NAN, 1.0), 1.0);
    }
}
