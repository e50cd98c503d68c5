//! The Bevy scene viewer (`truckdyn view`, cargo feature `viewer`).
//!
//! The viewer draws the engine-agnostic [`Model`] from its URDF visuals and shows it in one of
//! three modes:
//! - **live**: the scene's Rapier world stepped on its own thread ([`physics`]) at its fixed
//!   step, paced to wall-clock time; the renderer copies the latest poses into transforms;
//! - **kinematics**: sliders for wheel travel, roll and rack move the linkage through the exact
//!   loop-closure solver ([`crate::kinematics::rig`]), with toe, camber and track change shown;
//! - **replay**: a recorded run (`poses.csv` and `timeseries.csv` from `truckdyn run`) with a
//!   time slider.
//!
//! Bevy is y-up; the model is ISO 8855 (z up). One root entity carries the change of basis
//! (a −90° rotation about x), so every link transform below it is in model coordinates.

mod camera;
mod draw;
mod panel;
pub mod physics;

use crate::cli::view::ViewArgs;
use crate::error::{Error, Result};
use crate::kinematics::rig::{Readout, Rig, Sliders};
use crate::kinematics::solver::Solver;
use crate::model::{load, LoadOptions};
use crate::model::{Model, Pose};
use crate::scene::Scene;
use crate::sim::replay::{PoseTrack, ProbeTrack};
use bevy::prelude::*;
use bevy::window::WindowResolution;
use bevy_egui::{EguiPlugin, EguiPrimaryContextPass};
use physics::{ElementLine, Live};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// What the viewer shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Live simulation of the scene.
    Live,
    /// Kinematic sliders.
    Kinematics,
    /// Replay of a recorded run.
    Replay,
}

/// The kinematic rig with its solver and slider state.
pub struct Kin {
    /// The solver (over the leaked model).
    pub solver: Solver<'static>,
    /// The rig.
    pub rig: Rig,
    /// Slider values.
    pub sliders: Sliders,
    /// The values last solved.
    pub solved: Option<Sliders>,
    /// The readout at the solved position.
    pub readout: Option<Readout>,
    /// The last solver failure.
    pub error: Option<String>,
}

/// A recorded run.
pub struct Replay {
    /// Link poses.
    pub poses: PoseTrack,
    /// Probe values, when `timeseries.csv` is there.
    pub probes: Option<ProbeTrack>,
    /// Current time, s.
    pub t: f64,
    /// Playing.
    pub playing: bool,
    /// Speed.
    pub speed: f64,
}

/// Frame-time statistics (printed on exit).
#[derive(Debug, Clone, Default)]
pub struct FrameStats {
    /// Frames drawn.
    pub frames: u64,
    /// Sum of frame times after the first 3 frames, s.
    pub sum: f64,
    /// Frames in `sum`.
    pub counted: u64,
    /// Longest frame after the first 3, s.
    pub max: f64,
    /// Simulated and wall-clock seconds of live playing, seconds spent stepping, catch-ups.
    pub physics: Option<(f64, f64, f64, u32)>,
}

/// The viewer state.
#[derive(Resource)]
pub struct View {
    /// The model.
    pub model: &'static Model,
    /// Current mode.
    pub mode: Mode,
    /// Link poses shown.
    pub poses: Vec<Pose>,
    /// Force elements shown.
    pub lines: Vec<ElementLine>,
    /// Loop-closure points shown.
    pub closures: Vec<physics::Closure>,
    /// Probe values shown.
    pub probes: Vec<(String, f64)>,
    /// Time shown, s.
    pub t: f64,
    /// Live simulation.
    pub live: Option<Live>,
    /// Kinematic rig.
    pub kin: Option<Kin>,
    /// Replay.
    pub replay: Option<Replay>,
    /// Largest |force| seen, N (the colour scale).
    pub force_scale: f64,
    /// Ground height, m.
    pub ground_z: f64,
    /// Frame statistics shared with the caller.
    pub stats: Arc<Mutex<FrameStats>>,
    /// The latest error to show.
    pub message: Option<String>,
    /// Unpause the live simulation at the first frame.
    pub start_playing: bool,
}

