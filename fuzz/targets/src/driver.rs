//! A mutation fuzzer on the stable toolchain, for machines without nightly
//! (cargo-fuzz needs `-Z` sanitizer flags).
//!
//! Weaker than libFuzzer, and it says so: no coverage instrumentation and
//! no AddressSanitizer. It mutates the seeds (bit flips, interesting bytes
//! and integers, range deletes, copies and inserts, splices, dictionary
//! tokens, number rewrites) and keeps an input when the body reports an
//! outcome (a hashed error text) not seen before, so it still walks past
//! the first parse errors. Panics are caught and reported with the input;
//! overflow checks are on because it runs in the dev profile. A fixed
//! random seed makes a run replayable: same seed, same inputs, in order.

use crate::{Outcome, Target};
use std::collections::HashSet;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// When to stop, and from where to start the random sequence.
#[derive(Clone, Debug)]
pub struct Config {
    pub time: Duration,
    /// Stop after this many executions (replaying a run), if set.
    pub runs: Option<u64>,
    pub seed: u64,
}

/// What a watchdog thread reads: executions so far, and when (ms since the
/// run began) the current one started, `u64::MAX` between executions.
#[derive(Debug)]
pub struct Progress {
    pub executions: AtomicU64,
    pub busy_since_ms: AtomicU64,
}

impl Default for Progress {
    fn default() -> Self {
        Self {
            executions: AtomicU64::new(0),
            busy_since_ms: AtomicU64::new(u64::MAX),
        }
    }
}

#[derive(Debug)]
pub struct Crash {
    /// 1-based index of the execution that panicked.
    pub execution: u64,
    pub input: Vec<u8>,
    pub message: String,
}

#[derive(Debug)]
pub struct Report {
    pub executions: u64,
    pub elapsed: Duration,
    /// Inputs kept (seeds included), and distinct outcomes seen.
    pub corpus: usize,
    pub outcomes: usize,
    /// Executions that ended at each [`Outcome::depth`].
    pub depths: [u64; 3],
    pub crash: Option<Crash>,
}

/// splitmix64: small, fast, and the same on every machine.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (0 when n is 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next_u64() % n as u64) as usize
        }
    }
}

const BYTES: [u8; 16] = [
    0, 1, 0x7f, 0x80, 0xff, b'"', b'{', b'}', b'[', b']', b',', b':', b'-', b'.', b'0', b'\\',
];
const INTS: [u32; 10] = [
    0,
    1,
    3,
    0x7f,
    0xff,
    0xffff,
    0x7fff_ffff,
    0x8000_0000,
    u32::MAX,
    u32::MAX - 3,
];
const NUMBERS: [&[u8]; 10] = [
    b"0",
    b"-1",
    b"1",
    b"2",
    b"65535",
    b"4294967295",
    b"4294967296",
    b"1e39",
    b"-0.0",
    b"99999999999999999999",
];

/// One random edit of `input` (never longer than `max_len`); `other` is a
/// second corpus entry for splicing.
pub fn mutate(
    rng: &mut Rng,
    input: &mut Vec<u8>,
    other: &[u8],
    dictionary: &[&[u8]],
    max_len: usize,
) {
    let len = input.len();
    match rng.below(11) {
        0 if len > 0 => {
            let i = rng.below(len);
            input[i] ^= 1 << rng.below(8);
        }
        1 if len > 0 => {
            let i = rng.below(len);
            input[i] = BYTES[rng.below(BYTES.len())];
        }
        2 if len > 0 => {
            let i = rng.below(len);
            input[i] = rng.next_u64() as u8;
        }
        3 if len > 1 => {
            let start = rng.below(len);
            let end = (start + 1 + rng.below(16.min(len - start))).min(len);
            input.drain(start..end);
        }
        4 if len > 0 => {
            // Copy a range of the input elsewhere into it.
            let start = rng.below(len);
            let n = 1 + rng.below(32.min(len - start));
            let chunk = input[start..start + n].to_vec();
            let at = rng.below(len + 1);
            input.splice(at..at, chunk);
        }
        5 if len >= 4 => {
            let at = rng.below(len - 3);
            let value = INTS[rng.below(INTS.len())];
            let bytes = if rng.below(2) == 0 {
                value.to_le_bytes()
            } else {
                value.to_be_bytes()
            };
            input[at..at + 4].copy_from_slice(&bytes);
        }
        6 if !other.is_empty() => {
            // The head of this input, the tail of another.
            let cut = rng.below(len + 1);
            let from = rng.below(other.len());
            input.truncate(cut);
            input.extend_from_slice(&other[from..]);
        }
        7 if !dictionary.is_empty() => {
            let token = dictionary[rng.below(dictionary.len())];
            let at = rng.below(len + 1);
            if rng.below(2) == 0 || at + token.len() > len {
                input.splice(at..at, token.iter().copied());
            } else {
                input[at..at + token.len()].copy_from_slice(token);
            }
        }
        8 => {
            // Rewrite a run of digits as another number.
            let start = rng.below(len + 1);
            if let Some(i) = input[start..].iter().position(u8::is_ascii_digit) {
                let i = start + i;
                let mut j = i;
                while j < len && (input[j].is_ascii_digit() || input[j] == b'.') {
                    j += 1;
                }
                let number = NUMBERS[rng.below(NUMBERS.len())];
                input.splice(i..j, number.iter().copied());
            }
        }
        9 if len > 0 => input.truncate(rng.below(len)),
        _ => {
            let at = rng.below(len + 1);
            let n = 1 + rng.below(8);
            let bytes: Vec<u8> = (0..n).map(|_| rng.next_u64() as u8).collect();
            input.splice(at..at, bytes);
        }
    }
    input.truncate(max_len);
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(a panic without a message)".into())
}

