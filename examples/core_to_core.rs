//! How long a cache line takes from one core to the other: two threads bounce a counter
//! through two atomics (each on its own cache lines), as the thread team's barriers do;
//! prints the round trip (two transfers) per bounce, best of five rounds.
//!
//! `cargo run --release --example core_to_core`
//!
//! On the project's 2-core VM (2026-12-13): 257-303 ns per round trip, so a phase of the step
//! that starts by reading what the other core wrote waits some 130-150 ns per dependent read
//! (docs/benchmarks/throughput.md).

use std::sync::atomic::{AtomicU64, Ordering::*};
use std::time::Instant;

#[repr(align(128))]
struct Line(AtomicU64);

fn main() {
    const BOUNCES: u64 = 200_000;
    let (ping, pong) = (Line(AtomicU64::new(0)), Line(AtomicU64::new(0)));
    let mut best = f64::INFINITY;
    for round in 0..5u64 {
        let base = round * BOUNCES;
        let ns = std::thread::scope(|s| {
            s.spawn(|| {
                for i in base + 1..=base + BOUNCES {
                    while ping.0.load(Acquire) != i {
                        std::hint::spin_loop();
                    }
                    pong.0.store(i, Release);
                }
            });
            let start = Instant::now();
            for i in base + 1..=base + BOUNCES {
                ping.0.store(i, Release);
                while pong.0.load(Acquire) != i {
                    std::hint::spin_loop();
                }
            }
            start.elapsed().as_nanos() as f64 / BOUNCES as f64
        });
        best = best.min(ns);
    }
    println!("round trip between two threads: {best:.0} ns (best of 5 rounds of {BOUNCES})");
}
