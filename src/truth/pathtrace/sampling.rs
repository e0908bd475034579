//! The path tracer's random numbers: a seedable generator, cosine-weighted
//! directions, and the jittered grid that stratifies each point's first
//! vertex over its paths, with the standard error that grid allows.

use std::f64::consts::PI;

/// SplitMix64: small, seedable, and good enough for Monte Carlo.
pub(super) struct Rng(u64);

impl Rng {
    pub(super) fn new(seed: u64, stream: u64) -> Self {
        let mut r = Rng(seed ^ stream.wrapping_mul(0x9e37_79b9_7f4a_7c15));
        r.next_u64();
        r
    }
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub(super) fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform in [0, 1)^2.
    pub(super) fn pair(&mut self) -> [f64; 2] {
        [self.next_f64(), self.next_f64()]
    }
}

/// A direction about unit `n` with density cos(theta) / pi for `u`
/// uniform in [0, 1)^2: Shirley and Chiu's concentric map to the disk
/// (it keeps a grid cell compact, so stratifying `u` stratifies the
/// hemisphere), lifted to the hemisphere.
pub(super) fn cosine_direction(n: [f64; 3], u: [f64; 2]) -> [f64; 3] {
    let (a, b) = (2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0);
    let (x, y) = if a == 0.0 && b == 0.0 {
        (0.0, 0.0)
    } else if a.abs() > b.abs() {
        let (sin, cos) = sin_cos_quarter(PI / 4.0 * (b / a));
        (a * cos, a * sin)
    } else {
        // phi = pi/2 - x: cos phi = sin x, sin phi = cos x.
        let (sin, cos) = sin_cos_quarter(PI / 4.0 * (a / b));
        (b * sin, b * cos)
    };
    lift_to_hemisphere(n, x, y)
}

/// sin x and cos x for |x| <= pi/4, by their Taylor series to x^15 and
/// x^16 in Horner form: the first terms left out are below 5e-17 there,
/// so this is f64's precision without libm's range reduction (libm's
/// sincos was 5% of the truth's time).
fn sin_cos_quarter(x: f64) -> (f64, f64) {
    let x2 = x * x;
    // sin x = x (1 - x^2 / (2 3) (1 - x^2 / (4 5) (...))), innermost first.
    let mut sin = 1.0;
    for k in (1..=7u32).rev() {
        sin = 1.0 - x2 * (1.0 / f64::from(2 * k * (2 * k + 1))) * sin;
    }
    // cos x = 1 - x^2 / (1 2) (1 - x^2 / (3 4) (...)).
    let mut cos = 1.0;
    for k in (1..=8u32).rev() {
        cos = 1.0 - x2 * (1.0 / f64::from((2 * k - 1) * 2 * k)) * cos;
    }
    (x * sin, cos)
}

/// A direction with the same density from `rng`, for the bounces that
/// are not stratified: a point uniform in the disk by rejection from the
/// square (4 / pi pairs on average), which needs no trigonometry
/// (`cosine_direction`'s sine and cosine were a tenth of a path's time).
pub(super) fn cosine_direction_from(n: [f64; 3], rng: &mut Rng) -> [f64; 3] {
    loop {
        let (x, y) = (2.0 * rng.next_f64() - 1.0, 2.0 * rng.next_f64() - 1.0);
        if x * x + y * y < 1.0 {
            return lift_to_hemisphere(n, x, y);
        }
    }
}

/// (x, y) in the unit disk lifted to the hemisphere about unit `n`
/// (Malley's method), on an orthonormal basis with no singularity (Duff
/// et al. 2017).
fn lift_to_hemisphere(n: [f64; 3], x: f64, y: f64) -> [f64; 3] {
    let z = (1.0 - x * x - y * y).max(0.0).sqrt();
    let sign = 1.0f64.copysign(n[2]);
    let a = -1.0 / (sign + n[2]);
    let b = n[0] * n[1] * a;
    let t = [1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]];
    let s = [b, sign + n[1] * n[1] * a, -n[1]];
    std::array::from_fn(|k| x * t[k] + y * s[k] + z * n[k])
}

/// The unit square cut into one cell per path, `cols` x `rows` with
/// `rows` the largest divisor of the path count up to its square root
/// (64 x 64 for 4096). Path i takes a point uniform in cell i: each
/// path's sample is unbiased for its cell, so their mean is unbiased for
/// the square, and the cells cover it evenly.
pub(super) struct Strata {
    cols: u32,
    rows: u32,
}

impl Strata {
    pub(super) fn new(paths: u32) -> Self {
        let paths = paths.max(1);
        let rows = (1..=paths)
            .take_while(|r| u64::from(*r) * u64::from(*r) <= u64::from(paths))
            .filter(|r| paths.is_multiple_of(*r))
            .last()
            .unwrap_or(1);
        Self {
            cols: paths / rows,
            rows,
        }
    }

    /// A point uniform in cell `i` (row by row).
    pub(super) fn sample(&self, i: u32, rng: &mut Rng) -> [f64; 2] {
        let (col, row) = (i % self.cols, (i / self.cols) % self.rows);
        let [j, k] = rng.pair();
        [
            (f64::from(col) + j) / f64::from(self.cols),
            (f64::from(row) + k) / f64::from(self.rows),
        ]
    }
}

