//! The standard part of URDF (links, joints, materials), read directly from the XML tree with
//! urdfdom's rules and leniency: a `<geometry>` takes its first child element as the shape and
//! ignores the rest (with a note), `<inertial>` needs `<mass>` and all six `<inertia>` values,
//! unknown elements inside links and joints are ignored, `<mimic>` is read. Every value is
//! checked where it is read, so a bad one is reported with its file, line and element.
//! Name lookups are hashed and every walk is linear in the file size.

use super::attr::{self, child, err, number, numbers, pose};
use super::load::Src;
use super::xacro::prefix_of;
use super::{Geometry, Inertial, Joint, JointKind, Link, Mimic, Model, Shape};
use crate::error::{Error, Result};
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;

/// Joints read by [`super::extensions`] (Drake's ball and universal joints).
pub(super) fn is_extension_joint(node: roxmltree::Node) -> bool {
    node.tag_name().name() == "joint"
        && prefix_of(node).is_none()
        && matches!(node.attribute("type"), Some("ball" | "universal"))
}

fn is_plain(n: &roxmltree::Node, tag: &str) -> bool {
    n.is_element() && n.tag_name().name() == tag && prefix_of(*n).is_none()
}

/// A 3-vector attribute (default when absent), finite.
fn vec3_or(src: &Src, n: roxmltree::Node, a: &str, d: [f64; 3]) -> Result<Vector3<f64>> {
    attr::vec3(src, n, a, d)
}

/// A required finite number attribute.
fn req_number(src: &Src, n: roxmltree::Node, a: &str) -> Result<f64> {
    let v = attr::req(src, n, a)?;
    number(src, n, a, v)
}

fn positive(src: &Src, n: roxmltree::Node, a: &str) -> Result<f64> {
    let x = req_number(src, n, a)?;
    if x < 0.0 {
        return Err(err(src, n, format!("{a}=\"{x}\" must not be negative")));
    }
    Ok(x)
}

fn geometry(src: &Src, g: roxmltree::Node, notes: &mut Vec<String>) -> Result<Geometry> {
    let mut kids = g.children().filter(|c| c.is_element());
    let Some(shape) = kids.next() else {
        return Err(err(
            src,
            g,
            "<geometry> holds no shape (box, cylinder, sphere, capsule, mesh)",
        ));
    };
    for extra in kids {
        notes.push(format!(
            "{}: <{}> inside <geometry> after the shape is ignored (as urdfdom ignores it)",
            src.loc(extra),
            extra.tag_name().name()
        ));
    }
    let tag = shape.tag_name().name();
    let tag = match prefix_of(shape) {
        Some("drake") if tag == "capsule" => "capsule",
        Some(p) => {
            return Err(err(
                src,
                shape,
                format!("unknown geometry <{p}:{tag}> (box, cylinder, sphere, capsule, mesh)"),
            ))
        }
        None => tag,
    };
    Ok(match tag {
        "box" => {
            let s = numbers(src, shape, "size", 3)?
                .ok_or_else(|| err(src, shape, "missing attribute `size`"))?;
            if s.iter().any(|x| *x < 0.0) {
                return Err(err(
                    src,
                    shape,
                    format!("size=\"{} {} {}\" must not be negative", s[0], s[1], s[2]),
                ));
            }
            Geometry::Box {
                size: [s[0], s[1], s[2]],
            }
        }
        "cylinder" => Geometry::Cylinder {
            radius: positive(src, shape, "radius")?,
            length: positive(src, shape, "length")?,
        },
        "capsule" => Geometry::Capsule {
            radius: positive(src, shape, "radius")?,
            length: positive(src, shape, "length")?,
        },
        "sphere" => Geometry::Sphere {
            radius: positive(src, shape, "radius")?,
        },
        "mesh" => {
            let filename = attr::req(src, shape, "filename")?.to_string();
            let scale = vec3_or(src, shape, "scale", [1.0; 3])?;
            Geometry::Mesh {
                filename,
                scale: [scale.x, scale.y, scale.z],
            }
        }
        other => {
            return Err(err(
                src,
                shape,
                format!("unknown geometry <{other}> (box, cylinder, sphere, capsule, mesh)"),
            ))
        }
    })
}

fn rgba(src: &Src, m: roxmltree::Node) -> Result<Option<[f64; 4]>> {
    match m.children().find(|c| is_plain(c, "color")) {
        Some(c) => {
            let v = numbers(src, c, "rgba", 4)?
                .ok_or_else(|| err(src, c, "missing attribute `rgba`"))?;
            Ok(Some([v[0], v[1], v[2], v[3]]))
        }
        None => Ok(None),
    }
}

