//! Whether the adaptive budgets' front dominates the fixed counts' on each
//! scene's rays axis (issue 19's test). A fixed point (the base, or the
//! fixed count below it) is dominated by a budget that is no dearer per
//! update, by the interleaved rounds' median speed-up over that very point,
//! and no worse in a frame's expected error, sqrt(bias^2 + noise^2)
//! (`ddgi::metrics::BiasNoise`): the front's own error is one frame's, a
//! single draw of the noise. Each pair also says whether its margins are
//! within noise: the speed-up's p10-p90 holding 1, or the errors' 95%
//! intervals (from the bias's) overlapping.

use super::interleaved::{RaysTiming, FIXED};
use super::rows::{Ci, Row};
use crate::measure::Ratio;
use serde::Serialize;

/// One budget against one fixed point of the same scene.
#[derive(Serialize, Clone, Debug)]
pub struct Pair {
    pub scene: String,
    pub fixed: String,
    pub budget: String,
    /// The budget's update speed-up over the fixed point (above 1: cheaper).
    pub speedup: Ratio,
    pub fixed_error: Ci,
    pub budget_error: Ci,
    pub dominates: bool,
    /// A margin (cost or error) is within its spread.
    pub within_noise: bool,
}

/// A frame's expected error from the bias and noise split; its interval
/// is the bias's, the noise taken as measured.
pub fn expected_error(row: &Row) -> Option<Ci> {
    let (bias, noise) = (row.bias?, row.noise?);
    let e = |b: f64| (b * b + noise * noise).sqrt();
    Some(Ci {
        value: e(bias.value),
        lo: e(bias.lo.max(0.0)),
        hi: e(bias.hi),
    })
}

/// Every budget against every fixed point of the rays axis, per scene.
pub fn pairs(rows: &[Row], axis: &[RaysTiming]) -> Vec<Pair> {
    let error = |scene: &str, config: &str| {
        rows.iter()
            .find(|r| r.scene == scene && r.config == config)
            .and_then(expected_error)
    };
    let mut out = Vec::new();
    for budget in axis.iter().filter(|t| t.config.starts_with("ray budget")) {
        let scene = budget.scene.as_str();
        for (fixed, speedup) in [
            ("base", budget.update_speedup),
            (FIXED, budget.update_speedup_over_fixed),
        ] {
            let (Some(speedup), Some(f), Some(b)) =
                (speedup, error(scene, fixed), error(scene, &budget.config))
            else {
                continue;
            };
            out.push(Pair {
                scene: scene.into(),
                fixed: fixed.into(),
                budget: budget.config.clone(),
                speedup,
                fixed_error: f,
                budget_error: b,
                dominates: speedup.median >= 1.0 && b.value <= f.value,
                within_noise: speedup.flagged || (b.lo <= f.hi && f.lo <= b.hi),
            });
        }
    }
    out
}

/// The markdown section: every pair, then per scene which fixed points no
/// budget dominates.
pub fn markdown(pairs: &[Pair]) -> String {
    if pairs.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "\n## The budgets' front against the fixed counts'\n\n\
         A budget dominates a fixed point when its interleaved update speed-up over it \
         (median, [p10-p90]) is at least 1 and a frame's expected error, \
         sqrt(bias^2 + noise^2), is no higher; `?` where a margin is within its spread.\n\n\
         | scene | fixed | budget | update speed-up | expected error, fixed | budget | dominates |\n\
         |---|---|---|---|---|---|---|\n",
    );
    let ci = |c: &Ci| format!("{:.4} ({:.4}..{:.4})", c.value, c.lo, c.hi);
    for p in pairs {
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {}{} |\n",
            p.scene,
            p.fixed,
            p.budget,
            p.speedup,
            ci(&p.fixed_error),
            ci(&p.budget_error),
            if p.dominates { "yes" } else { "no" },
            if p.within_noise { " ?" } else { "" }
        );
    }
    s += "\n";
    let mut scenes: Vec<&str> = pairs.iter().map(|p| p.scene.as_str()).collect();
    scenes.dedup();
    for scene in scenes {
        let mut open: Vec<&str> = Vec::new();
        for p in pairs.iter().filter(|p| p.scene == scene) {
            let dominated = pairs
                .iter()
                .any(|q| q.scene == scene && q.fixed == p.fixed && q.dominates);
            if !dominated && !open.contains(&p.fixed.as_str()) {
                open.push(&p.fixed);
            }
        }
        s += &match open.as_slice() {
            [] => format!("{scene}: every fixed point is dominated by a budget.\n"),
            open => format!("{scene}: not dominated: {}.\n", open.join(", ")),
        };
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::rows::test_row;

    fn row(config: &str, bias: f64, noise: f64) -> Row {
        Row {
            bias: Some(Ci {
                value: bias,
                lo: bias - 0.001,
                hi: bias + 0.001,
            }),
            noise: Some(noise),
            ..test_row(config)
        }
    }

    fn ratio(median: f64, lo: f64, hi: f64) -> Option<Ratio> {
        Some(Ratio {
            median,
            lo,
            hi,
            pairs: 9,
            flagged: lo <= 1.0 && 1.0 <= hi,
        })
    }

    fn timing(config: &str, over_base: Option<Ratio>, over_fixed: Option<Ratio>) -> RaysTiming {
        RaysTiming {
            scene: "s".into(),
            config: config.into(),
            trace_ms: None,
            update_ms: None,
            trace_speedup: None,
            update_speedup: over_base,
            update_speedup_over_fixed: over_fixed,
        }
    }

    #[test]
    fn a_fixed_point_is_dominated_only_by_a_budget_no_dearer_and_no_worse() {
        // Expected errors: base 0.05, fixed 32 sqrt(0.03^2 + 0.04^2) = 0.05,
        // the budget 0.04 (bias 0.03, noise 0.0265 -> 0.0400).
        let rows = [
            row("base", 0.05, 0.0),
            row(FIXED, 0.03, 0.04),
            row("ray budget 32 of 128", 0.03, 0.0265),
        ];
        let e = expected_error(&rows[1]).unwrap();
        assert!((e.value - 0.05).abs() < 1e-12, "{}", e.value);
        // 3x cheaper than the base, 5% dearer than the fixed 32 (and its
        // spread holds 1).
        let axis = [timing(
            "ray budget 32 of 128",
            ratio(3.0, 2.8, 3.2),
            ratio(0.95, 0.9, 1.02),
        )];
        let p = pairs(&rows, &axis);
        assert_eq!(p.len(), 2);
        assert!(p[0].fixed == "base" && p[0].dominates && !p[0].within_noise);
        assert!(p[1].fixed == FIXED && !p[1].dominates && p[1].within_noise);
        let md = markdown(&p);
        assert!(md.contains("s: not dominated: rays 32."), "{md}");
        // No dearer: dominated, and the summary says so.
        let axis = [timing(
            "ray budget 32 of 128",
            ratio(3.0, 2.8, 3.2),
            ratio(1.05, 1.01, 1.1),
        )];
        let p = pairs(&rows, &axis);
        assert!(p.iter().all(|p| p.dominates));
        assert!(markdown(&p).contains("s: every fixed point is dominated by a budget."));
        // A point with no split (no bias or noise) is left out, not guessed.
        let mut bare = rows.clone();
        bare[1].noise = None;
        assert_eq!(pairs(&bare, &axis).len(), 1);
    }
}
