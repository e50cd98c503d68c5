//! Drake's URDF extensions: `drake:joint` (ball, universal), `drake:ball_constraint` and
//! `drake:linear_bushing_rpy`.

use super::attr::{self, child, err, only_attrs, req};
use super::extensions::non_negative;
use super::load::Src;
use super::xacro::prefix_of;
use super::{
    validate, Attachment, BallConstraint, ElementKind, ElementSpec, Joint, JointKind, Model,
};
use crate::error::Result;
use nalgebra::{Point3, Vector3};

pub(super) fn drake_joint(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    only_attrs(src, n, &["name", "type"])?;
    let name = req(src, n, "name")?.to_string();
    let kind = match req(src, n, "type")? {
        "ball" | "spherical" => JointKind::Ball,
        "universal" => JointKind::Universal,
        t => {
            return Err(err(
                src,
                n,
                format!("drake:joint type \"{t}\" is not supported (ball, universal)"),
            ))
        }
    };
    let mut ends = [0usize; 2];
    for (i, c) in ["parent", "child"].iter().enumerate() {
        let Some(p) = child(n, c) else {
            return Err(err(src, n, format!("missing <{c} link=\"...\"/>")));
        };
        ends[i] = validate::link_ref(src, model, n, req(src, p, "link")?, c)?;
    }
    let origin = attr::origin_child(src, n)?;
    let axis = match child(n, "axis") {
        Some(a) => attr::vec3(src, a, "xyz", [1.0, 0.0, 0.0])?,
        None => Vector3::x(),
    };
    model.joints.push(Joint {
        name,
        kind,
        parent: ends[0],
        child: ends[1],
        origin,
        axis,
        limits: None,
        mimic: None,
        at: src.loc(n),
    });
    Ok(())
}

/// `<drake:linear_bushing_rpy>`, read as a `truckdyn:bushing` between frame A and frame C.
/// Drake measures the rotation by roll-pitch-yaw angles, truckdyn's bushing by the rotation
/// vector: the two agree to first order (small deflections, as bushings see).
pub(super) fn drake_bushing(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    let find = |tag: &str| {
        n.children()
            .find(|c| {
                c.is_element() && prefix_of(*c) == Some("drake") && c.tag_name().name() == tag
            })
            .ok_or_else(|| err(src, n, format!("missing <drake:{tag}>")))
    };
    let frame = |tag: &str| -> Result<Attachment> {
        let f = find(tag)?;
        let name = req(src, f, "name")?;
        if let Some(fr) = model.frames.iter().find(|fr| fr.name == name) {
            return Ok(Attachment {
                link: fr.link,
                pose: fr.pose,
            });
        }
        match model.link_index(name) {
            Some(link) => Ok(Attachment {
                link,
                pose: super::Pose::identity(),
            }),
            None => Err(err(
                src,
                f,
                format!("name=\"{name}\": no frame or link of that name in the model"),
            )),
        }
    };
    let three = |tag: &str| -> Result<[f64; 3]> {
        let c = find(tag)?;
        let v = attr::numbers(src, c, "value", 3)?
            .ok_or_else(|| err(src, c, "missing attribute `value`"))?;
        for x in &v {
            non_negative(src, c, "value", *x)?;
        }
        Ok([v[0], v[1], v[2]])
    };
    let a = frame("bushing_frameA")?;
    let b = frame("bushing_frameC")?;
    let (ks, kt) = (
        three("bushing_force_stiffness")?,
        three("bushing_torque_stiffness")?,
    );
    let (ds, dt) = (
        three("bushing_force_damping")?,
        three("bushing_torque_damping")?,
    );
    if a.link == b.link {
        return Err(err(
            src,
            n,
            format!(
                "frame A and frame C are on the same link \"{}\"",
                model.links[a.link].name
            ),
        ));
    }
    let name = format!(
        "bushing_{}__{}",
        req(src, find("bushing_frameA")?, "name")?,
        req(src, find("bushing_frameC")?, "name")?
    );
    validate::unique_element(src, n, model, &name)?;
    model.elements.push(ElementSpec {
        name,
        kind: ElementKind::Bushing {
            stiffness: [ks[0], ks[1], ks[2], kt[0], kt[1], kt[2]],
            damping: [ds[0], ds[1], ds[2], dt[0], dt[1], dt[2]],
        },
        a,
        b,
        at: src.loc(n),
    });
    Ok(())
}

pub(super) fn ball_constraint(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    only_attrs(src, n, &["name"])?;
    let find = |tag: &str| {
        n.children()
            .find(|c| {
                c.is_element() && prefix_of(*c) == Some("drake") && c.tag_name().name() == tag
            })
            .ok_or_else(|| err(src, n, format!("missing <drake:{tag}>")))
    };
    let a_node = find("ball_constraint_body_A")?;
    let b_node = find("ball_constraint_body_B")?;
    let body_a = validate::link_ref(src, model, a_node, req(src, a_node, "name")?, "name")?;
    let body_b = validate::link_ref(src, model, b_node, req(src, b_node, "name")?, "name")?;
    let point = |tag: &str| -> Result<Point3<f64>> {
        let p = find(tag)?;
        let v = attr::numbers(src, p, "value", 3)?
            .ok_or_else(|| err(src, p, "missing attribute `value`"))?;
        Ok(Point3::new(v[0], v[1], v[2]))
    };
    let p_a = point("ball_constraint_p_AP")?;
    let p_b = point("ball_constraint_p_BQ")?;
    let name = n
        .attribute("name")
        .map(str::to_string)
        .unwrap_or_else(|| format!("{}__{}", model.links[body_a].name, model.links[body_b].name));
    validate::unique(
        src,
        n,
        "ball constraint",
        &name,
        model.closures.iter().map(|c| &c.name),
    )?;
    if body_a == body_b {
        return Err(err(
            src,
            n,
            format!(
                "body A and body B are the same link \"{}\"",
                model.links[body_a].name
            ),
        ));
    }
    model.closures.push(BallConstraint {
        name,
        body_a,
        p_a,
        body_b,
        p_b,
        at: src.loc(n),
    });
    Ok(())
}
