//! The hand-over and barrier protocol of a [`Team`]: what the leader and the workers of one
//! region tell each other through shared memory, and how a thread that waits too long goes
//! to sleep and is woken.
//!
//! This file uses only `super::sync` (atomics, a mutex, a condition variable and the spin
//! budget) and `super::stats`, so that `tests/team_loom.rs` can compile it against loom's
//! types and check every interleaving of small teams; `src/team.rs` compiles it against std.
//!
//! # Signal words
//!
//! Every wait is for an atomic word to reach a value: the job count (`generation`), the
//! count of workers done with the job (`done`), or a block's barrier count. Bit 0 of every
//! such word ([`SLEEPER`]) says that a thread sleeps until the word changes, and every
//! change of a word is a read-modify-write that returns the old value, so the writer sees
//! the bit of any sleeper that set it before the change (read-modify-writes of one word are
//! totally ordered). A waiter
//!
//! 1. spins on the word for [`Spin`]'s budget (a few microseconds), then
//! 2. takes the team's mutex, and while the word is not ready sets the bit with a
//!    compare-exchange against the value it read (a failed exchange means the word changed:
//!    read it again) and waits on the condition variable, which releases the mutex;
//!
//! the writer, when the old value had the bit, takes the mutex and wakes every sleeper
//! (they read their words again). A write that precedes the exchange makes the exchange
//! fail; one that follows it sees the bit and needs the mutex, which the sleeper holds until
//! it waits: no wake-up is lost, and a wait that ends within the spin costs no system call
//! on either side. The abort flag (a block panicked) and the sleepers of other words are
//! woken by an unconditional wake-up on the mutex, which a sleeper checks under it.

use super::sync::{AtomicBool, AtomicPtr, AtomicUsize, Condvar, Mutex, MutexGuard, Ordering, Spin};
use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};

type Job<'a> = &'a (dyn Fn(usize) + Sync);

/// Bit 0 of a signal word: a thread sleeps until the word changes.
const SLEEPER: usize = 1;
/// Bit 1 of `generation`: the leader has left the region.
const STOP: usize = 2;
/// One job in `generation` (above [`STOP`]).
const JOB: usize = 4;
/// One worker in `done` (above [`SLEEPER`]).
const DONE: usize = 2;
/// Bits of a barrier count below the job's epoch: `(epoch << EPOCH_SHIFT) | (count << 1)`,
/// count 1..=63.
const EPOCH_SHIFT: u32 = 7;

/// State shared by the leader and the workers of one region.
pub(crate) struct Shared {
    pub(crate) threads: usize,
    /// Jobs published · [`JOB`] | [`STOP`] | [`SLEEPER`]; the count only the leader changes.
    generation: Padded<AtomicUsize>,
    /// Workers done with the current job · [`DONE`] | [`SLEEPER`] (the leader's).
    done: Padded<AtomicUsize>,
    /// Blocks of the current job.
    blocks: AtomicUsize,
    /// The current job: the address of a [`Job`] on the leader's stack (see [`Team::run`]).
    job: AtomicPtr<()>,
    /// First panic of a worker in the current job.
    panic: Mutex<Option<Box<dyn Any + Send>>>,
    /// Per thread, the barriers its block has passed (see [`Team::arrive`]).
    passed: Box<[Padded<AtomicUsize>]>,
    /// Set when a block of the current job panicked: blocks waiting at a barrier leave it.
    abort: Padded<AtomicBool>,
    /// The current job's number, unique in the process (all teams' jobs are numbered in the
    /// order they start): a barrier count left anywhere by an earlier job, of this team or
    /// another, is smaller than any of this job's.
    epoch: AtomicUsize,
    /// Where threads that waited past their spin sleep.
    sleep: Mutex<()>,
    wake: Condvar,
}

/// Jobs started in the process (see `Shared::epoch`; only unique numbers are needed).
static JOBS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// A value alone on its cache lines.
#[repr(align(128))]
pub(crate) struct Padded<T>(pub(crate) T);

/// What [`Team::wait_for`] waits for (0: nothing, one block or one thread).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ticket(usize);

