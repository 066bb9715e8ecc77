//! `boil bench`: the project's benchmark. Each benchmark scene is warmed up
//! to its working state, then the same state (cloned) is stepped with every
//! configuration: the fast paths on each thread count, and the naive
//! references (all-pairs merging, every-node waves) on all threads. Ratios
//! are therefore measured in one run, on one state.

use crate::cli::BenchArgs;
use crate::error::{Error, Result};
use boil_core::{MergeMethod, Methods, Phase, Simulation, WaveMethod};
use std::fmt::Write as _;
use std::time::Instant;

/// A benchmark scene: the preset and when its warm-up is done.
struct Spec {
    name: &'static str,
    /// The preset it starts from.
    preset: &'static str,
    /// Pebbles dropped per second at scattered places, with the burners
    /// off (0: the preset as it is). A pebble digs the same cavity as a
    /// pop, so these rows time the surface at a set pop rate.
    pebbles_per_s: f64,
    /// What the scene stresses.
    stresses: &'static str,
    /// Bubbles alive that end the warm-up.
    min_bubbles: usize,
    /// Waves alive that end the warm-up.
    min_waves: usize,
    /// Fewest simulated seconds of warm-up.
    min_warmup_s: f64,
    /// Most simulated seconds of warm-up.
    max_warmup_s: f64,
}

const SPECS: &[Spec] = &[
    Spec {
        name: "default",
        preset: "default",
        pebbles_per_s: 0.0,
        stresses: "the calibrated model at a rolling boil: 1,600 active sites, 4,000+ bubbles, 256x256 surface modes and B-spline",
        min_bubbles: 0,
        min_waves: 0,
        min_warmup_s: 3.0,
        max_warmup_s: 3.0,
    },
    Spec {
        name: "pops_1e2",
        preset: "default",
        pebbles_per_s: 1e2,
        stresses: "the default pot's surface, burners off, 1e2 pebble pops a second",
        min_bubbles: 0,
        min_waves: 0,
        min_warmup_s: 1.0,
        max_warmup_s: 1.0,
    },
    Spec {
        name: "pops_1e4",
        preset: "default",
        pebbles_per_s: 1e4,
        stresses: "the default pot's surface, burners off, 1e4 pebble pops a second",
        min_bubbles: 0,
        min_waves: 0,
        min_warmup_s: 1.0,
        max_warmup_s: 1.0,
    },
    Spec {
        name: "paper",
        preset: "paper",
        pebbles_per_s: 0.0,
        stresses: "the paper's set-up at a rolling boil: 2,000 bubbles, 500+ waves, 400x400 B-spline",
        min_bubbles: 1_900,
        min_waves: 500,
        min_warmup_s: 3.0,
        max_warmup_s: 60.0,
    },
    Spec {
        name: "vat_1e3",
        preset: "vat_1e3",
        pebbles_per_s: 0.0,
        stresses: "1e3 live bubbles rising through a 1 m deep vat",
        min_bubbles: 950,
        min_waves: 0,
        min_warmup_s: 4.0,
        max_warmup_s: 30.0,
    },
    Spec {
        name: "vat_1e4",
        preset: "vat_1e4",
        pebbles_per_s: 0.0,
        stresses: "1e4 live bubbles",
        min_bubbles: 9_500,
        min_waves: 0,
        min_warmup_s: 4.0,
        max_warmup_s: 30.0,
    },
    Spec {
        name: "vat_1e5",
        preset: "vat_1e5",
        pebbles_per_s: 0.0,
        stresses: "1e5 live bubbles",
        min_bubbles: 95_000,
        min_waves: 0,
        min_warmup_s: 4.0,
        max_warmup_s: 30.0,
    },
    Spec {
        name: "vat_1e6",
        preset: "vat_1e6",
        pebbles_per_s: 0.0,
        stresses: "1e6 live bubbles",
        min_bubbles: 950_000,
        min_waves: 0,
        min_warmup_s: 4.0,
        max_warmup_s: 30.0,
    },
];

/// Above this many bubbles the all-pairs reference is not timed (its cost
/// grows as n²).
const MAX_REFERENCE_BUBBLES: usize = 20_000;

/// Steps of the untimed throwaway run before the first configuration.
const PRIMING_STEPS: u32 = 10;

/// Steps each configuration takes before its timed steps.
const UNTIMED_STEPS: u32 = 5;

/// One timed configuration.
struct Row {
    scene: String,
    config: String,
    bubbles: f64,
    waves: f64,
    ms_per_step: f64,
    phase_ms: [f64; 6],
}

