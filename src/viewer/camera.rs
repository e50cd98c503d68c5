//! Orbit camera: left-drag orbits, right- or middle-drag pans, the wheel zooms, `F` frames the
//! model again, `C` toggles following the vehicle along the road. Angles are about the model's z axis (up), so the horizon stays level.

use super::draw::to_bevy;
use super::panel::UiState;
use super::View;
use bevy::input::mouse::{AccumulatedMouseMotion, AccumulatedMouseScroll, MouseScrollUnit};
use bevy::prelude::*;

/// The orbit state (model coordinates).
#[derive(Component, Debug, Clone)]
pub struct Orbit {
    /// Point looked at.
    pub focus: nalgebra::Vector3<f64>,
    /// Azimuth from +x towards +y, rad.
    pub yaw: f64,
    /// Elevation, rad.
    pub pitch: f64,
    /// Distance, m.
    pub distance: f64,
    /// The framing `F` returns to.
    pub home: (nalgebra::Vector3<f64>, f64),
    /// Following: the followed link's last position (x, y move the focus and the home).
    pub follow: Option<nalgebra::Vector3<f64>>,
}

impl Orbit {
    fn transform(&self) -> Transform {
        let (cp, sp) = (self.pitch.cos(), self.pitch.sin());
        let dir = nalgebra::Vector3::new(cp * self.yaw.cos(), cp * self.yaw.sin(), sp);
        let eye = self.focus + dir * self.distance;
        Transform::from_translation(to_bevy(&eye)).looking_at(to_bevy(&self.focus), Vec3::Y)
    }
}

/// A sphere (centre, radius) around the visuals of the model in its design pose (the framing
/// does not depend on the start sliders).
fn bounds(view: &View) -> (nalgebra::Vector3<f64>, f64) {
    use crate::model::Geometry;
    let mut pts = Vec::new();
    let design = view.model.design_poses();
    for (l, link) in view.model.links.iter().enumerate() {
        let pose = &design[l];
        pts.push((pose.translation.vector, 0.0));
        for s in &link.visuals {
            let size = match &s.geometry {
                Geometry::Box { size } => 0.5 * nalgebra::Vector3::from(*size).norm(),
                Geometry::Cylinder { radius, length } => {
                    (radius * radius + 0.25 * length * length).sqrt()
                }
                Geometry::Capsule { radius, length } => 0.5 * length + radius,
                Geometry::Sphere { radius } => *radius,
                Geometry::Mesh { .. } => 0.0,
            };
            pts.push(((pose * s.origin).translation.vector, size));
        }
    }
    let n = pts.len().max(1) as f64;
    let centre = pts
        .iter()
        .fold(nalgebra::Vector3::zeros(), |a, (p, _)| a + p)
        / n;
    let radius = pts
        .iter()
        .map(|(p, r)| (p - centre).norm() + r)
        .fold(0.0, f64::max)
        .max(0.3);
    (centre, radius)
}

/// Spawns the camera framing the model's design pose (from ahead, slightly right, and above),
/// without anti-aliasing (multisampling quadruples the software renderer's cost).
pub fn spawn(mut commands: Commands, view: Res<View>) {
    let (centre, radius) = bounds(&view);
    // The bounding sphere fills the 45° vertical field of view: d = r / sin(22.5°).
    let distance = 1.1 * radius / (std::f64::consts::PI / 8.0).sin();
    let orbit = Orbit {
        focus: centre,
        yaw: -0.45,
        pitch: 0.3,
        distance,
        home: (centre, distance),
        follow: view.follow.map(|l| view.poses[l].translation.vector),
    };
    commands.spawn((Camera3d::default(), Msaa::Off, orbit.transform(), orbit));
}

/// Mouse and keyboard control.
pub fn control(
    ui: Res<UiState>,
    buttons: Res<ButtonInput<MouseButton>>,
    keys: Res<ButtonInput<KeyCode>>,
    motion: Res<AccumulatedMouseMotion>,
    scroll: Res<AccumulatedMouseScroll>,
    view: Res<View>,
    mut q: Query<(&mut Orbit, &mut Transform)>,
) {
    let Ok((mut o, mut tf)) = q.single_mut() else {
        return;
    };
    if keys.just_pressed(KeyCode::KeyC) {
        o.follow = match (o.follow, view.follow) {
            (None, Some(l)) => Some(view.poses[l].translation.vector),
            _ => None,
        };
    }
    if let (Some(last), Some(l)) = (o.follow, view.follow) {
        let now = view.poses[l].translation.vector;
        let d = nalgebra::Vector3::new(now.x - last.x, now.y - last.y, 0.0);
        o.focus += d;
        o.home.0 += d;
        o.follow = Some(now);
    }
    let d = motion.delta;
    if !ui.pointer_over_panel {
        if buttons.pressed(MouseButton::Left) {
            o.yaw -= d.x as f64 * 0.008;
            o.pitch = (o.pitch + d.y as f64 * 0.008).clamp(-1.5, 1.5);
        }
        if buttons.pressed(MouseButton::Right) || buttons.pressed(MouseButton::Middle) {
            // Pan in the view plane.
            let (cy, sy) = (o.yaw.cos(), o.yaw.sin());
            let right = nalgebra::Vector3::new(-sy, cy, 0.0);
            let up =
                nalgebra::Vector3::new(-o.pitch.sin() * cy, -o.pitch.sin() * sy, o.pitch.cos());
            // Drag the scene with the pointer: the focus moves against the pointer sideways and
            // with it vertically (screen y grows downwards).
            let k = o.distance * 0.0015;
            o.focus += (-right * d.x as f64 + up * d.y as f64) * k;
        }
        let s = match scroll.unit {
            MouseScrollUnit::Line => scroll.delta.y as f64,
            MouseScrollUnit::Pixel => scroll.delta.y as f64 / 40.0,
        };
        if s != 0.0 {
            o.distance = (o.distance * (-0.1 * s).exp()).clamp(0.05, 500.0);
        }
    }
    if keys.just_pressed(KeyCode::KeyF) {
        (o.focus, o.distance) = o.home;
    }
    *tf = o.transform();
}
