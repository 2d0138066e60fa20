//! Timing helper shared by the benches.

use std::hint::black_box;
use std::time::Instant;

/// Median and minimum time (µs) of `f` over `reps` runs after a warm-up.
pub fn time<R>(reps: usize, mut f: impl FnMut() -> R) -> (f64, f64) {
    for _ in 0..reps / 10 + 1 {
        black_box(f());
    }
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let s = Instant::now();
            black_box(f());
            s.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    t.sort_by(f64::total_cmp);
    (t[reps / 2], t[0])
}
