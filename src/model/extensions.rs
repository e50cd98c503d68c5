//! Drake's URDF extensions (`drake:joint` ball/universal, `drake:ball_constraint`) and truckdyn's
//! own (`truckdyn:frame` and the force elements), read with roxmltree beside the standard part.

use super::attr::{self, err, only_attrs, opt_num, pose_attrs, req, req_num};
use super::load::Src;
use super::urdf::is_extension_joint;
use super::xacro::prefix_of;
use super::{
    validate, Attachment, ElementKind, ElementSpec, Frame, Model, MountParams, SemiActiveSpec,
};
use crate::error::Result;
use nalgebra::Point3;

/// The force-element tags truckdyn reads (`truckdyn:<tag>`).
pub const ELEMENT_TAGS: &[&str] = &[
    "linear_spring",
    "linear_damper",
    "spring_damper",
    "bushing",
    "mount",
    "tyre",
    "leaf_spring",
    "semi_active_damper",
    "actuator",
    "steering_gear",
    "joint_coupling",
    "brake",
];

/// Tags reserved for element kinds that later versions add.
const PLANNED_TAGS: &[&str] = &[];

/// Reads every extension element of the document into `model`: frames and hardpoints here,
/// Drake's extensions in [`super::drake_ext`], tyres in [`super::tyre_element`], leaf springs
/// in [`super::leaf_element`], the joint elements in [`super::joint_elements`], the other force
/// elements here ([`element`]).
pub(super) fn read(src: &Src, model: &mut Model) -> Result<()> {
    let root = src.doc.root_element();
    let mut ignored: Vec<String> = Vec::new();
    // Steering gears and joint couplings name joints, which may be Drake joints further down:
    // read them last.
    let mut gears: Vec<roxmltree::Node> = Vec::new();
    // Frames first: elements may name frames declared further down.
    for n in root.children().filter(|n| n.is_element()) {
        // `truckdyn:frame` and Drake's plain `<frame name= link= xyz= rpy=>`.
        let ours = prefix_of(n) == Some("truckdyn");
        if (ours || prefix_of(n).is_none()) && n.tag_name().name() == "frame" {
            only_attrs(src, n, &["name", "link", "xyz", "rpy"])?;
            let name = req(src, n, "name")?.to_string();
            validate::unique(src, n, "frame", &name, model.frames.iter().map(|f| &f.name))?;
            let link = validate::link_ref(src, model, n, req(src, n, "link")?, "link")?;
            let pose = pose_attrs(src, n)?;
            model.frames.push(Frame { name, link, pose });
        }
    }
    for n in root.children().filter(|n| n.is_element()) {
        let tag = n.tag_name().name();
        match (prefix_of(n), tag) {
            (Some("drake"), "joint") => super::drake_ext::drake_joint(src, model, n)?,
            (None, "joint") if is_extension_joint(n) => {
                super::drake_ext::drake_joint(src, model, n)?
            }
            (Some("drake"), "ball_constraint") => super::drake_ext::ball_constraint(src, model, n)?,
            (Some("drake"), "linear_bushing_rpy") => {
                super::drake_ext::drake_bushing(src, model, n)?
            }
            (Some("drake"), other) => ignored.push(format!("drake:{other}")),
            (Some("truckdyn"), "frame") => {}
            (Some("truckdyn"), "hardpoint") => hardpoint(src, model, n)?,
            (Some("truckdyn"), "tyre") => super::tyre_element::tyre(src, model, n)?,
            (Some("truckdyn"), "steering_gear" | "joint_coupling" | "brake") => gears.push(n),
            (Some("truckdyn"), t) if ELEMENT_TAGS.contains(&t) => element(src, model, n)?,
            (Some("truckdyn"), t) if PLANNED_TAGS.contains(&t) => {
                return Err(err(
                    src,
                    n,
                    format!(
                        "element kind truckdyn:{t} is reserved for a later truckdyn version; \
                         this one knows {}",
                        ELEMENT_TAGS.join(", ")
                    ),
                ))
            }
            (Some("truckdyn"), t) => {
                return Err(err(
                    src,
                    n,
                    format!(
                        "unknown truckdyn element `truckdyn:{t}` (known: frame, hardpoint, {})",
                        ELEMENT_TAGS.join(", ")
                    ),
                ))
            }
            (Some(p), other) => ignored.push(format!("{p}:{other}")),
            (None, "link" | "joint" | "material" | "frame") => {}
            (None, other) => ignored.push(format!("<{other}>")),
        }
    }
    for n in gears {
        if n.tag_name().name() == "brake" {
            super::joint_elements::brake(src, model, n)?;
        } else {
            super::joint_elements::joint_coupling(src, model, n)?;
        }
    }
    // Vendor extensions nested inside links and joints.
    for top in root
        .children()
        .filter(|n| n.is_element() && prefix_of(*n).is_none() && !is_extension_joint(*n))
    {
        for d in top.descendants().filter(|d| d.is_element()) {
            match prefix_of(d) {
                Some("truckdyn") => {
                    return Err(err(
                        src,
                        d,
                        format!(
                            "truckdyn:{} must be a direct child of <robot>, not inside <{}>",
                            d.tag_name().name(),
                            top.tag_name().name()
                        ),
                    ))
                }
                Some(p) => ignored.push(format!("{p}:{}", d.tag_name().name())),
                None => {}
            }
        }
    }
    ignored.sort();
    ignored.dedup();
    if !ignored.is_empty() {
        model.notes.push(format!(
            "{}: ignored elements truckdyn does not use: {}",
            src.file,
            ignored.join(", ")
        ));
    }
    Ok(())
}

