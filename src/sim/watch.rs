//! What the outside sees of a running simulation and how it stops one: a process-wide count
//! of the samples recorded so far (for a progress bar) and a stop request (Ctrl-C), which
//! ends every running integration at its next sample with what it computed, the reason in
//! [`super::history::TimeHistory::stopped`]. Process-wide because a signal is.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

static SAMPLES: AtomicU64 = AtomicU64::new(0);
static STOP: AtomicBool = AtomicBool::new(false);

/// Counts one recorded sample.
pub(super) fn sampled() {
    SAMPLES.fetch_add(1, Ordering::Relaxed);
}

/// The samples recorded by every run of this process so far.
pub fn samples() -> u64 {
    SAMPLES.load(Ordering::Relaxed)
}

/// Asks every running integration to stop at its next sample; true if it had been asked
/// before.
pub fn request_stop() -> bool {
    STOP.swap(true, Ordering::SeqCst)
}

/// Whether a stop was asked for.
pub fn stop_requested() -> bool {
    STOP.load(Ordering::SeqCst)
}