/// The payload of a block that left a barrier because another block panicked ([`Team::run`]
/// resumes the first real panic instead).
struct Aborted;

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Shared {
    /// The state of a region of `threads` threads (the leader included).
    pub(crate) fn new(threads: usize) -> Shared {
        Shared {
            threads,
            generation: Padded(AtomicUsize::new(0)),
            done: Padded(AtomicUsize::new(0)),
            blocks: AtomicUsize::new(0),
            job: AtomicPtr::new(std::ptr::null_mut()),
            panic: Mutex::new(None),
            passed: (0..threads).map(|_| Padded(AtomicUsize::new(0))).collect(),
            abort: Padded(AtomicBool::new(false)),
            epoch: AtomicUsize::new(0),
            sleep: Mutex::new(()),
            wake: Condvar::new(),
        }
    }

    /// Wait until `ready` returns a value for the word's current value (or for other state
    /// it reads whose writers call [`Shared::wake_all`]): spin, then sleep with the
    /// [`SLEEPER`] bit set (see the module documentation).
    fn wait<T>(&self, word: &AtomicUsize, ready: impl Fn(usize) -> Option<T>) -> T {
        let mut spin = Spin::new();
        loop {
            if let Some(r) = ready(word.load(Ordering::Acquire)) {
                return r;
            }
            if !spin.spin() {
                break;
            }
        }
        let mut g = lock(&self.sleep);
        loop {
            let v = word.load(Ordering::Acquire);
            if let Some(r) = ready(v) {
                return r;
            }
            if v & SLEEPER == 0 && word.compare_exchange(v, v | SLEEPER, Ordering::Acquire, Ordering::Acquire).is_err() {
                continue;
            }
            #[cfg(feature = "team-stats")]
            super::stats::slept();
            g = self.wake.wait(g).unwrap_or_else(|e| e.into_inner());
        }
    }

    /// After a change of a signal word that returned `old`: wake the sleepers if one set
    /// the bit.
    #[inline]
    fn woke(&self, old: usize) {
        if old & SLEEPER != 0 {
            self.wake_all();
        }
    }

    /// Wake every sleeper (under the mutex: a thread between its last check and its wait
    /// holds it).
    fn wake_all(&self) {
        let _g = lock(&self.sleep);
        self.wake.notify_all();
    }

    /// The leader leaves the region: the workers return from [`work`].
    pub(crate) fn stop(&self) {
        let old = self.generation.0.fetch_or(STOP, Ordering::Release);
        self.woke(old);
    }
}

/// Handle of a team for the leader: the thread count and [`Team::run`].
pub(crate) struct Team<'a> {
    shared: Option<&'a Shared>,
    threads: usize,
}

/// Fewest slots for which a job is split into blocks over the threads of a team (below it
/// a block per thread is too short to pay for the hand-over; docs/benchmarks/throughput.md).
pub(crate) const PAR_MIN: usize = 512;

impl Team<'static> {
    /// One thread: jobs run inline.
    pub(crate) const SOLO: Team<'static> = Team { shared: None, threads: 1 };
}

impl<'a> Team<'a> {
    /// The leader's handle of the region `shared`.
    pub(crate) fn lead(shared: &'a Shared) -> Team<'a> {
        Team { shared: Some(shared), threads: shared.threads }
    }
}

impl Team<'_> {
    /// Threads of the team (the leader included).
    #[inline]
    pub(crate) fn threads(&self) -> usize {
        self.threads
    }

    /// Blocks of a job over `n` items: one per thread (at most one per item), or a single
    /// block for one thread or fewer than [`PAR_MIN`] items.
    #[inline]
    pub(crate) fn blocks(&self, n: usize) -> usize {
        if self.threads <= 1 || n < PAR_MIN { 1 } else { n.div_ceil(n.div_ceil(self.threads)) }
    }

