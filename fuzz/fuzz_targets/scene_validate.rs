//! libFuzzer driver of `ddgi_fuzz_targets::scene_validate` (the body, and
//! what must hold, is documented there; the stable driver runs the same
//! function).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = ddgi_fuzz_targets::scene_validate(data);
});