/// Runs the benchmark.
pub fn bench(args: &BenchArgs) -> Result<()> {
    let specs: Vec<&Spec> = if args.scenes.is_empty() {
        SPECS.iter().collect()
    } else {
        args.scenes
            .iter()
            .map(|n| {
                SPECS.iter().find(|s| s.name == n).ok_or_else(|| {
                    Error(format!(
                        "unknown benchmark scene '{n}': expected one of {}",
                        SPECS.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
                    ))
                })
            })
            .collect::<Result<_>>()?
    };
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let mut threads = if args.threads_list.is_empty() { vec![1, cores] } else { args.threads_list.clone() };
    threads.dedup();
    if let Some(&t) = threads.iter().find(|&&t| t == 0 || t > 1024) {
        return Err(Error(format!("--threads-list: thread counts must be in [1, 1024], got {t}")));
    }
    let max_threads = *threads.iter().max().unwrap_or(&1);
    println!("boil bench: {} timed steps per configuration, {cores} cores available", args.steps);
    let mut rows = Vec::new();
    for spec in specs {
        let mut scene = crate::scene_arg::checked(crate::scene_arg::preset(spec.preset)?, args.allow_large)?;
        if spec.pebbles_per_s > 0.0 {
            scene.heat_sources.clear();
        }
        let mut sim = Simulation::new(scene)?;
        let mut rain = Pebbles::new(spec.pebbles_per_s);
        let warm = pool(max_threads)?.install(|| warm_up(&mut sim, spec, &mut rain));
        println!(
            "\n{} — {}\n  warmed up {:.1} s simulated in {:.1} s: {} bubbles, {} waves",
            spec.name,
            spec.stresses,
            sim.time(),
            warm,
            sim.bubbles().len(),
            sim.waves().len()
        );
        // A throwaway clone first: at 1e6 bubbles the first configuration
        // timed after the warm-up ran its move phase 3x slower than the
        // later ones, whatever its thread count and for more than 5 steps
        // (a memory effect whose cause was not pinned down); with this run
        // every configuration starts from the same warm state.
        time(&sim, spec.name, "priming", max_threads, PRIMING_STEPS, None, &rain)?;
        for &t in &threads {
            let config = format!("fast, {t} thread{}", plural(t));
            let row = time(&sim, spec.name, &config, t, args.steps, None, &rain)?;
            print_row(&row);
            rows.push(row);
        }
        if !args.no_reference {
            let n = sim.bubbles().len();
            let reference =
                Methods { merge: MergeMethod::AllPairs, waves: WaveMethod::EveryNode, ..Methods::default() };
            if n <= MAX_REFERENCE_BUBBLES {
                let steps = (args.steps / 10).max(3);
                let label = format!("naive, {max_threads} thread{}", plural(max_threads));
                let row = time(&sim, spec.name, &label, max_threads, steps, Some(reference), &rain)?;
                print_row(&row);
                let fast = rows.iter().rev().find(|r| {
                    r.scene == spec.name
                        && r.config.ends_with(&format!("{max_threads} thread{}", plural(max_threads)))
                });
                if let Some(f) = fast {
                    println!(
                        "  speed-up over naive: step {:.1}x, merge {:.1}x, waves {:.1}x",
                        row.ms_per_step / f.ms_per_step,
                        row.phase_ms[Phase::Merge as usize] / f.phase_ms[Phase::Merge as usize].max(1e-9),
                        row.phase_ms[Phase::Waves as usize] / f.phase_ms[Phase::Waves as usize].max(1e-9)
                    );
                }
                rows.push(row);
            } else {
                println!("  naive reference skipped: all-pairs merging of {n} bubbles is O(n²)");
            }
        }
    }
    if let Some(path) = &args.markdown {
        crate::output::write_atomic(path, markdown(&rows).as_bytes())?;
        println!("\nMarkdown table written to {}", path.display());
    }
    Ok(())
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

fn pool(threads: usize) -> Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error(format!("cannot start {threads} threads: {e}")))
}

/// Pebbles dropped at a steady rate at scattered places (a fixed LCG, so
/// every configuration gets the same ones).
#[derive(Clone, Debug)]
struct Pebbles {
    per_s: f64,
    owed: f64,
    state: u32,
}

impl Pebbles {
    /// Size of each pebble: radius c2 ∛3, 1.4 mm with the default c2, the
    /// size of a typical popping bubble.
    const SIZE: u32 = 3;