/// `<truckdyn:hardpoint name="..." link="..." xyz="x y z"/>`: a named design point.
fn hardpoint(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    only_attrs(src, n, &["name", "link", "xyz"])?;
    let name = req(src, n, "name")?.to_string();
    validate::unique(
        src,
        n,
        "hardpoint",
        &name,
        model.hardpoints.iter().map(|h| &h.name),
    )?;
    let link = validate::link_ref(src, model, n, req(src, n, "link")?, "link")?;
    let v =
        attr::numbers(src, n, "xyz", 3)?.ok_or_else(|| err(src, n, "missing attribute `xyz`"))?;
    model.hardpoints.push(super::Hardpoint {
        name,
        link,
        point: Point3::new(v[0], v[1], v[2]),
        at: src.loc(n),
    });
    Ok(())
}

pub(super) fn attachment(
    src: &Src,
    model: &Model,
    n: roxmltree::Node,
    which: &str,
) -> Result<Attachment> {
    let Some(c) = n.children().find(|c| {
        c.is_element() && prefix_of(*c) == Some("truckdyn") && c.tag_name().name() == which
    }) else {
        return Err(err(
            src,
            n,
            format!("missing <truckdyn:{which} link=\"...\" xyz=\"...\"/> (or frame=\"...\")"),
        ));
    };
    only_attrs(src, c, &["link", "frame", "xyz", "rpy"])?;
    match (c.attribute("frame"), c.attribute("link")) {
        (Some(f), None) => {
            if c.attribute("xyz").is_some() || c.attribute("rpy").is_some() {
                return Err(err(
                    src,
                    c,
                    "give either frame=\"...\" or link= with xyz/rpy, not both",
                ));
            }
            let frame = model.frames.iter().find(|fr| fr.name == f).ok_or_else(|| {
                err(
                    src,
                    c,
                    format!("frame=\"{f}\": no <truckdyn:frame name=\"{f}\"> in the model"),
                )
            })?;
            Ok(Attachment {
                link: frame.link,
                pose: frame.pose,
            })
        }
        (None, Some(l)) => Ok(Attachment {
            link: validate::link_ref(src, model, c, l, "link")?,
            pose: pose_attrs(src, c)?,
        }),
        (Some(_), Some(_)) => Err(err(
            src,
            c,
            "give either frame=\"...\" or link=\"...\", not both",
        )),
        (None, None) => Err(err(src, c, "missing attribute `link` (or `frame`)")),
    }
}

