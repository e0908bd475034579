//! Keeping the windowing-system probe quiet for a headless compute user.
//!
//! wgpu's Vulkan instance enables every surface extension the loader has
//! (wayland, xcb, xlib). Mesa's implicit `VK_LAYER_MESA_device_select`
//! sees the wayland one and, in `vkEnumeratePhysicalDevices`, asks
//! libwayland-client for the compositor's default GPU. Without a session
//! that call fails, which is the right answer, but libwayland first prints
//! `error: XDG_RUNTIME_DIR is invalid or not set in the environment.`:
//! once per enumeration, two to eight times a command. GL (EGL) itself
//! already opens Mesa's surfaceless platform: wgpu picks it when it is
//! given no display handle.
//!
//! When no Wayland session can be reached anyway (neither `WAYLAND_SOCKET`
//! nor `WAYLAND_DISPLAY` is set, and `XDG_RUNTIME_DIR` is unset or not an
//! absolute path, so libwayland would refuse before trying), we name a
//! compositor socket by an absolute path that cannot exist. libwayland then
//! fails the same way without printing, and the layer falls back as it did
//! before: the device order, so the adapter chosen, is unchanged. Nothing
//! else is silenced: driver, validation and wgpu errors print as before.

use std::sync::Once;

/// The socket path handed to libwayland: nothing can create an entry in
/// `/proc/self`, so the connection fails at once, silently.
const NO_COMPOSITOR: &str = "/proc/self/ddgi-no-wayland-compositor";

/// Whether a Wayland session could be reached from this environment.
fn session_reachable(var: impl Fn(&str) -> Option<std::ffi::OsString>) -> bool {
    let runtime_dir_ok =
        var("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_absolute());
    var("WAYLAND_SOCKET").is_some() || var("WAYLAND_DISPLAY").is_some() || runtime_dir_ok
}

/// Quiet libwayland's "XDG_RUNTIME_DIR is invalid" line where no session
/// exists (see the module text); a no-op where one might. Runs once per
/// process. [`crate::Target::open`] calls it; a program with threads of its
/// own should call it first thing in `main`, before they start, since it
/// sets an environment variable.
pub fn quiet_display_probe() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if !session_reachable(|name| std::env::var_os(name)) {
            std::env::set_var("WAYLAND_DISPLAY", NO_COMPOSITOR);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::OsString;

    fn env<'a>(vars: &'a [(&str, &str)]) -> impl Fn(&str) -> Option<OsString> + 'a {
        move |name| {
            vars.iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| OsString::from(v))
        }
    }

    #[test]
    fn a_session_is_left_alone() {
        assert!(session_reachable(env(&[("WAYLAND_DISPLAY", "wayland-1")])));
        assert!(session_reachable(env(&[("WAYLAND_SOCKET", "3")])));
        assert!(session_reachable(env(&[(
            "XDG_RUNTIME_DIR",
            "/run/user/1000"
        )])));
    }

    #[test]
    fn no_session_is_quieted() {
        assert!(!session_reachable(env(&[])));
        assert!(!session_reachable(env(&[("XDG_RUNTIME_DIR", "relative")])));
        assert!(!session_reachable(env(&[("DISPLAY", ":0")])));
    }

    #[test]
    fn the_stand_in_socket_cannot_exist() {
        assert!(std::path::Path::new(NO_COMPOSITOR).is_absolute());
        assert!(!std::path::Path::new(NO_COMPOSITOR).exists());
    }
}
