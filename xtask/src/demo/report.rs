//! The demo's index.html: every picture with its caption, timing and error.

use ddgi::backend::BackendInfo;
use std::fmt::Write;
use std::path::Path;

pub struct Shot {
    pub file: String,
    pub caption: String,
    /// Against the path-traced truth, over the pixels that show the same
    /// surface as the truth's and do not emit.
    pub relative_rmse: Option<f64>,
    /// two_rooms: closed-room over lit-room mean radiance.
    pub leak_ratio: Option<f64>,
}

pub struct SceneReport {
    pub name: String,
    pub probes: [u32; 3],
    pub updates: u32,
    pub update_ms: Option<f64>,
    pub camera_ms: Option<f64>,
    /// None where the scene has no truth image (the moving one).
    pub truth_seconds: Option<f64>,
    pub shots: Vec<Shot>,
}

fn ms(v: Option<f64>) -> String {
    v.map_or("- (no GPU timestamps)".into(), |v| format!("{v:.2} ms"))
}

pub fn write_index(
    path: &Path,
    info: &BackendInfo,
    scenes: &[SceneReport],
    live: &super::live::LivePage,
    seconds: f64,
) -> anyhow::Result<()> {
    let mut h = String::new();
    let w = |h: &mut String, s: String| h.push_str(&s);
    w(
        &mut h,
        "<!doctype html>\n<meta charset=\"utf-8\">\n<title>ddgi demo</title>\n".into(),
    );
    w(
        &mut h,
        "<style>body{font-family:sans-serif;max-width:1400px;margin:2em auto;background:#111;color:#ddd}\
         figure{display:inline-block;margin:.5em;vertical-align:top}figcaption{font-size:90%;max-width:330px}\
         img{image-rendering:pixelated;border:1px solid #444}td,th{padding:.2em .8em;text-align:left}</style>\n"
            .into(),
    );
    w(
        &mut h,
        "<h1>ddgi: dynamic diffuse global illumination</h1>\n".into(),
    );
    w(
        &mut h,
        format!(
            "<p>Backend {} on {} ({}). Whole demo: {seconds:.0} s. Errors are relative RMSE of pixel \
             radiance against the path-traced truth (which has noise of its own), over the \
             pixels that show the same surface as the truth's and do not emit.</p>\n",
            info.backend, info.device, info.driver
        ),
    );
    for s in scenes {
        let [x, y, z] = s.probes;
        w(&mut h, format!("<h2>{}</h2>\n", s.name));
        w(
            &mut h,
            format!(
                "<p>{x}x{y}x{z} probes, {} updates. Update (trace + blends) {} per frame; camera kernel {}; \
                 truth image {}.</p>\n<table><tr><th>image</th><th>rel. RMSE vs truth</th>\
                 <th>leak ratio</th></tr>\n",
                s.updates,
                ms(s.update_ms),
                ms(s.camera_ms),
                s.truth_seconds
                    .map_or("- (none)".into(), |t| format!("{t:.1} s on the CPU"))
            ),
        );
        for shot in &s.shots {
            let err = shot.relative_rmse.map_or("-".into(), |e| format!("{e:.3}"));
            let leak = shot.leak_ratio.map_or("-".into(), |l| format!("{l:.4}"));
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{err}</td><td>{leak}</td></tr>",
                shot.caption
            );
        }
        w(&mut h, "</table>\n".into());
        for shot in &s.shots {
            let _ = writeln!(
                h,
                "<figure><img src=\"{0}\"><figcaption>{1}</figcaption></figure>",
                shot.file, shot.caption
            );
        }
    }
    w(
        &mut h,
        "<h2>live</h2>\n<p><a href=\"live/\">live/</a>: the Cornell box converging in your browser's \
         WebGPU, with an orbit camera and controls (run <code>cargo xtask serve</code> and open \
         http://127.0.0.1:8000/live/).</p>\n"
            .into(),
    );
    match (&live.screenshot, &live.note) {
        (Some(file), _) => {
            let _ = writeln!(
                h,
                "<figure><img src=\"{file}\"><figcaption>The live page in headless Chromium \
                 (SwiftShader) after {} s.</figcaption></figure>",
                super::live::SCREENSHOT_AFTER_S
            );
        }
        (None, Some(note)) => {
            let escaped = note.replace('&', "&amp;").replace('<', "&lt;");
            let _ = writeln!(h, "<p>{escaped}</p>");
        }
        (None, None) => {}
    }
    std::fs::write(path, h).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}