    fn new(per_s: f64) -> Self {
        Pebbles { per_s, owed: 0.0, state: 12345 }
    }

    fn next(&mut self) -> f32 {
        self.state = self.state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (self.state >> 8) as f32 / (1u32 << 24) as f32
    }

    /// Drops this step's pebbles, then steps.
    fn step(&mut self, sim: &mut Simulation) {
        self.owed += self.per_s * sim.scene().time.dt as f64;
        let outline = sim.scene().outline();
        while self.owed >= 1.0 {
            self.owed -= 1.0;
            // Uniform over the water: points outside a round pot's wall are drawn again.
            let (x, z) = loop {
                let (x, z) = (self.next() * outline.width, self.next() * outline.length);
                if outline.contains(x, z) {
                    break (x, z);
                }
            };
            sim.drop_pebble(x, z, Self::SIZE);
        }
        sim.step();
    }
}

/// Steps until the spec's working state; returns the wall seconds taken.
fn warm_up(sim: &mut Simulation, spec: &Spec, rain: &mut Pebbles) -> f64 {
    let start = Instant::now();
    while sim.time() < spec.max_warmup_s
        && (sim.time() < spec.min_warmup_s
            || sim.bubbles().len() < spec.min_bubbles
            || sim.waves().len() < spec.min_waves)
    {
        rain.step(sim);
    }
    start.elapsed().as_secs_f64()
}

/// Steps a clone of `sim` [`UNTIMED_STEPS`] times, then `steps` timed times,
/// on `threads` threads.
fn time(
    sim: &Simulation,
    scene: &str,
    config: &str,
    threads: usize,
    steps: u32,
    methods: Option<Methods>,
    rain: &Pebbles,
) -> Result<Row> {
    let mut s = sim.clone();
    let mut rain = rain.clone();
    if let Some(m) = methods {
        s.set_methods(m);
    }
    let pool = pool(threads)?;
    let (mut bubbles, mut waves, mut phases) = (0.0, 0.0, [0.0f64; 6]);
    // Untimed steps first: a fresh clone's first steps pay for touching its
    // new memory (tens of ms at 1e6 bubbles), which is not the step's cost.
    pool.install(|| (0..UNTIMED_STEPS).for_each(|_| rain.step(&mut s)));
    let start = Instant::now();
    pool.install(|| {
        for _ in 0..steps {
            rain.step(&mut s);
            bubbles += s.bubbles().len() as f64;
            waves += s.waves().len() as f64;
            for (a, b) in phases.iter_mut().zip(s.stats().phase_seconds) {
                *a += b;
            }
        }
    });
    let total = start.elapsed().as_secs_f64();
    let n = steps as f64;
    Ok(Row {
        scene: scene.into(),
        config: config.into(),
        bubbles: bubbles / n,
        waves: waves / n,
        ms_per_step: 1e3 * total / n,
        phase_ms: phases.map(|p| 1e3 * p / n),
    })
}

impl Row {
    /// Cost of the bubble phases (merge and move) per bubble and step \[ns\]:
    /// the figure that must stay flat as the bubble count grows.
    fn ns_per_bubble_step(&self) -> f64 {
        let bubble_ms = self.phase_ms[Phase::Merge as usize] + self.phase_ms[Phase::Move as usize];
        1e6 * bubble_ms / self.bubbles.max(1.0)
    }
}

fn print_row(r: &Row) {
    let phases: Vec<String> =
        Phase::ALL.iter().map(|&p| format!("{} {:.3}", p.name(), r.phase_ms[p as usize])).collect();
    println!(
        "  {:<20} {:>9.3} ms/step  {:>8.0} bubbles {:>6.0} waves  {:>7.1} ns/bubble-step  [{}]",
        r.config,
        r.ms_per_step,
        r.bubbles,
        r.waves,
        r.ns_per_bubble_step(),
        phases.join(", ")
    );
}

fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "| scene | configuration | bubbles | waves | ms/step | bubble ns/bubble-step | floor | merge | move | waves | bumps | spline |\n\
         |---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        let _ = write!(
            s,
            "| {} | {} | {:.0} | {:.0} | {:.3} | {:.1} |",
            r.scene,
            r.config,
            r.bubbles,
            r.waves,
            r.ms_per_step,
            r.ns_per_bubble_step()
        );
        for p in Phase::ALL {
            let _ = write!(s, " {:.3} |", r.phase_ms[p as usize]);
        }
        s.push('\n');
    }
    s
}
