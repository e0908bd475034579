//! The built xtask binary under hostile arguments: a clear refusal and
//! its exit code, never a panic. Every case here is refused before any
//! device or file is touched.

use std::ffi::OsString;
use std::process::{Command, Output};

fn xtask(args: &[OsString]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(args)
        .output()
        .expect("run xtask")
}

fn words(args: &[&str]) -> Vec<OsString> {
    args.iter().map(OsString::from).collect()
}

fn assert_refused(out: &Output, code: i32, message: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(stderr.contains(message), "{stderr}");
}

#[cfg(unix)]
#[test]
fn a_non_utf8_argument_exits_2_naming_its_position() {
    use std::os::unix::ffi::OsStringExt;
    let mut args = words(&["eval", "--scene"]);
    args.push(OsString::from_vec(vec![b'c', 0xff, 0xfe, b'x']));
    let out = xtask(&args);
    assert_refused(&out, 2, "xtask: argument 3 is not valid UTF-8");
    // Its bytes are not echoed.
    assert!(!out.stderr.windows(2).any(|w| w == [0xff, 0xfe]));
}

#[test]
fn unknown_commands_and_extra_arguments_exit_2() {
    for args in [
        &["frobnicate"][..],
        &["conform", "--now"],
        &["translate", "--chek"],
    ] {
        // clap's usage line, as the hand-written one was: "Usage: cargo xtask ...".
        assert_refused(&xtask(&words(args)), 2, "Usage: cargo xtask");
    }
}

#[test]
fn counts_that_panicked_before_are_refused() {
    let cases: [(&[&str], &str); 4] = [
        (
            &[
                "eval",
                "--scene",
                "cornell",
                "--points",
                "surface:8",
                "--cascades",
                "2147483648",
            ],
            "--cascades \"2147483648\": must be a whole number in 1..=8",
        ),
        (
            &[
                "eval",
                "--scene",
                "cornell",
                "--points",
                "surface:4611686018427387904",
            ],
            "--points surface:N \"4611686018427387904\": must be a whole number in 1..=1000000",
        ),
        (
            &["eval", "--scene", "two_rooms:NaN", "--points", "surface:8"],
            "two_rooms:T \"NaN\": must be a wall thickness in [0.001, 1.4) m",
        ),
        (
            &[
                "eval",
                "--scene",
                "cornell",
                "--points",
                "surface:8",
                "--updates",
                "0",
            ],
            "--updates \"0\": must be a whole number in 1..=10000",
        ),
    ];
    for (args, message) in cases {
        assert_refused(&xtask(&words(args)), 1, message);
    }
}
