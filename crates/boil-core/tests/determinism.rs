//! Same scene and seed give the same bits: across runs, across thread
//! counts, and with the naive reference methods in place of the fast ones.

mod common;
use boil_core::{MergeMethod, Methods, Simulation, WaveMethod};
use common::{fingerprint, preset, steps};

fn run(threads: usize, methods: Methods, n: usize) -> Vec<u32> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let mut sim = Simulation::new(preset("default")).unwrap();
        sim.set_methods(methods);
        steps(&mut sim, n);
        assert!(sim.totals().popped_bubbles > 0, "the run must reach popping to test anything");
        fingerprint(&sim)
    })
}

#[test]
fn same_seed_same_bits_on_one_and_two_threads() {
    let one = run(1, Methods::default(), 150);
    let two = run(2, Methods::default(), 150);
    let again = run(2, Methods::default(), 150);
    assert_eq!(two, again, "two runs on two threads differ");
    assert_eq!(one, two, "one thread and two threads differ");
}

#[test]
fn naive_references_give_the_same_bits_as_the_fast_paths() {
    let fast = run(2, Methods::default(), 150);
    let naive = Methods { merge: MergeMethod::AllPairs, waves: WaveMethod::EveryNode, ..Methods::default() };
    assert_eq!(fast, run(2, naive, 150));
}

#[test]
fn different_seeds_differ() {
    let mut a = Simulation::new(preset("default")).unwrap();
    let mut scene = preset("default");
    scene.seed = 2;
    let mut b = Simulation::new(scene).unwrap();
    steps(&mut a, 30);
    steps(&mut b, 30);
    assert_ne!(fingerprint(&a), fingerprint(&b));
}

#[test]
fn kept_gaps_give_the_all_pairs_bits_in_a_vat() {
    // A vat of bubbles rising side by side, where most steps search only
    // the bubbles that drifted since the gaps were measured (the bubbles
    // fill the vat and pop within the run).
    let run = |threads: usize, merge: MergeMethod| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut sim = Simulation::new(preset("vat_1e3")).unwrap();
            sim.set_methods(Methods { merge, ..Methods::default() });
            steps(&mut sim, 420);
            assert!(sim.totals().merges > 100 && sim.totals().popped_bubbles > 100, "{:?}", sim.totals());
            fingerprint(&sim)
        })
    };
    let hash = run(2, MergeMethod::Hash);
    assert_eq!(hash, run(1, MergeMethod::Hash), "one thread and two threads differ");
    assert_eq!(hash, run(2, MergeMethod::AllPairs), "the hash and all pairs differ");
}