/// `--screenshot` plan. The first frames can be blank while the renderer still compiles its
/// pipelines (longer under load), so captures repeat until the picture is ready: not a single
/// colour, and — for a still scene (kinematics, paused replay) — equal to the capture before it;
/// a moving scene takes the second non-blank capture.
#[derive(Resource)]
struct ScreenshotPlan {
    frames: u32,
    path: PathBuf,
    still: bool,
    shot: Arc<Mutex<Shot>>,
    next_frame: u64,
    /// Consecutive rendered frames with no render pipeline still compiling.
    ready: Arc<std::sync::atomic::AtomicU32>,
    started: std::time::Instant,
    requested_at: Option<std::time::Instant>,
}

/// Give up on a screenshot after this long, s.
const SCREENSHOT_TIMEOUT_S: u64 = 180;

/// The state of the captures.
#[derive(Default)]
struct Shot {
    pending: bool,
    attempts: u32,
    previous: Option<Vec<u8>>,
    non_blank: u32,
    saved: Option<std::result::Result<(), String>>,
}

fn load_model(a: &ViewArgs) -> Result<(Model, Option<Scene>)> {
    match (&a.scene, &a.urdf) {
        (Some(s), _) => {
            let scene = Scene::load(s)?;
            Ok((scene.model.clone(), Some(scene)))
        }
        (None, Some(u)) => Ok((
            load(
                u,
                &LoadOptions {
                    overrides: a.set.clone(),
                },
            )?,
            None,
        )),
        (None, None) => Err(Error::Input(
            "view: give a scene file or --urdf FILE".into(),
        )),
    }
}

/// Elements and closures from the shown link poses (kinematics and replay: no forces).
fn geometry_from_poses(view: &mut View) {
    (view.lines, view.closures) = physics::geometry(view.model, &view.poses);
}