    /// Run `job(k)` for every block k < `blocks` (at most the thread count), block k on
    /// thread k, and return when all have finished.
    pub(crate) fn run(&self, blocks: usize, job: &(dyn Fn(usize) + Sync)) {
        let s = match self.shared {
            Some(s) if blocks > 1 => s,
            _ => {
                (0..blocks).for_each(job);
                return;
            }
        };
        assert!(blocks <= s.threads, "a team of {} threads cannot run {blocks} blocks", s.threads);
        // The workers read the job through this address until they report `done`; we wait
        // for that below (also when a block panicked) before `job` goes out of scope.
        let job_ref: Job<'_> = job;
        s.job.store(&job_ref as *const Job<'_> as *mut (), Ordering::Relaxed);
        s.blocks.store(blocks, Ordering::Relaxed);
        s.done.0.store(0, Ordering::Relaxed);
        s.abort.0.store(false, Ordering::Relaxed);
        #[cfg(feature = "team-stats")]
        super::stats::start();
        s.epoch.store(JOBS.fetch_add(1, Ordering::Relaxed) + 1, Ordering::Relaxed);
        // Publish: only the leader changes the count, the workers only add the sleeper bit.
        let g = s.generation.0.load(Ordering::Relaxed);
        let old = s.generation.0.swap(((g >> 2) + 1) * JOB, Ordering::Release);
        s.woke(old);
        #[cfg(feature = "team-stats")]
        let t0 = std::time::Instant::now();
        let mine = catch_unwind(AssertUnwindSafe(|| job(0)));
        if mine.is_err() {
            // Blocks waiting for this one at a barrier leave it.
            s.abort.0.store(true, Ordering::Release);
            s.wake_all();
        }
        #[cfg(feature = "team-stats")]
        let t1 = std::time::Instant::now();
        let workers = s.threads - 1;
        s.wait(&s.done.0, |v| (v / DONE >= workers).then_some(()));
        #[cfg(feature = "team-stats")]
        {
            super::stats::lead(t1 - t0, t1.elapsed());
            super::stats::end();
        }
        s.job.store(std::ptr::null_mut(), Ordering::Relaxed);
        let theirs = lock(&s.panic).take();
        match (mine, theirs) {
            // The leader only left a barrier for a worker's panic: resume that one.
            (Err(p), Some(q)) if p.is::<Aborted>() => resume_unwind(q),
            (Err(p), _) => resume_unwind(p),
            (Ok(()), Some(q)) => resume_unwind(q),
            (Ok(()), None) => {}
        }
    }

    /// Block `block` waits until every block of the current job (`blocks` of them, as passed
    /// to [`Team::run`]) has called this; a no-op for one block or one thread. Everything a
    /// block wrote before the barrier is visible to every block after it.
    ///
    /// The counts live where `count(j)` says (block j's counter, which only block j advances),
    /// e.g. in the cache line that carries what the block tells the others at that barrier,
    /// so that the wait brings the values too. The counters may hold counts of earlier jobs
    /// of any team (they are older than this job's, see `Shared::epoch`), so they can live in
    /// scratch that outlives the team.
    ///
    /// Every block must call it the same number of times on the same counters (all blocks of
    /// a job run at once, block k on thread k, so they can wait for each other). If a block
    /// panics, the others leave the barrier by unwinding too, and the first real panic
    /// reaches the caller.
    pub(crate) fn barrier_on<'c>(&self, block: usize, blocks: usize, count: impl Fn(usize) -> &'c AtomicUsize) {
        let ticket = self.arrive_on(count(block), blocks);
        for j in 0..blocks {
            if j != block {
                self.wait_on(count(j), ticket);
            }
        }
    }

    /// Half a barrier on the team's own counters: block `block` announces that it has reached
    /// this point (everything it wrote before is visible to a block that waits for it with
    /// [`Team::wait_for`] and the returned ticket); it does not wait.
    pub(crate) fn arrive(&self, block: usize, blocks: usize) -> Ticket {
        match self.shared {
            Some(s) => self.arrive_on(&s.passed[block].0, blocks),
            None => Ticket(0),
        }
    }

    /// A barrier on the team's own counters (those of [`Team::arrive`]).
    #[cfg(test)]
    pub(crate) fn barrier(&self, block: usize, blocks: usize) {
        if let Some(s) = self.shared {
            self.barrier_on(block, blocks, |j| &s.passed[j].0);
        }
    }

