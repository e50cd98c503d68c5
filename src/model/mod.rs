//! The engine-agnostic model: links, joints, loop closures, named frames and force elements,
//! read once from URDF/xacro and shared by the kinematic solver, the Rapier world and the viewer.
//!
//! Nothing here knows about Rapier or Bevy. Poses are nalgebra `Isometry3<f64>`, SI units.

mod attr;
mod drake_ext;
mod element;
mod extensions;
pub mod forward;
mod joint_elements;
mod leaf_element;
mod load;
mod mount_params;
pub mod tir;
mod tyre_element;
pub mod tyre_params;
mod urdf;
mod validate;
pub mod xacro;

pub use element::{
    ElementKind, ElementSpec, LeafSpringSpec, SemiActiveSpec, TyreContact, TyreSpec,
};
pub use load::{expand_file, load, load_str, LoadOptions};
pub use mount_params::MountParams;
pub use xacro::{Arg, Limits, Override};

use crate::error::Location;
use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

/// The XML namespace of truckdyn's URDF extensions (declare `xmlns:truckdyn="..."`).
pub const TRUCKDYN_NS: &str = "https://github.com/truckdyn/truckdyn/urdf";

/// A rigid transform (rotation + translation), f64.
pub type Pose = Isometry3<f64>;

/// A loaded, validated multibody model.
#[derive(Debug, Clone)]
pub struct Model {
    /// `<robot name=..>`.
    pub name: String,
    /// The file it was read from (as the user named it).
    pub source: String,
    /// All links; `links[root]` is fixed to the ground.
    pub links: Vec<Link>,
    /// Tree joints (URDF joints and `drake:joint`s); each link but the root is the child of one.
    pub joints: Vec<Joint>,
    /// Loop closures (`drake:ball_constraint`).
    pub closures: Vec<BallConstraint>,
    /// Named frames (`truckdyn:frame`).
    pub frames: Vec<Frame>,
    /// Suspension hardpoints (`truckdyn:hardpoint`), in declaration order.
    pub hardpoints: Vec<Hardpoint>,
    /// Force elements declared beside the links (`truckdyn:*`).
    pub elements: Vec<ElementSpec>,
    /// Index of the root link (fixed to the ground).
    pub root: usize,
    /// Links in tree order (every parent before its children), root first; filled by
    /// validation, used by every tree walk.
    pub order: Vec<usize>,
    /// The joint whose child each link is (`None` for the root); filled by validation.
    pub parent: Vec<Option<usize>>,
    /// Notes for the user (ignored vendor extensions, open closures, ...), printed on stderr.
    pub notes: Vec<String>,
}

/// A rigid link.
#[derive(Debug, Clone)]
pub struct Link {
    /// Link name.
    pub name: String,
    /// Mass properties; `None` for a massless frame link (only the root or a fixed child).
    pub inertial: Option<Inertial>,
    /// Visual shapes, in the link frame.
    pub visuals: Vec<Shape>,
    /// Collision shapes, in the link frame.
    pub collisions: Vec<Shape>,
    /// Where `<link>` is (file and line, through xacro includes).
    pub at: Location,
}

/// Mass, centre of mass and inertia of a link.
#[derive(Debug, Clone, Copy)]
pub struct Inertial {
    /// Mass, kg.
    pub mass: f64,
    /// Pose of the inertia frame (origin = centre of mass) in the link frame.
    pub origin: Pose,
    /// Inertia tensor about the centre of mass, in the inertia frame, kg m².
    pub inertia: Matrix3<f64>,
}

/// A visual or collision shape.
#[derive(Debug, Clone)]
pub struct Shape {
    /// Pose of the shape in the link frame.
    pub origin: Pose,
    /// The geometry.
    pub geometry: Geometry,
    /// Colour (r, g, b, a in 0..1) when the URDF gives one.
    pub rgba: Option<[f64; 4]>,
}

/// URDF geometry primitives (metres).
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// Box with full edge lengths.
    Box {
        /// Edge lengths x, y, z.
        size: [f64; 3],
    },
    /// Cylinder along the shape's z axis.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Length.
        length: f64,
    },
    /// Capsule along z.
    Capsule {
        /// Radius.
        radius: f64,
        /// Length of the cylindrical part.
        length: f64,
    },
    /// Sphere.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A mesh file (drawn by the viewer where supported).
    Mesh {
        /// File name as written.
        filename: String,
        /// Scale per axis.
        scale: [f64; 3],
    },
}

/// The kind of a tree joint and its degrees of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about `axis`, within limits.
    Revolute,
    /// Rotation about `axis`, unlimited.
    Continuous,
    /// Translation along `axis`.
    Prismatic,
    /// No motion.
    Fixed,
    /// Six degrees of freedom.
    Floating,
    /// Spherical joint (Drake `type="ball"`; URDF `spherical`): three rotations.
    Ball,
    /// Universal joint (Drake): rotation about the joint frame's x axis, then its y axis.
    Universal,
}

