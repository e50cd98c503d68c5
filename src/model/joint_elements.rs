//! truckdyn's joint-space elements as read from URDF: `truckdyn:steering_gear`,
//! `truckdyn:joint_coupling` (a spring between two joints' coordinates through a gear) and
//! `truckdyn:brake` (a friction brake on a spin joint). They name joints instead of holding two
//! attachments; `extensions::read` calls them after every joint is known.

use super::attr::{err, only_attrs, opt_num, req, req_num};
use super::extensions::non_negative;
use super::load::Src;
use super::{validate, Attachment, ElementKind, ElementSpec, JointKind, Model};
use crate::error::Result;

/// The joint an attribute names: its index and the name as written.
fn joint_attr<'a>(
    src: &Src,
    model: &Model,
    n: roxmltree::Node<'a, '_>,
    attr: &str,
) -> Result<(usize, &'a str)> {
    let j = req(src, n, attr)?;
    let i = model
        .joints
        .iter()
        .position(|jt| jt.name == j)
        .ok_or_else(|| err(src, n, format!("{attr}=\"{j}\": no joint of that name")))?;
    Ok((i, j))
}

/// `<truckdyn:brake name= joint= gain= max_torque= circuit=>`: a friction brake on a spin joint.
pub(super) fn brake(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    only_attrs(src, n, &["name", "joint", "gain", "max_torque", "circuit"])?;
    let name = req(src, n, "name")?.to_string();
    if let Some(c) = n.children().find(|c| c.is_element()) {
        return Err(err(
            src,
            c,
            format!(
                "unexpected child <{}>: a brake names its joint (joint=) and has no attachments",
                c.tag_name().name()
            ),
        ));
    }
    let (joint, j) = joint_attr(src, model, n, "joint")?;
    let kind = model.joints[joint].kind;
    if !matches!(kind, JointKind::Revolute | JointKind::Continuous) {
        return Err(err(
            src,
            n,
            format!(
                "joint=\"{j}\" is a {kind:?} joint; a brake needs a revolute or continuous one"
            ),
        ));
    }
    let gain = req_num(src, n, "gain")?;
    if !(gain >= 0.0 && gain.is_finite()) {
        return Err(err(
            src,
            n,
            format!("gain=\"{gain}\" must be finite and not negative (N m/bar)"),
        ));
    }
    let max_torque = opt_num(src, n, "max_torque")?.unwrap_or(f64::INFINITY);
    if !(max_torque >= 0.0) {
        return Err(err(
            src,
            n,
            format!("max_torque=\"{max_torque}\" must not be negative (N m)"),
        ));
    }
    let circuit = n.attribute("circuit").unwrap_or("service").to_string();
    validate::unique_element(src, n, model, &name)?;
    let at = |l: usize| Attachment {
        link: l,
        pose: crate::model::Pose::identity(),
    };
    let (a, b) = (
        at(model.joints[joint].parent),
        at(model.joints[joint].child),
    );
    model.elements.push(ElementSpec {
        name,
        kind: ElementKind::Brake {
            joint,
            gain,
            max_torque,
            circuit,
        },
        a,
        b,
        at: src.loc(n),
    });
    Ok(())
}

/// `<truckdyn:steering_gear name= input= output= ratio= torsion_stiffness= torsion_damping=
/// assist=>` and `<truckdyn:joint_coupling name= input= output= ratio= stiffness= damping=>`:
/// no attachments, two joints.
pub(super) fn joint_coupling(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    let steering = n.tag_name().name() == "steering_gear";
    let (k_attr, c_attr) = if steering {
        ("torsion_stiffness", "torsion_damping")
    } else {
        ("stiffness", "damping")
    };
    let mut allowed = vec!["name", "input", "output", "ratio", k_attr, c_attr];
    if steering {
        allowed.push("assist");
    }
    only_attrs(src, n, &allowed)?;
    let name = req(src, n, "name")?.to_string();
    if let Some(c) = n.children().find(|c| c.is_element()) {
        return Err(err(
            src,
            c,
            format!(
                "unexpected child <{}>: a joint coupling names its two joints (input=, output=) \
                 and has no attachments",
                c.tag_name().name()
            ),
        ));
    }
    let joint = |attr: &str| -> Result<usize> {
        let (i, j) = joint_attr(src, model, n, attr)?;
        let kind = model.joints[i].kind;
        let ok = match attr {
            "input" => matches!(kind, JointKind::Revolute | JointKind::Continuous),
            _ => matches!(
                kind,
                JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
            ),
        };
        if !ok {
            return Err(err(
                src,
                n,
                format!(
                    "{attr}=\"{j}\" is a {kind:?} joint; the {} must be {}",
                    if attr == "input" { "input" } else { "output" },
                    if attr == "input" {
                        "revolute or continuous"
                    } else {
                        "revolute, continuous or prismatic"
                    }
                ),
            ));
        }
        Ok(i)
    };
    let (input, output) = (joint("input")?, joint("output")?);
    if input == output {
        return Err(err(src, n, "input and output are the same joint"));
    }
    let ratio = req_num(src, n, "ratio")?;
    if !(ratio.is_finite() && ratio != 0.0) {
        return Err(err(
            src,
            n,
            format!("ratio=\"{ratio}\" must be finite and not 0"),
        ));
    }
    let stiffness = req_num(src, n, k_attr)?;
    if !(stiffness > 0.0 && stiffness.is_finite()) {
        return Err(err(
            src,
            n,
            format!("{k_attr}=\"{stiffness}\" must be positive (N m/rad)"),
        ));
    }
    let damping = non_negative(src, n, c_attr, opt_num(src, n, c_attr)?.unwrap_or(0.0))?;
    let assist = non_negative(src, n, "assist", opt_num(src, n, "assist")?.unwrap_or(0.0))?;
    validate::unique_element(src, n, model, &name)?;
    let link = |j: usize| Attachment {
        link: model.joints[j].child,
        pose: crate::model::Pose::identity(),
    };
    let (a, b) = (link(input), link(output));
    let output_prismatic = model.joints[output].kind == JointKind::Prismatic;
    model.elements.push(ElementSpec {
        name,
        kind: ElementKind::JointCoupling {
            input,
            output,
            ratio,
            stiffness,
            damping,
            assist,
            output_prismatic,
            steering,
        },
        a,
        b,
        at: src.loc(n),
    });
    Ok(())
}
