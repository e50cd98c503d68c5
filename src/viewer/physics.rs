//! The live simulation: the scene's Rapier world stepped on its own thread at its fixed step,
//! paced to wall-clock time × speed, independent of the frame rate. The render loop only reads
//! the latest [`Snapshot`]; a slow renderer never slows the physics down.

use crate::model::{Model, Pose};
use crate::scene::Scene;
use crate::sim::probes::Probe;
use crate::sim::Simulation;
use nalgebra::Vector3;
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// A force element drawn as a line between its attachment points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementLine {
    /// World point on body A, m.
    pub a: Vector3<f64>,
    /// World point on body B, m.
    pub b: Vector3<f64>,
    /// Force along the line, N, positive in compression (pushing the points apart); `None`
    /// when unknown (kinematics mode).
    pub force: Option<f64>,
}

/// A loop closure drawn as its two points (world, m): on body A and on body B.
pub type Closure = (Vector3<f64>, Vector3<f64>);

/// What the renderer shows of one instant.
#[derive(Debug, Clone, Default)]
pub struct Snapshot {
    /// Time, s.
    pub t: f64,
    /// World pose of every link.
    pub poses: Vec<Pose>,
    /// Force elements.
    pub lines: Vec<ElementLine>,
    /// Loop closures: world points on body A and body B.
    pub closures: Vec<Closure>,
    /// Probe columns and values.
    pub probes: Vec<(String, f64)>,
}

/// Force-element lines (force unknown) and loop-closure point pairs of `model` at link poses
/// `poses`.
pub fn geometry(model: &Model, poses: &[Pose]) -> (Vec<ElementLine>, Vec<Closure>) {
    let at = |link: usize, local: &Pose| (poses[link] * local).translation.vector;
    let lines = model
        .elements
        .iter()
        .map(|e| ElementLine {
            a: at(e.a.link, &e.a.pose),
            b: at(e.b.link, &e.b.pose),
            force: None,
        })
        .collect();
    let closures = model
        .closures
        .iter()
        .map(|c| {
            (
                (poses[c.body_a] * c.p_a).coords,
                (poses[c.body_b] * c.p_b).coords,
            )
        })
        .collect();
    (lines, closures)
}

impl Snapshot {
    /// The state of a simulation with the probe row `row` (values of `columns`).
    pub fn of(sim: &Simulation, columns: &[String], row: &[f64]) -> Snapshot {
        let m = &sim.model;
        let poses: Vec<Pose> = (0..m.links.len()).map(|l| sim.link_pose(l)).collect();
        let (mut lines, closures) = geometry(m, &poses);
        for (e, l) in lines.iter_mut().enumerate() {
            l.force = Some(sim.element_line_force(e));
        }
        Snapshot {
            t: sim.time(),
            poses,
            lines,
            closures,
            probes: columns.iter().cloned().zip(row.iter().copied()).collect(),
        }
    }
}

/// The physics thread's state as the panel sees and sets it. The panel only changes what the
/// user touched (a click adds one step request, sets `reset` or toggles `playing`); the thread
/// consumes requests and pauses itself at the end of the scene or on a failure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// Running.
    pub playing: bool,
    /// Simulated seconds per wall-clock second.
    pub speed: f64,
    /// Single steps requested and not yet taken.
    pub step_requests: u32,
    /// Rebuild the world at t = 0 (pending).
    pub reset: bool,
    /// Stop the thread.
    pub quit: bool,
}

/// Shared between the physics thread and the viewer.
#[derive(Debug, Default)]
pub struct Shared {
    /// Commands.
    pub control: Option<Control>,
    /// The latest state.
    pub snapshot: Option<Snapshot>,
    /// A failure (divergence, build error); the thread pauses.
    pub error: Option<String>,
    /// Simulated time and wall-clock time while playing, s: equal when the physics keeps real
    /// time (at speed 1).
    pub played: (f64, f64),
    /// Wall time spent inside `step`, s.
    pub busy: f64,
    /// The scene's duration, s (playback stops there).
    pub duration: f64,
    /// Times the physics fell behind wall-clock time by more than 0.25 s and skipped ahead.
    pub lag_events: u32,
}

/// The running physics thread.
pub struct Live {
    /// Shared state.
    pub shared: Arc<Mutex<Shared>>,
    thread: Option<JoinHandle<()>>,
}

impl Live {
    /// Starts the thread on `scene`.
    pub fn start(scene: Scene, playing: bool, speed: f64) -> Live {
        let shared = Arc::new(Mutex::new(Shared {
            control: Some(Control {
                playing,
                speed,
                step_requests: 0,
                reset: false,
                quit: false,
            }),
            duration: scene.spec.run.duration_s,
            ..Default::default()
        }));
        let s2 = shared.clone();
        let thread = std::thread::Builder::new()
            .name("truckdyn-physics".into())
            .spawn(move || {
                // A panic in the engine must not leave a silently frozen picture.
                let s3 = s2.clone();
                let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(move || {
                    physics_loop(scene, s3)
                }));
                if let Err(e) = r {
                    let msg = e
                        .downcast_ref::<String>()
                        .cloned()
                        .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                        .unwrap_or_else(|| "unknown".into());
                    if let Ok(mut s) = s2.lock() {
                        s.error = Some(format!("the physics thread stopped: {msg}"));
                    }
                }
            });
        if let Err(e) = &thread {
            if let Ok(mut s) = shared.lock() {
                s.error = Some(format!("cannot start the physics thread: {e}"));
            }
        }
        Live {
            shared,
            thread: thread.ok(),
        }
    }

    /// Whether the thread has stopped (it only stops on quit, a build error or a panic).
    pub fn stopped(&self) -> bool {
        self.thread.as_ref().is_none_or(|t| t.is_finished())
    }

    /// Applies `f` to the commands.
    pub fn control(&self, f: impl FnOnce(&mut Control)) {
        if let Ok(mut s) = self.shared.lock() {
            if let Some(c) = s.control.as_mut() {
                f(c)
            }
        }
    }
}

