//! The demo's live page: the Cornell box converging in a browser's WebGPU
//! (ddgi_conformance::webgpu::live writes it under live/; `cargo xtask
//! serve` serves it), and where Chromium is installed a screenshot of it
//! after it ran a while (live.png).

use ddgi_conformance::webgpu::{find_tools, live};
use std::path::Path;

/// Seconds the page runs before its screenshot: on SwiftShader (about 1 s
/// an update, as long a picture at 512 x 384) some 25 updates, 2.5 time
/// constants at hysteresis 0.9.
pub const SCREENSHOT_AFTER_S: u32 = 60;

/// What the index says about the page.
pub struct LivePage {
    pub screenshot: Option<String>,
    /// Why there is no screenshot, where there is none.
    pub note: Option<String>,
}

pub fn write(out: &Path, width: u32) -> anyhow::Result<LivePage> {
    let setup = live::cornell(width, 256, 1).map_err(anyhow::Error::msg)?;
    live::write_page(&out.join("live"), &setup).map_err(anyhow::Error::msg)?;
    println!(
        "live page: {} (`cargo xtask serve`, then http://127.0.0.1:8000/live/)",
        out.join("live/index.html").display()
    );
    let tools = match find_tools() {
        Ok(tools) => tools,
        Err(why) => {
            let note = format!("no screenshot of the live page: {why}");
            println!("{note}");
            return Ok(LivePage {
                screenshot: None,
                note: Some(note),
            });
        }
    };
    let file = out.join("live.png");
    match live::screenshot(
        out,
        "live/index.html?probes",
        &file,
        SCREENSHOT_AFTER_S,
        &tools,
    ) {
        Ok(()) => Ok(LivePage {
            screenshot: Some("live.png".into()),
            note: None,
        }),
        // The page is written; a browser that fails only costs the picture.
        Err(e) => {
            let note = format!("no screenshot of the live page: {e}");
            println!("{note}");
            Ok(LivePage {
                screenshot: None,
                note: Some(note),
            })
        }
    }
}
