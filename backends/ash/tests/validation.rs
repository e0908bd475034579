//! The validation layer is really listening: a message it sends turns the
//! next backend call into an error. Needs lavapipe and the layer (CI has both).

use ash::vk;
use ddgi::backend::{Backend, BackendError, BufferKind};
use ddgi_ash::{AshBackend, AshOptions};

#[test]
fn a_validation_message_fails_the_next_call() {
    let backend = AshBackend::new(&AshOptions {
        validation: true,
        device_filter: String::new(),
    })
    .expect("lavapipe and the Khronos validation layer");
    backend
        .create_buffer("fine", 16, BufferKind::Storage)
        .expect("a valid call passes");
    // A zero-sized buffer breaks VUID-VkBufferCreateInfo-size-00912; the
    // layer reports it and does not pass the call down.
    let info = vk::BufferCreateInfo::default()
        .size(0)
        .usage(vk::BufferUsageFlags::STORAGE_BUFFER);
    // SAFETY: an invalid create info on purpose; the layer intercepts it.
    let raw = unsafe { backend.device().create_buffer(&info, None) };
    if let Ok(buffer) = raw {
        // SAFETY: the driver made it after all; free it.
        unsafe { backend.device().destroy_buffer(buffer, None) };
    }
    match backend.create_buffer("next", 16, BufferKind::Storage) {
        Err(BackendError::Validation(messages)) => {
            assert!(messages.iter().any(|m| m.contains("00912")), "{messages:?}");
        }
        Err(other) => panic!("wrong error: {other}"),
        Ok(_) => panic!("the validation message was lost"),
    }
    // Drained: the call after that is clean again.
    backend
        .create_buffer("after", 16, BufferKind::Storage)
        .expect("messages are drained once reported");
}

#[test]
fn bad_sizes_are_refused_before_the_driver_sees_them() {
    let backend = AshBackend::new(&AshOptions::default()).expect("lavapipe");
    for size in [0, 6] {
        let err = backend
            .create_buffer("odd", size, BufferKind::Storage)
            .err();
        assert!(
            matches!(err, Some(BackendError::Buffer { .. })),
            "{size}: {err:?}"
        );
    }
}
