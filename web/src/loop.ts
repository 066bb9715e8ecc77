// The fixed time step, decoupled from the display: wall time accumulates and
// the simulation takes whole steps of dt, at most maxSteps per frame and
// within a time budget, so a slow display or a slow step slows the animation
// instead of freezing the page (the backlog is dropped, never replayed).

/** Longest frame gap counted [s] (a background tab must not come back to a backlog). */
const MAX_FRAME_GAP = 0.25;
/** Stepping stops for this frame once it has used this much wall time [ms]. */
export const STEP_BUDGET_MS = 24;

export class FixedStep {
  private accumulator = 0;
  private last: number | null = null;
  /** Steps that were due but dropped (the animation ran slow), in total. */
  dropped = 0;

  constructor(public dt: number, public maxSteps = 4, public speed = 1) {}

  /** Steps due at time now [ms]. */
  due(now: number): number {
    const gap = this.last === null ? 0 : Math.min(MAX_FRAME_GAP, (now - this.last) / 1000);
    this.last = now;
    this.accumulator += gap * this.speed;
    const n = Math.floor(this.accumulator / this.dt);
    this.accumulator -= n * this.dt;
    if (n > this.maxSteps) {
      this.dropped += n - this.maxSteps;
      return this.maxSteps;
    }
    return n;
  }

  /** Forgets the backlog (after pause, reset, or when the budget ran out). */
  clear(): void {
    this.accumulator = 0;
  }
}