/// Builds the state from the flags; every input error is reported here, before a window opens.
fn prepare(a: &ViewArgs, stats: Arc<Mutex<FrameStats>>) -> Result<View> {
    let (model, scene) = load_model(a)?;
    for n in &model.notes {
        eprintln!("note: {n}");
    }
    let model: &'static Model = Box::leak(Box::new(model));
    let rig = match (&a.wheels, &a.rack_joint) {
        (None, None) => Rig::find(model),
        (w, r) => {
            // Without --wheels: the usual wheel names that exist in the model.
            let default = Rig::default_wheels(model).join(",");
            let names: Vec<String> = w
                .clone()
                .unwrap_or(default)
                .split(',')
                .map(|s| s.trim().to_string())
                .filter(|s| !s.is_empty())
                .collect();
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            Some(Rig::new(model, &refs, r.as_deref())?)
        }
    };
    let replay = match &a.replay {
        Some(dir) => {
            let poses = PoseTrack::read(&dir.join("poses.csv"), model)?;
            let ts = dir.join("timeseries.csv");
            let probes = if ts.exists() {
                Some(ProbeTrack::read(&ts)?)
            } else {
                None
            };
            let (t0, t1) = poses.span();
            let t = a.time.unwrap_or(t0);
            if !(t0..=t1).contains(&t) {
                return Err(Error::Input(format!(
                    "--time = {t} s is outside the recording ({t0} … {t1} s)"
                )));
            }
            Some(Replay {
                poses,
                probes,
                t,
                playing: !a.paused,
                speed: a.speed,
            })
        }
        None => None,
    };
    let mode = match a.mode.as_deref() {
        Some("live") => Mode::Live,
        Some("kinematics") => Mode::Kinematics,
        Some("replay") => Mode::Replay,
        _ if replay.is_some() => Mode::Replay,
        _ if scene.is_some() => Mode::Live,
        _ => Mode::Kinematics,
    };
    let sliders = Sliders {
        travel_m: a.travel,
        roll_deg: a.roll,
        rack_m: a.rack,
    };
    let kin = rig.map(|rig| Kin {
        solver: Solver::new(model),
        rig,
        sliders,
        solved: None,
        readout: None,
        error: None,
    });
    if mode == Mode::Kinematics {
        match &kin {
            None => {
                return Err(Error::Input(format!(
                    "{}: kinematics mode needs wheel links (wheel_left/wheel_right or --wheels)",
                    model.source
                )))
            }
            Some(k) => {
                if k.rig.wheels.len() < 2 && a.roll != 0.0 {
                    return Err(Error::Input(format!(
                        "--roll needs two wheels; {} has one",
                        model.source
                    )));
                }
                if k.rig.rack.is_none() && a.rack != 0.0 {
                    return Err(Error::Input(format!(
                        "--rack needs a rack joint; {} has none",
                        model.source
                    )));
                }
            }
        }
    }
    let ground_z = kin
        .as_ref()
        .map(|k| {
            let poses = model.design_poses();
            k.rig
                .wheels
                .iter()
                .map(|w| {
                    crate::kinematics::characteristics::contact_point(&poses[w.link], w.radius).z
                })
                .fold(f64::INFINITY, f64::min)
        })
        .filter(|z| z.is_finite())
        .unwrap_or(0.0);
    if let Some(s) = &scene {
        // Report a scene that cannot be built now (exit code 2), not later on the thread.
        s.build()?;
    }
    let mut kin = kin;
    let mut start_poses = model.design_poses();
    if let (Some(k), Mode::Kinematics) = (kin.as_mut(), mode) {
        let r = k.rig.solve(&mut k.solver, &k.sliders).map_err(|e| {
            Error::Input(format!(
                "--travel {} / --roll {} / --rack {}: the linkage cannot reach this position: {e}",
                a.travel, a.roll, a.rack
            ))
        })?;
        k.readout = Some(r);
        k.solved = Some(k.sliders);
        start_poses = k.solver.poses();
    }
    // The live clock starts with the first frame (the first frames can take seconds).
    let live = match (&scene, mode) {
        (Some(s), Mode::Live) => Some(Live::start(s.clone(), false, a.speed)),
        _ => None,
    };
    let mut view = View {
        model,
        mode,
        poses: start_poses,
        start_playing: mode == Mode::Live && !a.paused,
        lines: Vec::new(),
        closures: Vec::new(),
        probes: Vec::new(),
        t: 0.0,
        live,
        kin,
        replay,
        force_scale: 1.0,
        ground_z,
        stats,
        message: None,
    };
    geometry_from_poses(&mut view);
    Ok(view)
}

/// Brings the shown state up to date for the current mode (every frame).
fn advance(mut view: ResMut<View>, time: Res<Time>) {
    let view = &mut *view;
    match view.mode {
        Mode::Live => {
            let Some(live) = &view.live else { return };
            if std::mem::take(&mut view.start_playing) {
                live.control(|c| c.playing = true);
            }
            if live.stopped() {
                let msg = live.shared.lock().ok().and_then(|s| s.error.clone());
                view.message = Some(msg.unwrap_or_else(|| "the physics thread has stopped".into()));
                return;
            }
            let Ok(s) = live.shared.lock() else {
                view.message = Some("the physics state is poisoned (a thread panicked)".into());
                return;
            };
            if let Some(snap) = &s.snapshot {
                view.t = snap.t;
                view.poses.clone_from(&snap.poses);
                view.lines.clone_from(&snap.lines);
                view.closures.clone_from(&snap.closures);
                view.probes.clone_from(&snap.probes);
            }
            view.message.clone_from(&s.error);
            if let Ok(mut st) = view.stats.lock() {
                st.physics = Some((s.played.0, s.played.1, s.busy, s.lag_events));
            }
            drop(s);
            for l in &view.lines {
                if let Some(f) = l.force {
                    view.force_scale = view.force_scale.max(f.abs());
                }
            }
        }
        Mode::Kinematics => {
            let Some(k) = view.kin.as_mut() else { return };
            if k.solved == Some(k.sliders) {
                return;
            }
            let mut result = k.rig.solve(&mut k.solver, &k.sliders);
            if result.is_err() {
                // A large jump may leave Newton's basin: retry from the design position.
                k.solver = Solver::new(view.model);
                result = k.rig.solve(&mut k.solver, &k.sliders);
            }
            k.solved = Some(k.sliders);
            match result {
                Ok(r) => {
                    k.readout = Some(r);
                    k.error = None;
                    view.poses = k.solver.poses();
                }
                Err(e) => {
                    k.error = Some(e.to_string());
                    k.readout = None;
                    eprintln!("kinematics: {e}");
                }
            }
            view.probes.clear();
            geometry_from_poses(view);
        }
        Mode::Replay => {
            let Some(r) = view.replay.as_mut() else {
                return;
            };
            let (t0, t1) = r.poses.span();
            if r.playing {
                r.t += time.delta_secs_f64() * r.speed;
                if r.t > t1 {
                    r.t = t0;
                }
            }
            let t = r.t.clamp(t0, t1);
            for (l, p) in view.poses.iter_mut().enumerate() {
                if let Some(q) = r.poses.pose(l, t) {
                    *p = q;
                }
            }
            view.probes = r.probes.as_ref().map(|p| p.values(t)).unwrap_or_default();
            view.t = t;
            geometry_from_poses(view);
            if let Some(r) = view.replay.as_ref() {
                for (e, l) in view.lines.iter_mut().enumerate() {
                    l.force = r.poses.force(e, t);
                    if let Some(f) = l.force {
                        view.force_scale = view.force_scale.max(f.abs());
                    }
                }
            }
        }
    }
}