/// Run `target` on `seeds` and mutations of them until `config` says stop
/// or a body panics (then the report carries the input).
pub fn run(target: &Target, seeds: Vec<Vec<u8>>, config: &Config, progress: &Progress) -> Report {
    let started = Instant::now();
    let mut rng = Rng::new(config.seed);
    let max_len = seeds.iter().map(Vec::len).max().unwrap_or(0).max(2048) * 2;
    let mut corpus: Vec<Vec<u8>> = Vec::new();
    // Kept inputs that got past the first check: most mutations of them
    // break it again, so they are picked as parents more often.
    let mut deep: Vec<usize> = Vec::new();
    let mut outcomes: HashSet<Outcome> = HashSet::new();
    let mut executions = 0u64;
    let mut depths = [0u64; 3];
    // Seeds run first; without seeds, start from short random inputs.
    let mut queue: Vec<Vec<u8>> = if seeds.is_empty() {
        (0..16)
            .map(|_| (0..rng.below(256)).map(|_| rng.next_u64() as u8).collect())
            .collect()
    } else {
        seeds
    };
    queue.reverse();
    let mut crash = None;
    loop {
        if config.runs.is_some_and(|r| executions >= r)
            || (config.runs.is_none() && started.elapsed() >= config.time)
        {
            break;
        }
        let input = match queue.pop() {
            Some(seed) => seed,
            None => {
                let parent = if !deep.is_empty() && rng.below(3) > 0 {
                    deep[rng.below(deep.len())]
                } else {
                    rng.below(corpus.len())
                };
                let other = rng.below(corpus.len());
                let mut input = corpus.get(parent).cloned().unwrap_or_default();
                let other = corpus.get(other).map_or(&[][..], Vec::as_slice);
                // Mostly one edit; sometimes a stack of up to four.
                let edits = if rng.below(2) == 0 {
                    1
                } else {
                    1 + rng.below(4)
                };
                for _ in 0..edits {
                    mutate(&mut rng, &mut input, other, target.dictionary, max_len);
                }
                input
            }
        };
        let ms = started.elapsed().as_millis() as u64;
        progress.busy_since_ms.store(ms, Ordering::Relaxed);
        let result = catch_unwind(AssertUnwindSafe(|| (target.run)(&input)));
        progress.busy_since_ms.store(u64::MAX, Ordering::Relaxed);
        executions += 1;
        progress.executions.store(executions, Ordering::Relaxed);
        match result {
            Ok(outcome) => {
                depths[usize::from(outcome.depth.min(2))] += 1;
                let new = outcomes.insert(outcome);
                if (new && corpus.len() < 10_000) || corpus.is_empty() {
                    if outcome.depth > 0 {
                        deep.push(corpus.len());
                    }
                    corpus.push(input);
                }
            }
            Err(payload) => {
                crash = Some(Crash {
                    execution: executions,
                    input,
                    message: panic_message(&*payload),
                });
                break;
            }
        }
    }
    Report {
        executions,
        elapsed: started.elapsed(),
        corpus: corpus.len(),
        outcomes: outcomes.len(),
        depths,
        crash,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Panics on inputs starting with "BOOM", which no seed does: the
    /// driver has to reach it by mutation.
    fn boom(data: &[u8]) -> Outcome {
        let depth = data.iter().zip(b"BOOM").take_while(|(a, b)| a == b).count();
        assert!(depth < 4, "boom");
        Outcome {
            depth: 0,
            class: depth as u64,
        }
    }

    const BOOM: Target = Target {
        name: "boom",
        run: boom,
        dictionary: &[b"BO", b"OM"],
    };

    fn config(seed: u64, runs: u64) -> Config {
        Config {
            time: Duration::from_secs(60),
            runs: Some(runs),
            seed,
        }
    }

    #[test]
    fn a_panic_deep_behind_a_prefix_is_found_and_reported_with_its_input() {
        let seeds = vec![b"xxxxxxxx".to_vec()];
        let report = run(&BOOM, seeds, &config(7, 2_000_000), &Progress::default());
        let crash = report.crash.as_ref().expect("the driver reaches BOOM");
        assert!(crash.input.starts_with(b"BOOM"), "{:?}", crash.input);
        assert!(crash.message.contains("boom"), "{}", crash.message);
        assert_eq!(crash.execution, report.executions);
        // Each new depth (0..=3) is a new outcome, so each stayed.
        assert!(report.outcomes >= 4, "{report:?}");
    }

    #[test]
    fn a_run_replays_from_its_seed() {
        let seeds = || vec![b"xxxxxxxx".to_vec()];
        let a = run(&BOOM, seeds(), &config(7, 2_000_000), &Progress::default());
        let b = run(&BOOM, seeds(), &config(7, 2_000_000), &Progress::default());
        assert_eq!(a.executions, b.executions);
        assert_eq!(a.crash.map(|c| c.input), b.crash.map(|c| c.input));
    }

    #[test]
    fn mutations_change_inputs_and_respect_the_length_cap() {
        let mut rng = Rng::new(1);
        let seed = b"{\"count\": 12}".to_vec();
        let mut changed = 0;
        for _ in 0..1000 {
            let mut input = seed.clone();
            mutate(&mut rng, &mut input, b"other", crate::GLTF_TOKENS, 16);
            assert!(input.len() <= 16);
            changed += usize::from(input != seed);
        }
        assert!(
            changed > 900,
            "{changed} of 1000 mutations changed the input"
        );
    }

    #[test]
    fn the_real_targets_run_their_seeds_without_a_crash() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../seeds/gltf");
        let seeds: Vec<Vec<u8>> = ["quad.gltf", "quad.glb", "external.gltf"]
            .iter()
            .map(|f| std::fs::read(root.join(f)).unwrap())
            .collect();
        let report = run(
            &crate::TARGETS[0],
            seeds,
            &config(3, 2000),
            &Progress::default(),
        );
        assert_eq!(report.executions, 2000);
        assert!(report.crash.is_none(), "{:?}", report.crash);
        // The seeds are valid scenes; their mutations fail in many ways.
        assert!(report.depths[2] >= 3, "{report:?}");
        assert!(report.outcomes > 1, "{report:?}");
    }

    /// The external seed loads from the fuzz folder; pointed at the
    /// secret, the FIFO or a directory it is refused, not crashed or hung.
    #[test]
    fn the_gltf_target_reads_its_folder_and_nothing_outside() {
        use ddgi::scene::gltf;
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../seeds/gltf");
        let seed = std::fs::read_to_string(root.join("external.gltf")).unwrap();
        assert_eq!((crate::TARGETS[0].run)(seed.as_bytes()).depth, 2);
        for uri in [
            "link.bin",
            "up/secret.bin",
            "../secret.bin",
            "fifo.bin",
            "sub",
        ] {
            let bytes = seed.replace("\"quad.bin\"", &format!("\"{uri}\""));
            assert_eq!((crate::TARGETS[0].run)(bytes.as_bytes()).depth, 0, "{uri}");
            let base = crate::folder::scene_folder();
            let result =
                gltf::from_slice_with(bytes.as_bytes(), Some(base), &crate::fuzz_options());
            assert!(
                matches!(result, Err(gltf::GltfError::Refused { .. })),
                "{uri}: {result:?}"
            );
        }
    }
}