/// The mean of stratified scores and its standard error by collapsed
/// strata: paths 2k and 2k+1 (neighbouring cells) form a group, the last
/// group takes three when the count is odd. A group of g scores with
/// sample variance s^2 estimates the sum of its cells' variances by
/// g s^2, more by the spread of the cells' own means, so the error is
/// never understated; the iid formula would overstate it by ignoring the
/// strata altogether.
#[derive(Default)]
pub(super) struct StratifiedMean {
    count: u32,
    mean: [f64; 3],
    /// Sum over closed groups of g s^2 (per channel).
    spread: [f64; 3],
    /// The open group: its count, mean and squared deviation (Welford).
    group: (u32, [f64; 3], [f64; 3]),
}

impl StratifiedMean {
    /// Add the next path's score, of `total` paths in all.
    pub(super) fn push(&mut self, e: [f64; 3], total: u32) {
        self.count += 1;
        let (g, gm, gm2) = &mut self.group;
        *g += 1;
        for c in 0..3 {
            // Welford's running means: stable, and exactly zero spread
            // when every path scores the same.
            self.mean[c] += (e[c] - self.mean[c]) / f64::from(self.count);
            let delta = e[c] - gm[c];
            gm[c] += delta / f64::from(*g);
            gm2[c] += delta * (e[c] - gm[c]);
        }
        // Close pairs, except the one that a final odd path will join.
        let closes = *g == 3 || (*g == 2 && !(total % 2 == 1 && self.count == total - 1));
        if closes {
            let k = f64::from(*g);
            for (s, m2) in self.spread.iter_mut().zip(gm2.iter()) {
                *s += k * m2 / (k - 1.0);
            }
            self.group = (0, [0.0; 3], [0.0; 3]);
        }
    }

    /// The mean and its standard error, per channel.
    pub(super) fn finish(&self) -> ([f64; 3], [f64; 3]) {
        let n = f64::from(self.count);
        (self.mean, self.spread.map(|s| s.sqrt() / n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strata_cover_the_square_once_per_path() {
        for (paths, cols, rows) in [(4096, 64, 64), (2, 2, 1), (12, 4, 3), (7, 7, 1)] {
            let s = Strata::new(paths);
            assert_eq!((s.cols, s.rows), (cols, rows), "{paths} paths");
            let mut rng = Rng::new(1, 2);
            let mut seen = vec![false; paths as usize];
            for i in 0..paths {
                let [u, v] = s.sample(i, &mut rng);
                assert!((0.0..1.0).contains(&u) && (0.0..1.0).contains(&v));
                let cell = (v * f64::from(rows)) as u32 * cols + (u * f64::from(cols)) as u32;
                assert_eq!(cell, i, "path {i} of {paths} in cell {cell}");
                seen[cell as usize] = true;
            }
            assert!(seen.iter().all(|s| *s));
        }
    }

    #[test]
    fn the_quarter_turn_sine_and_cosine_match_libm() {
        // Within 2 ulp of libm over |x| <= pi/4 (each Horner step rounds
        // once, on terms that shrink fast).
        for i in 0..=10_000 {
            let x = (f64::from(i) / 5000.0 - 1.0) * PI / 4.0;
            let (sin, cos) = sin_cos_quarter(x);
            assert!(
                (sin - x.sin()).abs() <= 2.0 * f64::EPSILON * x.sin().abs(),
                "sin {x}"
            );
            assert!((cos - x.cos()).abs() <= 2.0 * f64::EPSILON, "cos {x}");
        }
    }

    #[test]
    fn cosine_directions_have_the_cosine_density() {
        // The mean of cos over density cos / pi is 2/3, of cos^2 1/2; on a
        // fine grid of u, within the grid's discretisation (uniform
        // density would give 1/2 and 1/3).
        let n = [0.6, 0.0, 0.8];
        let k = 256;
        let (mut c1, mut c2) = (0.0, 0.0);
        for i in 0..k {
            for j in 0..k {
                let u = [(i as f64 + 0.5) / k as f64, (j as f64 + 0.5) / k as f64];
                let d = cosine_direction(n, u);
                let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                assert!((len - 1.0).abs() < 1e-12, "unit: {len}");
                let cos = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
                assert!(cos >= 0.0);
                c1 += cos / (k * k) as f64;
                c2 += cos * cos / (k * k) as f64;
            }
        }
        assert!((c1 - 2.0 / 3.0).abs() < 1e-3, "{c1}");
        assert!((c2 - 0.5).abs() < 1e-3, "{c2}");
    }

    #[test]
    fn collapsed_strata_error_for_pairs_and_a_final_triple() {
        // Scores 1, 3 | 2, 2, 5: spreads 2 (1 - 3)^2 / 2 = 4 and
        // 3 x 6 / 2 = 9 (mean 3, squared deviations 1 + 1 + 4).
        let mut m = StratifiedMean::default();
        for x in [1.0, 3.0, 2.0, 2.0, 5.0] {
            m.push([x, 1.0, 0.0], 5);
        }
        let (mean, se) = m.finish();
        assert!((mean[0] - 2.6).abs() < 1e-15);
        assert!((se[0] - 13f64.sqrt() / 5.0).abs() < 1e-15);
        assert_eq!((mean[1], se[1], se[2]), (1.0, 0.0, 0.0));
    }
}