fn frame_stats(view: Res<View>, time: Res<Time>) {
    if let Ok(mut s) = view.stats.lock() {
        s.frames += 1;
        if s.frames > 3 {
            let dt = time.delta_secs_f64();
            s.sum += dt;
            s.counted += 1;
            s.max = s.max.max(dt);
        }
    }
}

fn screenshot(
    mut commands: Commands,
    mut plan: ResMut<ScreenshotPlan>,
    view: Res<View>,
    mut exit: MessageWriter<AppExit>,
) {
    use bevy::render::view::screenshot::{Screenshot, ScreenshotCaptured};
    let frames = view.stats.lock().map(|s| s.frames).unwrap_or(0);
    let Ok(mut shot) = plan.shot.lock() else {
        return;
    };
    if shot.saved.is_some() {
        exit.write(AppExit::Success);
        return;
    }
    if plan.started.elapsed().as_secs() > SCREENSHOT_TIMEOUT_S {
        shot.saved = Some(Err(format!(
            "no screenshot after {SCREENSHOT_TIMEOUT_S} s (the renderer never got ready)"
        )));
        return;
    }
    if shot.pending {
        // A capture that never arrives is retried.
        if plan
            .requested_at
            .is_some_and(|t| t.elapsed().as_secs() > 20)
        {
            shot.pending = false;
        }
        return;
    }
    let ready = plan.ready.load(std::sync::atomic::Ordering::SeqCst);
    if frames < plan.frames as u64 || frames < plan.next_frame || ready < 5 {
        return;
    }
    shot.pending = true;
    shot.attempts += 1;
    drop(shot);
    plan.next_frame = frames + 3;
    plan.requested_at = Some(std::time::Instant::now());
    let (state, path, still) = (plan.shot.clone(), plan.path.clone(), plan.still);
    commands
        .spawn(Screenshot::primary_window())
        .observe(move |ev: On<ScreenshotCaptured>| {
            let Ok(mut s) = state.lock() else { return };
            s.pending = false;
            let rgb = match ev.image.clone().try_into_dynamic() {
                Ok(d) => d.to_rgb8(),
                Err(e) => {
                    s.saved = Some(Err(format!("screenshot: {e}")));
                    return;
                }
            };
            let raw = rgb.as_raw();
            let blank = raw.chunks(3).all(|p| p == &raw[..3]);
            if !blank {
                s.non_blank += 1;
            }
            let ready = !blank
                && if still {
                    s.previous.as_deref() == Some(raw.as_slice())
                } else {
                    s.non_blank >= 2
                };
            if ready || s.attempts >= 200 {
                if !ready {
                    eprintln!("warning: the picture did not settle; saving the last capture");
                }
                s.saved = Some(
                    rgb.save(&path)
                        .map_err(|e| format!("{}: {e}", path.display())),
                );
            } else {
                s.previous = Some(raw.clone());
            }
        });
}