impl Drop for Live {
    fn drop(&mut self) {
        self.control(|c| c.quit = true);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// A built world: the simulation, its probes, their column names and the latest probe row.
type World = (Simulation, Vec<Probe>, Vec<String>, Vec<f64>);

fn build(scene: &Scene) -> Result<World, String> {
    let (sim, mut probes) = scene.build().map_err(|e| e.to_string())?;
    let columns: Vec<String> = probes.iter().flat_map(|p| p.columns(&sim)).collect();
    let mut row = Vec::with_capacity(columns.len());
    for p in probes.iter_mut() {
        p.sample(&sim, &mut row);
    }
    Ok((sim, probes, columns, row))
}

fn physics_loop(scene: Scene, shared: Arc<Mutex<Shared>>) {
    let fail = |shared: &Arc<Mutex<Shared>>, e: String| {
        if let Ok(mut s) = shared.lock() {
            s.error = Some(e);
            if let Some(c) = s.control.as_mut() {
                c.playing = false;
            }
        }
    };
    let (mut sim, mut probes, mut columns, mut row) = match build(&scene) {
        Ok(x) => x,
        Err(e) => return fail(&shared, e),
    };
    let duration = scene.spec.run.duration_s;
    let dt = sim.settings.dt;
    // The wall-clock anchor of the current play period: (instant, sim time, speed).
    let mut anchor: Option<(Instant, f64, f64)> = None;
    let mut last_wall: Option<Instant> = None;
    let mut publish = true;
    loop {
        // Take the pending requests (the panel only ever adds to them).
        let Some(ctl) = shared.lock().ok().and_then(|mut s| {
            let c = s.control?;
            if let Some(cm) = s.control.as_mut() {
                cm.step_requests = 0;
                cm.reset = false;
            }
            Some(c)
        }) else {
            return;
        };
        if ctl.quit {
            return;
        }
        if ctl.reset {
            match build(&scene) {
                Ok(x) => (sim, probes, columns, row) = x,
                Err(e) => return fail(&shared, e),
            }
            anchor = None;
            publish = true;
            if let Ok(mut s) = shared.lock() {
                s.error = None;
            }
        }
        let mut todo = ctl.step_requests as u64;
        let mut wall = 0.0;
        if ctl.playing {
            let now = Instant::now();
            let (w0, t0, sp) = *anchor.get_or_insert((now, sim.time(), ctl.speed));
            let (w0, t0, sp) = if sp != ctl.speed {
                anchor = Some((now, sim.time(), ctl.speed));
                (now, sim.time(), ctl.speed)
            } else {
                (w0, t0, sp)
            };
            let mut behind = t0 + sp * (now - w0).as_secs_f64() - sim.time();
            if behind > 0.25 * sp.max(1.0) {
                // Cannot keep up: skip ahead in wall time instead of accumulating lag.
                anchor = Some((now, sim.time(), ctl.speed));
                behind = 0.0;
                if let Ok(mut s) = shared.lock() {
                    s.lag_events += 1;
                }
            }
            todo += (behind.max(0.0) / dt).floor() as u64;
            if let Some(last) = last_wall {
                wall = (now - last).as_secs_f64();
            }
            last_wall = Some(now);
        } else {
            anchor = None;
            last_wall = None;
        }
        let started = Instant::now();
        let t_before = sim.time();
        let mut stepped = 0u64;
        while stepped < todo {
            if sim.time() >= duration - 0.5 * dt {
                // End of the scene: stop.
                if let Ok(mut s) = shared.lock() {
                    if let Some(c) = s.control.as_mut() {
                        c.playing = false;
                    }
                }
                anchor = None;
                break;
            }
            if let Err(e) = sim.step() {
                fail(&shared, e.to_string());
                break;
            }
            row.clear();
            for p in probes.iter_mut() {
                p.sample(&sim, &mut row);
            }
            if let Some(i) = row.iter().position(|v| !v.is_finite()) {
                fail(
                    &shared,
                    format!(
                        "t = {:.4} s: probe column `{}` is not finite (diverged)",
                        sim.time(),
                        columns[i]
                    ),
                );
                break;
            }
            stepped += 1;
            publish = true;
            if started.elapsed() > Duration::from_millis(30) {
                break;
            }
        }
        let busy = started.elapsed().as_secs_f64();
        if let Ok(mut s) = shared.lock() {
            if ctl.playing {
                s.played.0 += sim.time() - t_before;
                s.played.1 += wall;
            }
            s.busy += busy;
            if publish {
                s.snapshot = Some(Snapshot::of(&sim, &columns, &row));
                publish = false;
            }
        }
        if stepped == 0 {
            std::thread::sleep(Duration::from_millis(2));
        }
    }
}
