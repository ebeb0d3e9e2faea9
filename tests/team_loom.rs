//! Model checks of the thread team's protocol (src/team/protocol.rs) with loom: every
//! interleaving of a small team, within a preemption bound, and every value the memory model
//! lets an atomic load return.
//!
//! The protocol file is compiled here against loom's atomics, mutex and condition variable
//! (`sync` below) with a spin budget of one pause, so that both ways out of a wait, the spin
//! and the sleep, are explored. Loom fails a model on
//! * a data race: the blocks' data are loom `UnsafeCell`s, written before a barrier and read
//!   by the other block after it, so a barrier (or a hand-over) that does not order them is
//!   reported;
//! * a lost wake-up: a thread asleep whose word changed without a wake-up leaves every thread
//!   blocked, which loom reports as a deadlock;
//! * a wrong result: the assertions below (every block once per job, the values seen after a
//!   barrier).

/// The protocol's building blocks, from loom.
mod sync {
    pub use loom::sync::atomic::{AtomicBool, AtomicPtr, AtomicUsize, Ordering};
    pub use loom::sync::{Condvar, Mutex, MutexGuard};

    /// One pause, then sleep: the model explores both the spin and the sleep of every wait.
    pub struct Spin(bool);

    impl Spin {
        pub fn new() -> Spin {
            Spin(false)
        }

        pub fn spin(&mut self) -> bool {
            if self.0 {
                return false;
            }
            self.0 = true;
            loom::hint::spin_loop();
            true
        }
    }
}

/// The protocol's timing hooks (feature `team-stats`), idle here.
#[allow(dead_code)]
mod stats {
    use std::time::Duration;
    pub fn start() {}
    pub fn end() {}
    pub fn lead(_: Duration, _: Duration) {}
    pub fn worker(_: Duration) {}
    pub fn barrier(_: Duration) {}
    pub fn slept() {}
}

#[allow(dead_code)]
#[path = "../src/team/protocol.rs"]
mod protocol;

use loom::cell::UnsafeCell;
use loom::sync::Arc;
use protocol::{Shared, StopOnDrop, Team, work};

/// One value per block, written and read without atomics (loom checks the ordering).
struct Cells(Vec<UnsafeCell<usize>>);

// SAFETY: the tests access each cell as the protocol's barriers permit, which loom checks.
unsafe impl Sync for Cells {}

impl Cells {
    fn new(n: usize) -> Cells {
        Cells((0..n).map(|_| UnsafeCell::new(0)).collect())
    }
    fn set(&self, k: usize, v: usize) {
        self.0[k].with_mut(|p| unsafe { *p = v });
    }
    fn get(&self, k: usize) -> usize {
        self.0[k].with(|p| unsafe { *p })
    }
}

/// A region of `threads` threads: the workers on loom threads, `lead` on this one (as the
/// leader, with the stop guard), then the workers joined.
fn region(threads: usize, lead: impl FnOnce(&Team)) {
    let shared = Arc::new(Shared::new(threads));
    let workers: Vec<_> = (1..threads)
        .map(|i| {
            let s = shared.clone();
            loom::thread::spawn(move || work(&s, i))
        })
        .collect();
    {
        let _stop = StopOnDrop(&shared);
        lead(&Team::lead(&shared));
    }
    for w in workers {
        w.join().unwrap();
    }
}

fn builder(preemptions: usize) -> loom::model::Builder {
    let mut b = loom::model::Builder::new();
    b.preemption_bound = Some(preemptions);
    b
}

/// Two jobs on two threads, each block writing its cell before a barrier and reading the
/// other's after it; the second job's writes follow the first job's reads (the hand-over
/// orders them). The result of each job is the sum of both blocks' values.
#[test]
fn two_jobs_with_a_barrier_on_two_threads() {
    builder(3).check(|| {
        region(2, |team| {
            let cells = Cells::new(2);
            for round in 1..=2 {
                let sum = team.run_reduce(
                    2,
                    0,
                    |k| {
                        cells.set(k, 10 * round + k);
                        team.barrier(k, 2);
                        let other = cells.get(1 - k);
                        assert_eq!(other, 10 * round + 1 - k, "block {k} read block {}'s value before the barrier", 1 - k);
                        cells.get(k) + other
                    },
                    |a, b| a + b,
                );
                assert_eq!(sum, 2 * (20 * round + 1));
            }
        });
    });
}

/// Half barriers: block 1 announces its value ([`Team::arrive`]) and block 0 waits for it
/// ([`Team::wait_for`]) without block 1 waiting for block 0; then a job with no barrier,
/// whose block 1 reads what block 0 wrote in the job before (ordered by the hand-over).
#[test]
fn arrive_and_wait_for_order_one_way() {
    builder(3).check(|| {
        region(2, |team| {
            let cells = Cells::new(2);
            team.run(2, &|k| {
                if k == 1 {
                    cells.set(1, 7);
                }
                let ticket = team.arrive(k, 2);
                if k == 0 {
                    team.wait_for(1, ticket);
                    assert_eq!(cells.get(1), 7);
                    cells.set(0, 8);
                }
            });
            team.run(2, &|k| {
                if k == 1 {
                    assert_eq!(cells.get(0), 8);
                }
            });
        });
    });
}

/// Three threads, one job with a barrier: every block sees both others' writes, and the
/// leader returns only after both workers finished. Minutes of checking even with one
/// preemption: run by `cargo test --release --test team_loom -- --ignored`.
#[test]
#[ignore]
fn a_barrier_of_three_threads() {
    builder(1).check(|| {
        region(3, |team| {
            let cells = Cells::new(3);
            team.run(3, &|k| {
                cells.set(k, k + 1);
                team.barrier(k, 3);
                let seen: usize = (0..3).filter(|&j| j != k).map(|j| cells.get(j)).sum();
                assert_eq!(seen, 6 - (k + 1));
            });
            assert_eq!((0..3).map(|j| cells.get(j)).sum::<usize>(), 6);
        });
    });
}

/// A leader that publishes no job: the workers, asleep or spinning, leave when it stops.
#[test]
fn workers_leave_when_the_leader_stops() {
    builder(3).check(|| region(3, |_| {}));
}
