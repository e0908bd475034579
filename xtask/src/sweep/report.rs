//! The sweep's written results beyond the JSON: the markdown table and the
//! base setting's per-point values.

use super::case::Case;
use super::rows::Report;
use anyhow::Context as _;

/// The base setting's values at every point, for a closer look.
pub fn dump_points(case: &Case, probes: &[[f32; 3]]) -> anyhow::Result<()> {
    let points: Vec<_> = case
        .points
        .iter()
        .enumerate()
        .map(|(i, (p, n))| {
            serde_json::json!({
                "p": p, "n": n, "probes": probes[i], "direct": case.direct(super::base_settings().emitters)[i],
                "truth": case.truth[i].mean, "truth_direct": case.truth[i].direct,
                "se": case.truth[i].std_error,
            })
        })
        .collect();
    let dir = crate::util::root().join("target/ddgi");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let json = serde_json::to_string(&points)?;
    std::fs::write(
        dir.join(format!("sweep-{}-base-points.json", case.name)),
        json,
    )
    .map_err(anyhow::Error::from)
}

pub fn markdown(report: &Report) -> String {
    let mut backends: Vec<String> = Vec::new();
    for r in &report.rows {
        for t in &r.timings {
            if !backends.contains(&t.backend) {
                backends.push(t.backend.clone());
            }
        }
    }
    let mut s = format!(
        "# Sweep: speed against error\n\nError vs a {}-path ground truth, measured on {}. \
         Device ms per update from GPU timestamps (- where the backend has none; host ms \
         in sweep.json). * marks the Pareto front.\n\n",
        report.truth_paths, report.error_backend
    );
    if let Some(t) = report.truth_leak_ratio {
        s += &format!(
            "Ground-truth leak ratio on two_rooms: {:.5} (95%: {:.5}..{:.5}).\n\n",
            t.value, t.lo, t.hi
        );
    }
    for (scene, n) in &report.convergence {
        s += &format!(
            "{scene}: base setting within 5% of steady state from a dark volume after {} updates.\n\n",
            n.map_or("more than the run's".into(), |n| n.to_string())
        );
    }
    s += "| scene | config | probes | rays | rel. RMSE (95%) | bias (95%) | noise | indirect only | leak | flicker |";
    for b in &backends {
        s += &format!(" {b} ms |");
    }
    s += "\n|---|---|---|---|---|---|---|---|---|---|";
    s += &"---|".repeat(backends.len());
    s += "\n";
    for r in &report.rows {
        let rmse = r.relative_rmse.map_or("-".into(), |e| {
            format!("{:.4} ({:.4}..{:.4})", e.value, e.lo, e.hi)
        });
        let bias = r.bias.map_or("-".into(), |e| {
            format!("{:.4} ({:.4}..{:.4})", e.value, e.lo, e.hi)
        });
        s += &format!(
            "| {} | {}{} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.scene,
            r.config,
            if r.pareto { " *" } else { "" },
            r.probes,
            r.rays_per_probe,
            rmse,
            bias,
            r.noise.map_or("-".into(), |n| format!("{n:.4}")),
            r.relative_rmse_indirect
                .map_or("-".into(), |e| format!("{:.4}", e.value)),
            r.leak_ratio.map_or("-".into(), |l| format!("{l:.4}")),
            r.flicker.map_or("-".into(), |f| format!("{f:.4}")),
        );
        for b in &backends {
            let t = r.timings.iter().find(|t| &t.backend == b);
            s += &format!(
                " {} |",
                t.and_then(|t| t.device_ms)
                    .map_or("-".into(), |v| format!("{v:.2}"))
            );
        }
        s += "\n";
    }
    s += &super::interleaved::markdown(&report.error_backend, &report.rays_axis);
    s += &super::dominance::markdown(&report.dominance);
    s
}
