//! `cargo bench --bench eigen`: the light motorcycle's 21 × 21 state matrix at the 15 m/s
//! straight trim — time of one linearization of f_reduced (and its heap allocations), of one
//! balanced eigendecomposition ([`wobble::analysis::eigen::eigen`]) and of one bare, unbalanced
//! faer decomposition of the same matrix.

use wobble::analysis::eigen::{eigen, eigen_unbalanced};
use wobble::analysis::linearize::{linearize_straight, Jacobians, Linearization};
use wobble::analysis::trim::straight_trim;

#[path = "support/timing.rs"]
mod timing;
use timing::time;

#[path = "support/light_motorcycle.rs"]
mod light_motorcycle;
use light_motorcycle::light_motorcycle;

#[path = "support/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations;

fn main() {
    let model = light_motorcycle(&[]);
    let trim = straight_trim(&model, 15.0).expect("trim at 15 m/s");
    let mut lin = || -> Linearization {
        linearize_straight(&model, &trim, Jacobians::StatesAndInputs).expect("linearize")
    };
    let before = allocations();
    let l = lin();
    let allocs = allocations() - before;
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