/// Opens the viewer; returns when its window closes (or after the screenshot).
pub fn run(a: &ViewArgs) -> Result<()> {
    let stats = Arc::new(Mutex::new(FrameStats::default()));
    let view = prepare(a, stats.clone())?;
    let mode = view.mode;
    let title = format!("truckdyn — {}", view.model.name);
    let mut app = App::new();
    app.add_plugins(
        DefaultPlugins
            .set(WindowPlugin {
                primary_window: Some(Window {
                    title,
                    resolution: WindowResolution::new(a.width, a.height),
                    ..default()
                }),
                ..default()
            })
            .set(bevy::log::LogPlugin {
                level: bevy::log::Level::WARN,
                filter: "wgpu=error,naga=warn,bevy_render=warn".into(),
                ..default()
            }),
    )
    .add_plugins(EguiPlugin::default())
    .insert_resource(ClearColor(Color::srgb(0.93, 0.94, 0.96)))
    .insert_resource(panel::UiState {
        hide_frame_time: a.screenshot.is_some(),
        hidden: a.hide_panel,
        ..Default::default()
    })
    .insert_resource(view)
    .add_systems(Startup, (draw::spawn, camera::spawn))
    .add_systems(
        Update,
        (
            advance,
            draw::sync,
            draw::gizmos,
            camera::control,
            frame_stats,
        )
            .chain(),
    )
    .add_systems(EguiPrimaryContextPass, panel::ui);
    let shot = Arc::new(Mutex::new(Shot::default()));
    let ready = Arc::new(std::sync::atomic::AtomicU32::new(0));
    if a.screenshot.is_some() {
        use bevy::render::{render_resource::PipelineCache, Render, RenderApp};
        let r = ready.clone();
        if let Some(render) = app.get_sub_app_mut(RenderApp) {
            render.add_systems(Render, move |cache: Res<PipelineCache>| {
                if cache.waiting_pipelines().next().is_none() {
                    r.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                } else {
                    r.store(0, std::sync::atomic::Ordering::SeqCst);
                }
            });
        }
    }
    if let Some(path) = &a.screenshot {
        let still = match mode {
            Mode::Kinematics => true,
            Mode::Replay => a.paused,
            Mode::Live => false,
        };
        app.insert_resource(ScreenshotPlan {
            frames: a.frames,
            path: path.clone(),
            still,
            shot: shot.clone(),
            next_frame: 0,
            ready: ready.clone(),
            started: std::time::Instant::now(),
            requested_at: None,
        })
        .add_systems(Update, screenshot);
    }
    let exit = app.run();
    if let Ok(s) = stats.lock() {
        if s.counted > 0 {
            let mean = s.sum / s.counted as f64;
            eprintln!(
                "viewer: {} frames, mean frame time {:.1} ms ({:.1} fps), longest {:.1} ms",
                s.frames,
                mean * 1e3,
                1.0 / mean,
                s.max * 1e3
            );
        }
        if let Some((sim_t, wall, busy, lags)) = s.physics {
            eprintln!(
                "physics: simulated {sim_t:.3} s in {wall:.3} s of wall-clock playing \
                 (ratio {:.3} at speed {}), stepping took {busy:.3} s, {lags} catch-ups",
                sim_t / wall.max(1e-9),
                a.speed
            );
        }
    }
    if let Some(path) = &a.screenshot {
        let saved = shot.lock().ok().and_then(|mut s| s.saved.take());
        match saved {
            Some(Ok(())) => eprintln!("wrote {}", path.display()),
            Some(Err(e)) => return Err(Error::Computation(e)),
            None => {
                return Err(Error::Computation(format!(
                    "the screenshot {} was not written (window closed?)",
                    path.display()
                )))
            }
        }
    }
    match exit {
        AppExit::Success => Ok(()),
        AppExit::Error(c) => Err(Error::Computation(format!("the viewer exited with {c}"))),
    }
}
