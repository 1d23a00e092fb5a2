//! The memory of a run, measured by counting every allocation, against the
//! prediction made before it ([`driver::estimate`]), and its peak as the
//! number of cells grows (issue 28: the two-goal car at 2000 × 2000 bins
//! grew by a cell's statistics with every finished cell, until killed).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use tempfile::TempDir;

use rec_lambda_sweep::config::Experiment;
use rec_lambda_sweep::driver::{self, BASE_BYTES, NoProgress, RunOptions};
use rec_lambda_sweep::output::parts::plan;

/// The system allocator, counting the bytes live now and their peak.
struct Counting;

static LIVE: AtomicU64 = AtomicU64::new(0);
static PEAK: AtomicU64 = AtomicU64::new(0);

// SAFETY: every call is passed to `System` unchanged; the counters only
// observe the sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract for `layout` is `System`'s.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let live = LIVE.fetch_add(layout.size() as u64, Ordering::Relaxed) + layout.size() as u64;
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by `System` with `layout` (above).
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size() as u64, Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as for `alloc` and `dealloc`.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            let live = LIVE.fetch_add(new_size as u64, Ordering::Relaxed) + new_size as u64;
            PEAK.fetch_max(live, Ordering::Relaxed);
            LIVE.fetch_sub(layout.size() as u64, Ordering::Relaxed);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The counters are the process's: one measurement at a time.
static SERIAL: Mutex<()> = Mutex::new(());

/// The two-goal car on 100 × 100 bins (10 000 states × 5 actions, a 400 kB
/// Q table, per-state statistics of the same order): the cells' memory is
/// far above the test harness's, 16 runs are two chunks, and the episodes
/// are short so that the test is quick (docs/PERFORMANCE.md has its
/// figures).
fn car(cells: usize) -> Experiment {
    let lambdas: Vec<String> = (0..cells).map(|i| format!("{:.2}", i as f64 / cells as f64)).collect();
    let text = format!(
        r#"
name = "car"
environment = {{ kind = "two-goal-mountain-car", bins = [100, 100] }}
agent = {{ alpha = 0.5, gamma = 1.0, lambda = [{}] }}
exploration = {{ policy = "vdbe-softmax", control = "rec-local" }}
run = {{ runs = 16, episodes = 1, max_episode_steps = 200 }}
"#,
        lambdas.join(", ")
    );
    Experiment::from_toml(&text, &[]).unwrap()
}

/// The peak heap of running `experiment` on `threads` threads, above what
/// was live before, and the prediction less its fixed allowance.
fn measure(experiment: &Experiment, threads: usize) -> (u64, u64) {
    measure_in(&TempDir::new().unwrap(), experiment, threads)
}

/// [`measure`], into `out` (which may hold parts to resume from).
fn measure_in(out: &TempDir, experiment: &Experiment, threads: usize) -> (u64, u64) {
    let estimate = driver::estimate(experiment, &plan(experiment, 1), threads, false).unwrap();
    let options = RunOptions::new(out.path()).threads(threads);
    let before = LIVE.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    driver::run(experiment, &options, &NoProgress).unwrap();
    (PEAK.load(Ordering::Relaxed) - before, estimate.bytes - BASE_BYTES)
}

#[test]
fn the_prediction_bounds_the_peak_and_is_not_far_above_it() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    for threads in [1, 2] {
        let (peak, predicted) = measure(&car(4), threads);
        assert!(peak <= predicted, "{threads} thread(s): measured {peak} bytes above the predicted {predicted}");
        // An upper bound (the traces at their longest) that is still a
        // prediction: within 3× of what is used.
        assert!(predicted <= 3 * peak, "{threads} thread(s): predicted {predicted} bytes for a peak of {peak}");
    }
}

#[test]
fn the_peak_does_not_grow_with_the_finished_cells() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (two, _) = measure(&car(2), 2);
    let (eight, _) = measure(&car(8), 2);
    // Four times the cells: the same few in memory at a time (the window
    // of the scheduler, then one cell while the results are written).
    assert!(eight <= two + two / 4, "2 cells: peak {two} bytes; 8 cells: {eight}");
}

/// Resuming used to read every part back into memory at once, and hit the
/// same wall as the run; now it reads their headers, then one part at a
/// time for the result files: a cell's total and the part being read.
#[test]
fn resuming_holds_one_cells_statistics_and_one_part() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (out, experiment) = (TempDir::new().unwrap(), car(8));
    measure_in(&out, &experiment, 2);
    let (resumed, _) = measure_in(&out, &experiment, 2);
    let cell = driver::estimate(&experiment, &plan(&experiment, 1), 2, false).unwrap().largest;
    let one_cell = cell.stats + experiment.runs * cell.per_run;
    // Two cells' worth and one more for the reading's own buffers; all 8
    // parts at once, as before, would be 8.
    assert!(resumed <= 3 * one_cell, "resumed: peak {resumed} bytes; a cell's statistics: {one_cell}");
}
