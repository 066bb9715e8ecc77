use boil_core::{presets, surface::Grid, waves::{self, Waves, WaveMethod}, Simulation};
use std::time::Instant;
fn main() {
    let scene = presets::get("paper").unwrap().unwrap();
    let mut sim = Simulation::new(scene.clone()).unwrap();
    while sim.time() < 5.8 { sim.step(); }
    let v = sim.waves();
    let m: usize = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(v.x.len()).min(v.x.len());
    let o: usize = std::env::args().nth(3).map(|s| s.parse().unwrap()).unwrap_or(0);
    let m = (o + m).min(v.x.len());
    let w = Waves { x: v.x[o..m].to_vec(), z: v.z[o..m].to_vec(), size: v.size[o..m].to_vec(), tau: v.tau[o..m].to_vec(),
        height: v.height[o..m].to_vec(), width: v.width[o..m].to_vec(), radius: v.radius[o..m].to_vec() };
    let grid = Grid::over(&scene.container, scene.surface.nx as usize, scene.surface.nz as usize);
    let mut out = vec![0.0f32; grid.len()];
    let threads: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(1);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let mut sum = waves::WaveSum::default();
    pool.install(|| {
        out.fill(0.0); sum.accumulate(&w, 1, &grid, WaveMethod::Annulus, &mut out);
        for _ in 0..50 { out.fill(0.0); sum.accumulate(&w, 1, &grid, WaveMethod::Annulus, &mut out); }
        let n = 2000;
        let t = Instant::now();
        for _ in 0..n { out.fill(0.0); sum.accumulate(&w, 1, &grid, WaveMethod::Annulus, &mut out); }
        let dt = t.elapsed().as_secs_f64() / n as f64;
        let mut slow = vec![0.0f32; grid.len()];
        waves::accumulate(&w, 1, &grid, WaveMethod::EveryNode, &mut slow);
        let same = out.iter().zip(&slow).all(|(a, b)| a.to_bits() == b.to_bits());
        println!("{} waves, {threads} threads: {:.3} ms per pass, equal to every-node: {same}", w.len(), dt * 1e3);
    });
}
