//! The Khronos validation layer: its name, the GPU-assisted switch, the
//! messenger callback that collects what it says, and the check that turns
//! any message into [`BackendError::Validation`].

use crate::conversions::poisoned;
use ash::vk;
use ddgi::backend::BackendError;
use std::ffi::{c_void, CStr};
use std::sync::Mutex;

pub(crate) const VALIDATION_LAYER: &CStr = c"VK_LAYER_KHRONOS_validation";

/// Set to 1 (with validation on) to add the layer's GPU-assisted checks
/// (VK_EXT_validation_features, GPU_ASSISTED): shaders are instrumented to
/// report out-of-bounds buffer accesses, which the CPU-side layer cannot
/// see. The layer checks buffer bounds only where the device has
/// VK_EXT_descriptor_indexing, which lavapipe 22.3 lacks: there it is on
/// but finds nothing (backends/ash/tests/gpu_assisted.rs shows which).
pub const GPU_ASSISTED_ENV: &str = "DDGI_GPU_ASSISTED";

pub(crate) fn gpu_assisted() -> bool {
    std::env::var(GPU_ASSISTED_ENV).is_ok_and(|v| v == "1")
}

pub(crate) unsafe extern "system" fn on_message(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    _types: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    user: *mut c_void,
) -> vk::Bool32 {
    // SAFETY: the layer passes valid callback data; `user` is the boxed
    // Mutex owned by the Context, which destroys the messenger first.
    unsafe {
        if !data.is_null() && !user.is_null() {
            let text = (*data)
                .message_as_c_str()
                .map_or_else(|| "(no message)".into(), |m| m.to_string_lossy());
            let messages = &*(user as *const Mutex<Vec<String>>);
            if let Ok(mut m) = messages.lock() {
                m.push(format!("{severity:?}: {text}"));
            }
        }
    }
    vk::FALSE
}

/// Drain the validation messages: any at all is an error.
pub(crate) fn drain(messages: &Mutex<Vec<String>>) -> Result<(), BackendError> {
    let mut messages = messages.lock().map_err(poisoned)?;
    if messages.is_empty() {
        Ok(())
    } else {
        Err(BackendError::Validation(std::mem::take(&mut *messages)))
    }
}
