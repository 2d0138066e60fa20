//! A second bicycle for tests that must not depend on the benchmark's particular numbers.

/// `--set` overrides of `vehicles/whipple-benchmark.toml`: a heavier, taller rider, a longer
/// wheelbase, less trail, a steeper head and other wheels.
pub const OTHER_BICYCLE: [&str; 18] = [
    "benchmark.w=1.12",
    "benchmark.c=0.055",
    "benchmark.lambda=0.29",
    "benchmark.rR=0.34",
    "benchmark.rF=0.33",
    "benchmark.mR=2.6",
    "benchmark.mB=110.0",
    "benchmark.xB=0.36",
    "benchmark.zB=-1.05",
    "benchmark.IBxx=13.0",
    "benchmark.IByy=14.0",
    "benchmark.IBzz=3.8",
    "benchmark.IBxz=3.0",
    "benchmark.xH=0.95",
    "benchmark.zH=-0.78",
    "benchmark.mH=4.8",
    "benchmark.mF=2.4",
    "benchmark.IFyy=0.22",
];