impl JointKind {
    /// Number of degrees of freedom the joint adds.
    pub fn dofs(self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => 1,
            JointKind::Fixed => 0,
            JointKind::Floating => 6,
            JointKind::Ball => 3,
            JointKind::Universal => 2,
        }
    }

    /// The name used in files.
    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
            JointKind::Floating => "floating",
            JointKind::Ball => "ball",
            JointKind::Universal => "universal",
        }
    }
}

/// A tree joint between a parent and a child link.
#[derive(Debug, Clone)]
pub struct Joint {
    /// Joint name.
    pub name: String,
    /// Kind.
    pub kind: JointKind,
    /// Parent link index.
    pub parent: usize,
    /// Child link index.
    pub child: usize,
    /// Pose of the joint frame (= child link frame at zero coordinate) in the parent frame.
    pub origin: Pose,
    /// Unit axis in the joint frame (revolute, continuous, prismatic).
    pub axis: Vector3<f64>,
    /// Position limits (rad or m) when given.
    pub limits: Option<[f64; 2]>,
    /// `<mimic>`: this joint's coordinate follows another's.
    pub mimic: Option<Mimic>,
    /// Where the joint is declared.
    pub at: Location,
}

/// URDF `<mimic joint= multiplier= offset=>`: `q = multiplier · q_joint + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mimic {
    /// The joint followed (index into [`Model::joints`]).
    pub joint: usize,
    /// Multiplier.
    pub multiplier: f64,
    /// Offset (rad or m).
    pub offset: f64,
}

/// A loop closure: point P on body A coincides with point Q on body B.
#[derive(Debug, Clone)]
pub struct BallConstraint {
    /// Name (given, or `A__B`).
    pub name: String,
    /// Body A (link index).
    pub body_a: usize,
    /// P in A's frame.
    pub p_a: Point3<f64>,
    /// Body B (link index).
    pub body_b: usize,
    /// Q in B's frame.
    pub p_b: Point3<f64>,
    /// Where the constraint is declared.
    pub at: Location,
}

/// A named frame fixed to a link.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Frame name.
    pub name: String,
    /// The link it is fixed to.
    pub link: usize,
    /// Its pose in the link frame.
    pub pose: Pose,
}

/// A named suspension hardpoint (`<truckdyn:hardpoint name= link= xyz=>`): a design point of a
/// suspension template, given for the left side in the frame of `link` (the chassis). By
/// convention the template takes it from the three xacro properties `NAME_x`, `NAME_y`,
/// `NAME_z`, so a hardpoint table can be read back as property overrides
/// ([`crate::kinematics::hardpoints`]).
#[derive(Debug, Clone)]
pub struct Hardpoint {
    /// Hardpoint name (`lca_front`, `ubj`, ...).
    pub name: String,
    /// The link whose frame the coordinates are in.
    pub link: usize,
    /// Coordinates, m.
    pub point: Point3<f64>,
    /// Where it is declared.
    pub at: Location,
}

/// Where a force element attaches: a frame fixed to a link.
#[derive(Debug, Clone, Copy)]
pub struct Attachment {
    /// Link index.
    pub link: usize,
    /// Attachment frame in the link frame (its origin is the attachment point).
    pub pose: Pose,
}

impl Model {
    /// Index of the link called `name`.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of the joint called `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Index of the force element called `name`.
    pub fn element_index(&self, name: &str) -> Option<usize> {
        self.elements.iter().position(|e| e.name == name)
    }

    /// Sum of all link masses, kg.
    pub fn total_mass(&self) -> f64 {
        self.links
            .iter()
            .filter_map(|l| l.inertial.map(|i| i.mass))
            .sum()
    }

    /// Degrees of freedom of the tree (root fixed).
    pub fn tree_dofs(&self) -> usize {
        self.joints.iter().map(|j| j.kind.dofs()).sum()
    }

    /// Mobility after closures by the Grübler–Kutzbach count (three per ball constraint, one
    /// per `<mimic>`). Redundant constraints make the true mobility higher
    /// (`kinematics::mobility` takes the rank); idle freedoms (a tie rod's spin) are counted as
    /// freedoms.
    pub fn closed_dofs(&self) -> isize {
        let mimics = self.joints.iter().filter(|j| j.mimic.is_some()).count();
        self.tree_dofs() as isize - 3 * self.closures.len() as isize - mimics as isize
    }

    /// `root` and every link below it in the tree, parents before children.
    pub fn subtree(&self, root: usize) -> Vec<usize> {
        let mut out = vec![root];
        let mut k = 0;
        while k < out.len() {
            let p = out[k];
            for j in &self.joints {
                if j.parent == p && !out.contains(&j.child) {
                    out.push(j.child);
                }
            }
            k += 1;
        }
        out
    }

    /// The joint whose child is `link`, if any.
    pub fn parent_joint(&self, link: usize) -> Option<usize> {
        self.parent.get(link).copied().flatten()
    }

    /// World poses of every link at the design configuration (all joint coordinates zero).
    pub fn design_poses(&self) -> Vec<Pose> {
        forward::link_poses(self, &forward::zero_coords(self))
    }
}
