//! Per-step statistics and run totals, with a timer per phase of the step.

/// The phases of [`crate::Simulation::step`], in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Heating, generation and diffusion of the floor grid.
    Floor = 0,
    /// Finding touching bubbles and merging them.
    Merge = 1,
    /// Detachment, rise, walls and popping.
    Move = 2,
    /// Summing the ring waves (and their images) on the surface grid.
    Waves = 3,
    /// The bubbles' bumps on the surface grid.
    Bumps = 4,
    /// B-spline up-sampling and normals.
    Spline = 5,
}

impl Phase {
    /// Every phase, in step order.
    pub const ALL: [Phase; 6] =
        [Phase::Floor, Phase::Merge, Phase::Move, Phase::Waves, Phase::Bumps, Phase::Spline];

    /// Lower-case name used in stats records and tables.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Floor => "floor",
            Phase::Merge => "merge",
            Phase::Move => "move",
            Phase::Waves => "waves",
            Phase::Bumps => "bumps",
            Phase::Spline => "spline",
        }
    }
}

/// What happened in the last step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Simulated time at the end of the step [s].
    pub time: f64,
    /// Attached bubbles alive.
    pub bubbles_attached: usize,
    /// Free bubbles alive.
    pub bubbles_free: usize,
    /// Waves alive.
    pub waves: usize,
    /// Bubbles generated this step.
    pub generated: usize,
    /// Generations skipped this step because of the bubble cap.
    pub skipped: usize,
    /// Bubbles absorbed by merges this step.
    pub merges: usize,
    /// Bubbles that detached this step.
    pub detached: usize,
    /// Bubbles popped this step.
    pub popped: usize,
    /// Floor temperature (min, mean, max) [°C].
    pub floor_t: (f32, f32, f32),
    /// Coarse surface displacement (min, max) [m].
    pub surface: (f32, f32),
    /// Wall time of each phase [s] (zero where no clock is available, as in
    /// WebAssembly; time the whole step from the host there).
    pub phase_seconds: [f64; 6],
}

impl StepStats {
    /// Total wall time of the step [s].
    pub fn step_seconds(&self) -> f64 {
        self.phase_seconds.iter().sum()
    }
}

/// Counters over the whole run. Vapour is counted in quanta:
/// `generated_quanta == alive_quanta + popped_quanta` always holds.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Totals {
    /// Steps taken.
    pub steps: u64,
    /// Bubbles generated (each one quantum).
    pub generated_quanta: u64,
    /// Quanta in live bubbles.
    pub alive_quanta: u64,
    /// Quanta that left through the surface.
    pub popped_quanta: u64,
    /// Quanta injected from outside ([`crate::Simulation::add_bubble`]).
    pub injected_quanta: u64,
    /// Bubbles popped.
    pub popped_bubbles: u64,
    /// Bubbles absorbed by merges.
    pub merges: u64,
    /// Generations skipped because of the bubble cap.
    pub skipped_generations: u64,
    /// Waves launched (pops and pebbles).
    pub waves_launched: u64,
    /// Waves not launched because of the wave cap.
    pub skipped_waves: u64,
    /// Waves retired.
    pub waves_retired: u64,
}

/// A stopwatch that reads the platform clock where there is one.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Stopwatch {
    #[cfg(not(target_arch = "wasm32"))]
    last: std::time::Instant,
}

impl Stopwatch {
    pub(crate) fn start() -> Self {
        Stopwatch {
            #[cfg(not(target_arch = "wasm32"))]
            last: std::time::Instant::now(),
        }
    }

    /// Seconds since the last lap (or start), and restarts.
    pub(crate) fn lap(&mut self) -> f64 {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let now = std::time::Instant::now();
            let s = (now - self.last).as_secs_f64();
            self.last = now;
            s
        }
        #[cfg(target_arch = "wasm32")]
        {
            0.0
        }
    }
}
