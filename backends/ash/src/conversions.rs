//! Vulkan results and lock poisoning as [`BackendError`]s, and ddgi's
//! binding kinds as descriptor types.

use ash::vk;
use ddgi::backend::BackendError;
use ddgi::toolchain::BindingKind;

pub(crate) fn api(what: &str) -> impl Fn(vk::Result) -> BackendError + '_ {
    move |r| match r {
        vk::Result::ERROR_DEVICE_LOST => BackendError::DeviceLost(what.to_string()),
        other => BackendError::Api(format!("{what}: {other}")),
    }
}

pub(crate) fn poisoned<T>(_: std::sync::PoisonError<T>) -> BackendError {
    BackendError::Api("a thread panicked while holding the device lock".into())
}

pub(crate) fn descriptor_type(kind: BindingKind) -> vk::DescriptorType {
    match kind {
        BindingKind::Uniform => vk::DescriptorType::UNIFORM_BUFFER,
        BindingKind::StorageRead | BindingKind::StorageReadWrite => {
            vk::DescriptorType::STORAGE_BUFFER
        }
    }
}
