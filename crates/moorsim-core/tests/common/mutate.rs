//! A seeded byte-mutation fuzzer for the library parsers, run inside
//! `cargo test` (the `fuzz_*` tests of moorsim-core, moorsim-mesh and
//! moorsim-hydro include this file with `#[path]`).
//!
//! Each input is a file of the corpus (the bundled examples' data, meshes the
//! generators write) with one to four mutations: bit flips, random or
//! "interesting" bytes and tokens (`nan`, `1e308`, `4611686018427387904`, …),
//! deleted, duplicated or swapped lines and byte ranges, truncation. A parser
//! passes when it never panics, never takes longer than the time limit, and
//! every error names the file (and, where the format has lines, the line).
//! The count of inputs per parser is `MOORSIM_FUZZ_INPUTS` (default 300: a
//! few seconds); the seed `MOORSIM_FUZZ_SEED` (default 12).

#![allow(dead_code)]

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

/// splitmix64: small, seeded, reproducible.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
}

/// Tokens that break parsers: special numbers, huge counts, separators, keywords.
const TOKENS: &[&str] = &[
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e999",
    "1e-300",
    "0",
    "-0",
    "-1",
    "4611686018427387904",
    "18446744073709551615",
    "1e300",
    "0.5",
    "1D0",
    "2",
    "1",
    "#",
    ",",
    ";",
    " ",
    "\n",
    "\r\n",
    "\t",
    "",
    "x",
    "solid",
    "facet",
    "vertex",
    "endloop",
    "outer loop",
    "endfacet",
    "é",
    "\u{0}",
    "0 0 0 0",
];

fn random_range(rng: &mut Rng, len: usize) -> (usize, usize) {
    let start = rng.below(len + 1);
    let end = (start + 1 + rng.below(16)).min(len);
    (start, end.max(start))
}

fn line_spans(data: &[u8]) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut start = 0;
    for (i, &b) in data.iter().enumerate() {
        if b == b'\n' {
            spans.push((start, i + 1));
            start = i + 1;
        }
    }
    if start < data.len() {
        spans.push((start, data.len()));
    }
    spans
}

/// Replace one whitespace- or comma-separated token by a random entry of [`TOKENS`].
fn replace_token(data: &mut Vec<u8>, rng: &mut Rng) {
    let starts: Vec<usize> = (0..data.len())
        .filter(|&i| {
            !data[i].is_ascii_whitespace()
                && (i == 0 || data[i - 1].is_ascii_whitespace() || data[i - 1] == b',')
        })
        .collect();
    if starts.is_empty() {
        return;
    }
    let s = starts[rng.below(starts.len())];
    let e = (s..data.len())
        .find(|&i| data[i].is_ascii_whitespace() || data[i] == b',')
        .unwrap_or(data.len());
    let t = TOKENS[rng.below(TOKENS.len())].as_bytes();
    data.splice(s..e, t.iter().copied());
}

/// One random mutation of `data`.
fn mutate_once(data: &mut Vec<u8>, rng: &mut Rng) {
    let len = data.len();
    match rng.below(9) {
        0 if len > 0 => {
            let i = rng.below(len);
            data[i] ^= 1 << rng.below(8);
        }
        1 if len > 0 => {
            let i = rng.below(len);
            data[i] = rng.next_u64() as u8;
        }
        2 => {
            let (s, e) = random_range(rng, len);
            data.drain(s..e);
        }
        3 => {
            let (s, e) = random_range(rng, len);
            let copy: Vec<u8> = data[s..e].to_vec();
            let at = rng.below(data.len() + 1);
            data.splice(at..at, copy);
        }
        4 => {
            let t = TOKENS[rng.below(TOKENS.len())].as_bytes();
            let at = rng.below(len + 1);
            data.splice(at..at, t.iter().copied());
        }
        5 => replace_token(data, rng),
        6 => {
            let lines = line_spans(data);
            if lines.len() >= 2 {
                let (a, b) = (lines[rng.below(lines.len())], lines[rng.below(lines.len())]);
                let (first, second) = if a.0 <= b.0 { (a, b) } else { (b, a) };
                if first.1 <= second.0 {
                    let mut out = data[..first.0].to_vec();
                    out.extend_from_slice(&data[second.0..second.1]);
                    out.extend_from_slice(&data[first.1..second.0]);
                    out.extend_from_slice(&data[first.0..first.1]);
                    out.extend_from_slice(&data[second.1..]);
                    *data = out;
                }
            }
        }
        7 => {
            let lines = line_spans(data);
            if !lines.is_empty() {
                let (s, e) = lines[rng.below(lines.len())];
                if rng.below(2) == 0 {
                    data.drain(s..e);
                } else {
                    let copy = data[s..e].to_vec();
                    data.splice(s..s, copy);
                }
            }
        }
        _ => {
            let keep = rng.below(len + 1);
            data.truncate(keep);
        }
    }
}