fn shape(
    src: &Src,
    v: roxmltree::Node,
    materials: &HashMap<String, [f64; 4]>,
    notes: &mut Vec<String>,
) -> Result<Shape> {
    let origin = attr::origin_child(src, v)?;
    let Some(g) = child(v, "geometry") else {
        return Err(err(
            src,
            v,
            format!("<{}> needs a <geometry>", v.tag_name().name()),
        ));
    };
    let geometry = geometry(src, g, notes)?;
    let mut color = None;
    if let Some(m) = child(v, "material") {
        color = rgba(src, m)?;
        if color.is_none() {
            if let Some(name) = m.attribute("name") {
                color = materials.get(name).copied();
            }
        }
    }
    Ok(Shape {
        origin,
        geometry,
        rgba: color,
    })
}

fn inertial(src: &Src, i: roxmltree::Node) -> Result<Inertial> {
    let origin = attr::origin_child(src, i)?;
    let Some(m) = child(i, "mass") else {
        return Err(err(src, i, "<inertial> needs a <mass value=\"...\"/>"));
    };
    let mass = req_number(src, m, "value")?;
    let Some(t) = child(i, "inertia") else {
        return Err(err(
            src,
            i,
            "<inertial> needs an <inertia ixx= ixy= ixz= iyy= iyz= izz=/>",
        ));
    };
    let mut c = [0.0; 6];
    for (k, a) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]
        .iter()
        .enumerate()
    {
        c[k] = req_number(src, t, a)?;
    }
    Ok(Inertial {
        mass,
        origin,
        inertia: Matrix3::new(c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5]),
    })
}