pub(super) fn non_negative(src: &Src, n: roxmltree::Node, name: &str, v: f64) -> Result<f64> {
    if v < 0.0 {
        return Err(err(src, n, format!("{name}=\"{v}\" must not be negative")));
    }
    Ok(v)
}

pub(super) fn six(src: &Src, n: roxmltree::Node, name: &str, required: bool) -> Result<[f64; 6]> {
    let v = match attr::numbers(src, n, name, 6)? {
        Some(v) => v,
        None if required => {
            return Err(err(
                src,
                n,
                format!("missing attribute `{name}` (six numbers)"),
            ))
        }
        None => vec![0.0; 6],
    };
    let mut out = [0.0; 6];
    for (o, x) in out.iter_mut().zip(v) {
        *o = non_negative(src, n, name, x)?;
    }
    Ok(out)
}

/// The folder relative paths of element `n` start from: that of the file the element is
/// written in (an included file's own folder, as xacro resolves includes).
pub(super) fn model_dir(src: &Src, n: roxmltree::Node) -> std::path::PathBuf {
    let file = src.loc(n).file;
    std::path::Path::new(if file.is_empty() { &src.file } else { &file })
        .parent()
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default()
}

/// `dir` joined with `rel`, `a/b/../c` written `a/c` when both name the same file (file names in
/// messages read best so; through a symbolic link they may differ, and then the path stays).
pub(super) fn join_clean(dir: &std::path::Path, rel: &str) -> std::path::PathBuf {
    use std::path::Component;
    let raw = dir.join(rel);
    let mut out: Vec<Component> = Vec::new();
    for c in raw.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.last(), Some(Component::Normal(_))) => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    let clean: std::path::PathBuf = out.iter().collect();
    match (std::fs::canonicalize(&raw), std::fs::canonicalize(&clean)) {
        (Ok(a), Ok(b)) if a == b => clean,
        _ => raw,
    }
}