/// `seed_input` with one to four random mutations.
pub fn mutate(seed_input: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut data = seed_input.to_vec();
    for _ in 0..1 + rng.below(4) {
        mutate_once(&mut data, rng);
    }
    data
}

/// What a parser did with the inputs of a campaign.
#[derive(Debug, Default, Clone)]
pub struct Tally {
    pub inputs: usize,
    pub accepted: usize,
    pub refused_with_line: usize,
    pub refused_whole_file: usize,
    pub panics: Vec<String>,
    pub slow: Vec<String>,
    pub bad_messages: Vec<String>,
    pub slowest: Duration,
}

/// How a refusal (message, file name) is judged: `Ok(true)` names the line (or byte offset),
/// `Ok(false)` is a whole-file error of an allowed kind, `Err` is a message
/// that does not say where.
pub type Judge = dyn Fn(&str, &str) -> Result<bool, ()>;

/// A parser under test: (bytes, file name) → Ok, or the refusal's message.
pub type Parse = dyn Fn(&[u8], &str) -> Result<(), String>;

/// The number of inputs per parser (`MOORSIM_FUZZ_INPUTS`, default `default`).
pub fn input_count(default: usize) -> usize {
    std::env::var("MOORSIM_FUZZ_INPUTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn seed() -> u64 {
    std::env::var("MOORSIM_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(12)
}

fn show(data: &[u8]) -> String {
    let s = String::from_utf8_lossy(&data[..data.len().min(400)]);
    format!("{s:?}")
}

/// Run `inputs` mutated corpus files through `parse` (which returns the
/// error message of a refusal) and tally the outcomes. `corpus` holds
/// (file name, bytes); the mutated input keeps the file's name.
pub fn campaign(
    name: &str,
    corpus: &[(String, Vec<u8>)],
    inputs: usize,
    time_limit: Duration,
    parse: &Parse,
    judge: &Judge,
) -> Tally {
    assert!(!corpus.is_empty(), "{name}: empty corpus");
    let mut rng = Rng::new(
        seed()
            ^ name
                .bytes()
                .fold(0u64, |h, b| h.wrapping_mul(31).wrapping_add(u64::from(b))),
    );
    let mut tally = Tally::default();
    // A panic is caught and tallied; keep the default hook from printing each one.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for _ in 0..inputs {
        let (file, bytes) = &corpus[rng.below(corpus.len())];
        let data = mutate(bytes, &mut rng);
        let start = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| parse(&data, file)));
        let took = start.elapsed();
        tally.inputs += 1;
        tally.slowest = tally.slowest.max(took);
        if took > time_limit {
            tally.slow.push(format!("{file} ({took:?}): {}", show(&data)));
        }
        match outcome {
            Err(p) => {
                let msg = p
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                tally.panics.push(format!("{file}: {msg}: {}", show(&data)));
            }
            Ok(Ok(())) => tally.accepted += 1,
            Ok(Err(message)) => {
                if !message.contains(file.as_str()) {
                    tally
                        .bad_messages
                        .push(format!("does not name {file}: {message}"));
                    continue;
                }
                match judge(&message, file) {
                    Ok(true) => tally.refused_with_line += 1,
                    Ok(false) => tally.refused_whole_file += 1,
                    Err(()) => tally.bad_messages.push(message),
                }
            }
        }
    }
    std::panic::set_hook(hook);
    eprintln!(
        "fuzz {name}: {} inputs: {} accepted, {} refused naming the line, {} refused as a whole file, \
         {} panics, {} over {time_limit:?} (slowest {:?}), {} messages that do not say where",
        tally.inputs,
        tally.accepted,
        tally.refused_with_line,
        tally.refused_whole_file,
        tally.panics.len(),
        tally.slow.len(),
        tally.slowest,
        tally.bad_messages.len()
    );
    tally
}

/// Assert a clean campaign: no panic, nothing over the time limit, every refusal says where.
pub fn assert_clean(name: &str, t: &Tally) {
    let show = |v: &[String]| v.iter().take(5).cloned().collect::<Vec<_>>().join("\n  ");
    assert!(
        t.panics.is_empty(),
        "{name}: {} panics, e.g.\n  {}",
        t.panics.len(),
        show(&t.panics)
    );
    assert!(
        t.slow.is_empty(),
        "{name}: {} slow inputs, e.g.\n  {}",
        t.slow.len(),
        show(&t.slow)
    );
    assert!(
        t.bad_messages.is_empty(),
        "{name}: {} refusals that do not say where, e.g.\n  {}",
        t.bad_messages.len(),
        show(&t.bad_messages)
    );
}

/// True when `message` has `file:LINE:` in it.
pub fn names_line(message: &str, file: &str) -> bool {
    message.match_indices(&format!("{file}:")).any(|(i, m)| {
        let rest = &message[i + m.len()..];
        let digits = rest.bytes().take_while(u8::is_ascii_digit).count();
        digits > 0 && rest[digits..].starts_with(':')
    })
}