/// Reads links and joints of the standard URDF part into a model (extensions still empty).
pub(super) fn standard_part(src: &Src) -> Result<Model> {
    let root = src.doc.root_element();
    let name = match root.attribute("name") {
        Some(n) => n.to_string(),
        None => return Err(err(src, root, "missing attribute `name` of <robot>")),
    };
    let mut notes = Vec::new();
    let mut materials = HashMap::new();
    for m in root.children().filter(|c| is_plain(c, "material")) {
        if let (Some(n), Some(c)) = (m.attribute("name"), rgba(src, m)?) {
            materials.insert(n.to_string(), c);
        }
    }
    let mut links = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    for n in root.children().filter(|c| is_plain(c, "link")) {
        let lname = attr::req(src, n, "name")?.to_string();
        if index.contains_key(&lname) {
            return Err(err(src, n, format!("duplicate link name \"{lname}\"")));
        }
        let inertial = match child(n, "inertial") {
            Some(i) => Some(inertial(src, i)?),
            None => None,
        };
        let mut visuals = Vec::new();
        let mut collisions = Vec::new();
        for c in n
            .children()
            .filter(|c| c.is_element() && prefix_of(*c).is_none())
        {
            match c.tag_name().name() {
                "visual" => visuals.push(shape(src, c, &materials, &mut notes)?),
                "collision" => collisions.push(shape(src, c, &materials, &mut notes)?),
                _ => {}
            }
        }
        index.insert(lname.clone(), links.len());
        links.push(Link {
            name: lname,
            inertial,
            visuals,
            collisions,
            at: src.loc(n),
        });
    }
    let mut model = Model {
        name,
        source: src.file.clone(),
        links,
        joints: Vec::new(),
        closures: Vec::new(),
        frames: Vec::new(),
        hardpoints: Vec::new(),
        elements: Vec::new(),
        root: 0,
        order: Vec::new(),
        parent: Vec::new(),
        notes,
    };
    // Drake's implicit world link: a joint may name `world` without declaring it.
    let needs_world = !index.contains_key("world")
        && root.children().any(|j| {
            is_plain(&j, "joint")
                && child(j, "parent").and_then(|p| p.attribute("link")) == Some("world")
        });
    if needs_world {
        index.insert("world".into(), model.links.len());
        model.links.push(Link {
            name: "world".into(),
            inertial: None,
            visuals: Vec::new(),
            collisions: Vec::new(),
            at: src.loc(root),
        });
        model.notes.push(format!(
            "{}: link \"world\" is not declared; it is the ground, as in Drake",
            src.file
        ));
    }
    let mut mimics: Vec<(usize, String, roxmltree::Node)> = Vec::new();
    let mut joint_index: HashMap<String, usize> = HashMap::new();
    for n in root
        .children()
        .filter(|c| is_plain(c, "joint") && !is_extension_joint(*c))
    {
        let jname = attr::req(src, n, "name")?.to_string();
        let t = attr::req(src, n, "type")?;
        let kind = match t {
            "revolute" => JointKind::Revolute,
            "continuous" => JointKind::Continuous,
            "prismatic" => JointKind::Prismatic,
            "fixed" => JointKind::Fixed,
            "floating" => JointKind::Floating,
            "spherical" => JointKind::Ball,
            "planar" => return Err(err(src, n, "joint type \"planar\" is not supported")),
            other => {
                return Err(err(
                    src,
                    n,
                    format!(
                        "joint type \"{other}\" is not supported (revolute, continuous, prismatic, \
                         fixed, floating, ball, spherical, universal)"
                    ),
                ))
            }
        };
        let mut ends = [0usize; 2];
        for (k, c) in ["parent", "child"].iter().enumerate() {
            let Some(p) = child(n, c) else {
                return Err(err(src, n, format!("missing <{c} link=\"...\"/>")));
            };
            let l = attr::req(src, p, "link")?;
            ends[k] = *index.get(l).ok_or_else(|| {
                err(
                    src,
                    n,
                    format!("{c}=\"{l}\": no link named \"{l}\" in the model"),
                )
            })?;
        }
        let origin = match child(n, "origin") {
            Some(o) => {
                let xyz = vec3_or(src, o, "xyz", [0.0; 3])?;
                let rpy = vec3_or(src, o, "rpy", [0.0; 3])?;
                pose(xyz, rpy)
            }
            None => super::Pose::identity(),
        };
        let axis = match child(n, "axis") {
            Some(a) => vec3_or(src, a, "xyz", [1.0, 0.0, 0.0])?,
            None => Vector3::x(),
        };
        let limits = match (kind, child(n, "limit")) {
            (JointKind::Revolute | JointKind::Prismatic, Some(l)) => {
                let lower = match l.attribute("lower") {
                    Some(v) => number(src, l, "lower", v)?,
                    None => 0.0,
                };
                let upper = match l.attribute("upper") {
                    Some(v) => number(src, l, "upper", v)?,
                    None => 0.0,
                };
                if lower > upper {
                    return Err(err(
                        src,
                        l,
                        format!("lower=\"{lower}\" is above upper=\"{upper}\""),
                    ));
                }
                for a in ["effort", "velocity"] {
                    if let Some(v) = l.attribute(a) {
                        number(src, l, a, v)?;
                    }
                }
                Some([lower, upper])
            }
            _ => None,
        };
        if let Some(d) = child(n, "dynamics") {
            for a in ["damping", "friction"] {
                if let Some(v) = d.attribute(a) {
                    number(src, d, a, v)?;
                }
            }
        }
        if let Some(m) = child(n, "mimic") {
            let other = attr::req(src, m, "joint")?.to_string();
            mimics.push((model.joints.len(), other, m));
        }
        if joint_index.contains_key(&jname) {
            return Err(err(src, n, format!("duplicate joint name \"{jname}\"")));
        }
        joint_index.insert(jname.clone(), model.joints.len());
        let mut joint = Joint {
            name: jname,
            kind,
            parent: ends[0],
            child: ends[1],
            origin,
            axis,
            limits,
            mimic: None,
            at: src.loc(n),
        };
        joint.axis = super::validate::joint_axis(src, n, &joint)?;
        model.joints.push(joint);
    }
    for (ji, other, m) in mimics {
        let Some(&oj) = joint_index.get(&other) else {
            return Err(err(
                src,
                m,
                format!("joint=\"{other}\": no joint named \"{other}\" in the model"),
            ));
        };
        let multiplier = match m.attribute("multiplier") {
            Some(v) => number(src, m, "multiplier", v)?,
            None => 1.0,
        };
        let offset = match m.attribute("offset") {
            Some(v) => number(src, m, "offset", v)?,
            None => 0.0,
        };
        if model.joints[ji].kind.dofs() != 1 || model.joints[oj].kind.dofs() != 1 || oj == ji {
            return Err(err(
                src,
                m,
                format!(
                    "a mimic couples two different one-degree-of-freedom joints; \"{}\" ({}) follows \"{other}\" ({})",
                    model.joints[ji].name,
                    model.joints[ji].kind.as_str(),
                    model.joints[oj].kind.as_str()
                ),
            ));
        }
        model.joints[ji].mimic = Some(Mimic {
            joint: oj,
            multiplier,
            offset,
        });
        model.notes.push(format!(
            "{}: joint \"{}\" mimics \"{other}\" (x{multiplier} + {offset}): the kinematic solver enforces it; a Rapier world refuses it",
            src.loc(m),
            model.joints[ji].name
        ));
    }
    if model.links.is_empty() {
        return Err(Error::model(
            src.loc(root),
            "<robot>",
            "the model has no links",
        ));
    }
    Ok(model)
}
