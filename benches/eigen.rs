//! `cargo bench --bench eigen`: the light motorcycle's 21 × 21 state matrix at the 15 m/s
//! straight trim — time of one linearization of f_reduced (and its heap allocations), of one
//! balanced eigendecomposition ([`wobble::analysis::eigen::eigen`]) and of one bare, unbalanced
//! faer decomposition of the same matrix.

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use wobble::analysis::eigen::{eigen, eigen_unbalanced};
use wobble::analysis::linearize::{linearize_straight, Jacobians, Linearization};
use wobble::analysis::trim::straight_trim;
use wobble::model::MotorcycleModel;
use wobble::vehicle::{load, VehicleSpec};

#[path = "support/timing.rs"]
mod timing;
use timing::time;

/// The system allocator, counting allocations.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("vehicles/light-motorcycle.toml");
    let spec = match load(&path, &[]).expect("the light motorcycle loads") {
        VehicleSpec::Motorcycle(m) => m,
        VehicleSpec::Benchmark(_) => panic!("expected a motorcycle"),
    };
    let model = MotorcycleModel::new(&spec).expect("model builds");
    let trim = straight_trim(&model, 15.0).expect("trim at 15 m/s");
    let mut lin = || -> Linearization {
        linearize_straight(&model, &trim, Jacobians::StatesAndInputs).expect("linearize")
    };
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let l = lin();
    let allocs = ALLOCATIONS.load(Ordering::Relaxed) - before;
    let a = l.a.clone();
    let (t_lin, t_lin_min) = time(200, &mut lin);
    let (t_bal, t_bal_min) = time(2000, || eigen(&a).expect("eigen"));
    let (t_unb, t_unb_min) = time(2000, || eigen_unbalanced(&a).expect("eigen_unbalanced"));
    let (t_faer, t_faer_min) = {
        let m = faer::Mat::<f64>::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]);
        time(2000, || m.eigen().expect("faer eigen"))
    };
    println!(
        "light motorcycle, 15 m/s, A {} x {}, B {} x {}",
        a.nrows(),
        a.ncols(),
        l.b.nrows(),
        l.b.ncols()
    );
    println!(
        "linearize (2 x 2 x 25 = 100 f_reduced calls, h and h/2): median {t_lin:8.1} us, min {t_lin_min:8.1} us, {allocs} heap allocations per call"
    );
    println!(
        "balanced eigen (balance + faer + unscale/normalise): median {t_bal:8.1} us, min {t_bal_min:8.1} us"
    );
    println!(
        "unbalanced eigen (faer + normalise):                 median {t_unb:8.1} us, min {t_unb_min:8.1} us"
    );
    println!(
        "bare faer Mat::eigen:                                median {t_faer:8.1} us, min {t_faer_min:8.1} us"
    );
}
