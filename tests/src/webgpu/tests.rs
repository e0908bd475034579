//! The record-and-replay path without a browser: a case recorded on the
//! Vulkan backend and replayed against its own reads passes; a changed read
//! fails its checks; a browser error fails the case at its op.

use super::bundle::{pass_ops, push_op, Blobs, Op};
use super::*;

fn case(name: &str) -> &'static Case {
    crate::cases::all()
        .into_iter()
        .find(|c| c.name == name)
        .unwrap()
}

/// The case recorded, and a browser run whose reads are the recording's.
fn recorded(name: &str) -> BrowserRun {
    let backend = RECORDED_ON.open().expect("the Vulkan backend");
    let (reports, bundle) = record(&backend, &[case(name)]);
    assert!(reports[0].as_ref().unwrap().passed());
    let ops = &bundle.manifest.cases[0].ops;
    let reads = ops
        .iter()
        .filter_map(|op| match op {
            Op::Read { expected, .. } => {
                let (at, len) = bundle.manifest.blobs[*expected as usize];
                Some(bundle.bin[at as usize..(at + len) as usize].to_vec())
            }
            _ => None,
        })
        .collect::<Vec<_>>();
    assert!(!reads.is_empty());
    let mut cases = HashMap::new();
    cases.insert(name.to_string(), BrowserCase::from_reads(reads));
    let mut info = backend.info().clone();
    info.backend = ROW.into();
    BrowserRun {
        bundle,
        cases,
        info,
        seconds: 0.0,
    }
}

#[test]
fn a_replay_of_the_recorded_reads_passes_and_a_changed_read_fails() {
    let name = "octahedral_encode";
    let mut run = recorded(name);
    let report = run.judge(case(name)).unwrap();
    assert!(report.passed(), "{}", report.failures());
    assert_eq!(report.backend, ROW);
    let read = &mut run.cases.get_mut(name).unwrap().reads[0];
    // The exponent of the first value: far outside any tolerance.
    read[3] ^= 0x20;
    let report = run.judge(case(name)).unwrap();
    assert!(!report.passed());
}

#[test]
fn a_browser_error_fails_the_case_at_its_op() {
    let name = "octahedral_encode";
    let mut run = recorded(name);
    let kernel_op = run.bundle.manifest.cases[0]
        .ops
        .iter()
        .position(|op| matches!(op, Op::Kernel { .. }))
        .unwrap();
    let result = run.cases.get_mut(name).unwrap();
    result.error = Some(BrowserError {
        op: kernel_op,
        message: "Tint rejected x.wgsl:1:1: error: test".into(),
    });
    let e = run.judge(case(name)).unwrap_err();
    assert!(e.contains("Tint rejected"), "{e}");
}

#[test]
fn identical_dispatches_and_runs_merge_and_blobs_are_kept_once() {
    let passes = pass_ops(
        [
            (1, vec![(0, 2)], [4, 1, 1], None),
            (1, vec![(0, 2)], [4, 1, 1], None),
            (3, vec![], [1, 1, 1], None),
            // An indirect dispatch is not its direct twin.
            (3, vec![], [1, 1, 1], Some(2)),
        ]
        .into_iter(),
    );
    assert_eq!(passes.len(), 3);
    assert_eq!(passes[0].repeat, 2);
    assert_eq!(passes[2].indirect, Some(2));
    let mut ops = Vec::new();
    for _ in 0..3 {
        push_op(
            &mut ops,
            Op::Run {
                passes: passes.clone(),
                times: 1,
            },
        );
    }
    assert!(matches!(&ops[..], [Op::Run { times: 3, .. }]));
    let mut blobs = Blobs::default();
    let (a, b) = (blobs.add(&[1, 2, 3, 4]), blobs.add(&[5, 6]));
    assert_eq!(blobs.add(&[1, 2, 3, 4]), a);
    assert_ne!(a, b);
    assert_eq!(blobs.bytes.len(), 8, "each blob starts 4-byte aligned");
}
