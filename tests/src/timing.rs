//! Backend-level checks that are not about one kernel's numbers.

use ddgi::backend::{groups_1d, Backend, BufferKind, Pass};

/// Timestamps, where a backend claims them, measure each pass: positive and
/// finite for every pass of a multi-pass run. Where it does not claim them
/// every entry is None.
pub fn check_timestamps<B: Backend>(backend: &B) -> Result<String, String> {
    let e = |e: ddgi::BackendError| e.to_string();
    let compiled =
        ddgi::compile(crate::kernels::octahedral::decode, &[]).map_err(|e| e.to_string())?;
    let kernel = backend.create_kernel(&compiled).map_err(e)?;
    let threads = 1 << 16;
    let bytes = 16 * threads as u64;
    let input = backend
        .create_buffer("uv", bytes, BufferKind::Storage)
        .map_err(e)?;
    let output = backend
        .create_buffer("dir", bytes, BufferKind::Storage)
        .map_err(e)?;
    let pass = || Pass {
        kernel: &kernel,
        bindings: vec![(0, &input), (1, &output)],
        workgroups: groups_1d(threads, &compiled),
        indirect: None,
    };
    let times = backend.run(&[pass(), pass(), pass()]).map_err(e)?;
    if times.len() != 3 {
        return Err(format!("{} timings for 3 passes", times.len()));
    }
    if !backend.info().timestamps {
        return match times.iter().all(Option::is_none) {
            true => Ok("no timestamps on this backend (declared)".into()),
            false => Err("timings returned by a backend that declares none".into()),
        };
    }
    let ns: Vec<f64> = times.iter().map(|t| t.unwrap_or(f64::NAN)).collect();
    if ns.iter().all(|t| t.is_finite() && *t > 0.0) {
        Ok(format!("pass times {ns:.0?} ns"))
    } else {
        Err(format!("bad timestamps: {times:?}"))
    }
}