fn element(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    let tag = n.tag_name().name();
    let name = req(src, n, "name")?.to_string();
    let kind = match tag {
        "linear_spring" | "linear_damper" | "spring_damper" => {
            let allowed: &[&str] = match tag {
                "linear_spring" => &["name", "stiffness", "free_length", "preload"],
                "linear_damper" => &["name", "damping"],
                _ => &["name", "stiffness", "damping", "free_length", "preload"],
            };
            only_attrs(src, n, allowed)?;
            let stiffness = if tag == "linear_damper" {
                0.0
            } else {
                non_negative(src, n, "stiffness", req_num(src, n, "stiffness")?)?
            };
            let damping = if tag == "linear_spring" {
                0.0
            } else {
                non_negative(src, n, "damping", req_num(src, n, "damping")?)?
            };
            let free_length = opt_num(src, n, "free_length")?;
            if let Some(l) = free_length {
                non_negative(src, n, "free_length", l)?;
            }
            ElementKind::SpringDamper {
                stiffness,
                damping,
                free_length,
                preload: opt_num(src, n, "preload")?.unwrap_or(0.0),
            }
        }
        "bushing" => {
            only_attrs(src, n, &["name", "stiffness", "damping"])?;
            ElementKind::Bushing {
                stiffness: six(src, n, "stiffness", true)?,
                damping: six(src, n, "damping", false)?,
            }
        }
        "mount" => {
            only_attrs(
                src,
                n,
                &[
                    "name", "params", "params_x", "params_y", "params_z", "preload",
                ],
            )?;
            let dir = model_dir(src, n);
            let read = |attr: &str| -> Result<Option<MountParams>> {
                match n.attribute(attr) {
                    None => Ok(None),
                    Some(p) => MountParams::read(&dir.join(p))
                        .map(Some)
                        .map_err(|e| err(src, n, format!("{attr}=\"{p}\": {e}"))),
                }
            };
            let all = read("params")?;
            let mut axes = Vec::new();
            for a in ["params_x", "params_y", "params_z"] {
                match (read(a)?, all) {
                    (Some(p), _) | (None, Some(p)) => axes.push(p),
                    (None, None) => {
                        return Err(err(
                            src,
                            n,
                            format!("missing `{a}` (or `params` for all three axes)"),
                        ))
                    }
                }
            }
            let preload = match attr::numbers(src, n, "preload", 3)? {
                Some(v) => [v[0], v[1], v[2]],
                None => [0.0; 3],
            };
            ElementKind::Mount {
                params: [axes[0], axes[1], axes[2]],
                preload,
            }
        }
        "leaf_spring" => ElementKind::LeafSpring(super::leaf_element::leaf_spring(src, n)?),
        "actuator" => {
            only_attrs(
                src,
                n,
                &["name", "a", "b", "c", "d", "skyhook", "f_max", "axis"],
            )?;
            let mut coeffs = [0.0; 4];
            for (k, a) in ["a", "b", "c", "d"].iter().enumerate() {
                coeffs[k] = opt_num(src, n, a)?.unwrap_or(0.0);
            }
            let f_max = req_num(src, n, "f_max")?;
            if !(f_max > 0.0) {
                return Err(err(src, n, format!("f_max=\"{f_max}\" must be positive")));
            }
            let v = attr::numbers(src, n, "axis", 3)?.ok_or_else(|| {
                err(
                    src,
                    n,
                    "missing `axis` (a direction in frame A, e.g. \"0 0 1\")",
                )
            })?;
            let v = nalgebra::Vector3::new(v[0], v[1], v[2]);
            if !(v.norm() > 1e-12) {
                return Err(err(src, n, "axis=\"0 0 0\" is not a direction"));
            }
            ElementKind::Actuator {
                coeffs,
                skyhook: opt_num(src, n, "skyhook")?.unwrap_or(0.0),
                f_max,
                axis: nalgebra::Unit::new_normalize(v),
            }
        }
        "semi_active_damper" => {
            only_attrs(
                src,
                n,
                &[
                    "name",
                    "u_max",
                    "v_width",
                    "v_max",
                    "p_t",
                    "passive_damping",
                    "bandwidth_hz",
                ],
            )?;
            let pos = |a: &str| -> Result<f64> {
                let v = req_num(src, n, a)?;
                if !(v > 0.0) {
                    return Err(err(src, n, format!("{a}=\"{v}\" must be positive")));
                }
                Ok(v)
            };
            let bandwidth_hz = match opt_num(src, n, "bandwidth_hz")? {
                Some(b) if !(b > 0.0) => {
                    return Err(err(
                        src,
                        n,
                        format!("bandwidth_hz=\"{b}\" must be positive"),
                    ))
                }
                b => b,
            };
            ElementKind::SemiActiveDamper(SemiActiveSpec {
                u_max: pos("u_max")?,
                v_width: pos("v_width")?,
                v_max: pos("v_max")?,
                p_t: non_negative(src, n, "p_t", opt_num(src, n, "p_t")?.unwrap_or(0.0))?,
                passive_damping: non_negative(
                    src,
                    n,
                    "passive_damping",
                    req_num(src, n, "passive_damping")?,
                )?,
                bandwidth_hz,
            })
        }
        _ => unreachable!("tag checked by caller"),
    };
    for c in n.children().filter(|c| c.is_element()) {
        let ok =
            prefix_of(c) == Some("truckdyn") && matches!(c.tag_name().name(), "body_a" | "body_b");
        if !ok {
            return Err(err(
                src,
                c,
                format!(
                    "unexpected child <{}> (a force element holds <truckdyn:body_a> and <truckdyn:body_b>)",
                    c.tag_name().name()
                ),
            ));
        }
    }
    let a = attachment(src, model, n, "body_a")?;
    let b = attachment(src, model, n, "body_b")?;
    validate::unique_element(src, n, model, &name)?;
    if a.link == b.link {
        return Err(err(
            src,
            n,
            format!(
                "body_a and body_b are the same link \"{}\"",
                model.links[a.link].name
            ),
        ));
    }
    model.elements.push(ElementSpec {
        name,
        kind,
        a,
        b,
        at: src.loc(n),
    });
    Ok(())
}