    fn arrive_on(&self, mine: &AtomicUsize, blocks: usize) -> Ticket {
        let s = match self.shared {
            Some(s) if blocks > 1 => s,
            _ => return Ticket(0),
        };
        // Each block announces its count on its own line and waits for the others' (one
        // transfer each way, no shared counter). Counts of earlier jobs are smaller.
        let epoch = s.epoch.load(Ordering::Relaxed);
        let last = mine.load(Ordering::Relaxed) & !SLEEPER;
        let next = if last >> EPOCH_SHIFT == epoch { last + 2 } else { (epoch << EPOCH_SHIFT) | 2 };
        debug_assert!(next & ((1 << EPOCH_SHIFT) - 2) != 0, "at most 63 barriers per job");
        let old = mine.swap(next, Ordering::Release);
        s.woke(old);
        Ticket(next)
    }

    /// The second half: wait until block `other` has arrived where the caller's `ticket` was
    /// taken (the same count of [`Team::arrive`] calls in this job).
    pub(crate) fn wait_for(&self, other: usize, ticket: Ticket) {
        if let Some(s) = self.shared {
            self.wait_on(&s.passed[other].0, ticket);
        }
    }

    fn wait_on(&self, theirs: &AtomicUsize, ticket: Ticket) {
        let Some(s) = self.shared else { return };
        if ticket.0 == 0 {
            return;
        }
        #[cfg(feature = "team-stats")]
        let t0 = std::time::Instant::now();
        let passed = s.wait(theirs, |v| {
            if v & !SLEEPER >= ticket.0 {
                Some(true)
            } else if s.abort.0.load(Ordering::Acquire) {
                Some(false)
            } else {
                None
            }
        });
        if !passed {
            resume_unwind(Box::new(Aborted));
        }
        #[cfg(feature = "team-stats")]
        super::stats::barrier(t0.elapsed());
    }

    /// [`Team::run`] with a result per block, combined with `combine` in completion order:
    /// `combine` must be commutative and associative for the result to be deterministic.
    pub(crate) fn run_reduce<R: Send>(
        &self,
        blocks: usize,
        identity: R,
        job: impl Fn(usize) -> R + Sync,
        combine: impl Fn(R, R) -> R + Sync,
    ) -> R {
        if self.shared.is_none() || blocks <= 1 {
            return (0..blocks).map(job).fold(identity, combine);
        }
        let acc = Mutex::new(Some(identity));
        self.run(blocks, &|k| {
            let r = job(k);
            let mut g = lock(&acc);
            if let Some(a) = g.take() {
                *g = Some(combine(a, r));
            }
        });
        acc.into_inner().unwrap_or_else(|e| e.into_inner()).expect("every block combined its result")
    }
}

/// The loop of worker `index`: run its block of each published job until the leader leaves.
pub(crate) fn work(s: &Shared, index: usize) {
    let mut seen = 0usize;
    loop {
        let run = s.wait(&s.generation.0, |v| {
            if v / JOB != seen {
                Some(true)
            } else if v & STOP != 0 {
                Some(false)
            } else {
                None
            }
        });
        if !run {
            return;
        }
        seen += 1;
        let p = s.job.load(Ordering::Relaxed) as *const Job<'_>;
        #[cfg(feature = "team-stats")]
        let t0 = std::time::Instant::now();
        let result = if index < s.blocks.load(Ordering::Relaxed) && !p.is_null() {
            // SAFETY: the leader stored the address of its `Job` before publishing the job
            // (Acquire in `wait` above), and keeps it alive until every worker has added
            // itself to `done` below, after its last use here.
            let job: Job<'_> = unsafe { *p };
            catch_unwind(AssertUnwindSafe(|| job(index)))
        } else {
            Ok(())
        };
        #[cfg(feature = "team-stats")]
        super::stats::worker(t0.elapsed());
        if let Err(p) = result {
            if !p.is::<Aborted>() {
                let mut g = lock(&s.panic);
                if g.is_none() {
                    *g = Some(p);
                }
            }
            // Blocks waiting for this one at a barrier leave it.
            s.abort.0.store(true, Ordering::Release);
            s.wake_all();
        }
        let old = s.done.0.fetch_add(DONE, Ordering::Release);
        s.woke(old);
    }
}

/// Stops the workers when the leader leaves the region, also by a panic.
pub(crate) struct StopOnDrop<'a>(pub(crate) &'a Shared);

impl Drop for StopOnDrop<'_> {
    fn drop(&mut self) {
        self.0.stop();
    }
}
