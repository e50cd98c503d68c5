//! Drake's URDF extensions (`drake:joint` ball/universal, `drake:ball_constraint`) and truckdyn's
//! own (`truckdyn:frame` and the force elements), read with roxmltree beside the standard part.

use super::attr::{self, child, err, only_attrs, opt_num, pose_attrs, req, req_num};
use super::load::Src;
use super::tyre_params::TyreParams;
use super::urdf::is_extension_joint;
use super::xacro::prefix_of;
use super::{
    validate, Attachment, BallConstraint, ElementKind, ElementSpec, Frame, Joint, JointKind,
    LeafSpringSpec, Model, MountParams, SemiActiveSpec, TyreContact, TyreSpec,
};
use crate::error::Result;
use nalgebra::{Point3, Vector3};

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

/// Reads every extension element of the document into `model`.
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
            (Some("drake"), "joint") => drake_joint(src, model, n)?,
            (None, "joint") if is_extension_joint(n) => drake_joint(src, model, n)?,
            (Some("drake"), "ball_constraint") => ball_constraint(src, model, n)?,
            (Some("drake"), "linear_bushing_rpy") => drake_bushing(src, model, n)?,
            (Some("drake"), other) => ignored.push(format!("drake:{other}")),
            (Some("truckdyn"), "frame") => {}
            (Some("truckdyn"), "hardpoint") => hardpoint(src, model, n)?,
            (Some("truckdyn"), "tyre") => tyre(src, model, n)?,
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

fn drake_joint(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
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

/// `<drake:linear_bushing_rpy>`, read as a `truckdyn:bushing` between frame A and frame C.
/// Drake measures the rotation by roll-pitch-yaw angles, truckdyn's bushing by the rotation
/// vector: the two agree to first order (small deflections, as bushings see).
fn drake_bushing(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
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
    validate::unique(
        src,
        n,
        "force element",
        &name,
        model.elements.iter().map(|e| &e.name),
    )?;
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

fn ball_constraint(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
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

fn attachment(src: &Src, model: &Model, n: roxmltree::Node, which: &str) -> Result<Attachment> {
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

fn six(src: &Src, n: roxmltree::Node, name: &str, required: bool) -> Result<[f64; 6]> {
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
fn model_dir(src: &Src, n: roxmltree::Node) -> std::path::PathBuf {
    let file = src.loc(n).file;
    std::path::Path::new(if file.is_empty() { &src.file } else { &file })
        .parent()
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default()
}

/// `dir` joined with `rel`, `a/b/../c` written `a/c` when both name the same file (file names in
/// messages read best so; through a symbolic link they may differ, and then the path stays).
fn join_clean(dir: &std::path::Path, rel: &str) -> std::path::PathBuf {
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

/// `<truckdyn:tyre name= link= tir= [contact=] [twin_spacing=] [relaxation_length_x=]
/// [relaxation_length_y=] [low_speed_damping=] [mirror=]>` with an optional
/// `<truckdyn:scaling LMUX=".." .../>` child.
fn tyre(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
    only_attrs(
        src,
        n,
        &[
            "name",
            "link",
            "tir",
            "contact",
            "twin_spacing",
            "relaxation_length_x",
            "relaxation_length_y",
            "low_speed_damping",
            "mirror",
        ],
    )?;
    let name = req(src, n, "name")?.to_string();
    let link = validate::link_ref(src, model, n, req(src, n, "link")?, "link")?;
    let tir = req(src, n, "tir")?;
    let mut params = TyreParams::read(&join_clean(&model_dir(src, n), tir))
        .map_err(|e| err(src, n, format!("tir=\"{tir}\": {e}")))?;
    for c in n.children().filter(|c| c.is_element()) {
        if prefix_of(c) != Some("truckdyn") || c.tag_name().name() != "scaling" {
            return Err(err(
                src,
                c,
                format!(
                    "unexpected child <{}> (a tyre holds an optional <truckdyn:scaling LMUX=\"..\"/>)",
                    c.tag_name().name()
                ),
            ));
        }
        for a in c.attributes() {
            let v = attr::number(src, c, a.name(), a.value())?;
            let key = a.name().to_ascii_uppercase();
            if !key.starts_with('L') {
                return Err(err(
                    src,
                    c,
                    format!(
                        "{}=\"{}\": only scaling factors (L...) can be overridden",
                        a.name(),
                        a.value()
                    ),
                ));
            }
            params
                .set(&key, v)
                .map_err(|e| err(src, c, e.to_string()))?;
        }
    }
    let contact = match n.attribute("contact").unwrap_or("tandem_cam") {
        "tandem_cam" => TyreContact::TandemCam,
        "point" => TyreContact::Point,
        o => {
            return Err(err(
                src,
                n,
                format!("contact=\"{o}\": use tandem_cam or point"),
            ))
        }
    };
    let positive = |attr: &str| -> Result<Option<f64>> {
        match opt_num(src, n, attr)? {
            Some(v) if !(v > 0.0) => Err(err(src, n, format!("{attr}=\"{v}\" must be positive"))),
            v => Ok(v),
        }
    };
    let twin = opt_num(src, n, "twin_spacing")?.unwrap_or(0.0);
    non_negative(src, n, "twin_spacing", twin)?;
    let mirror = match n.attribute("mirror").unwrap_or("auto") {
        "auto" => None,
        "true" | "yes" => Some(true),
        "false" | "no" => Some(false),
        o => {
            return Err(err(
                src,
                n,
                format!("mirror=\"{o}\": use auto, true or false"),
            ))
        }
    };
    // The wheel's moment of inertia about its spin axis (the link frame's y axis).
    let spin_inertia = model.links[link]
        .inertial
        .map(|i| {
            let r = i.origin.rotation.to_rotation_matrix();
            let ib = r.matrix() * i.inertia * r.matrix().transpose();
            let c = i.origin.translation.vector;
            ib[(1, 1)] + i.mass * (c.x * c.x + c.z * c.z)
        })
        .unwrap_or(0.0);
    for note in &params.notes {
        model.notes.push(note.clone());
    }
    let spec = TyreSpec {
        params: std::sync::Arc::new(params),
        contact,
        twin_spacing_m: twin,
        relaxation_length_x_m: positive("relaxation_length_x")?,
        relaxation_length_y_m: positive("relaxation_length_y")?,
        low_speed_damping_n_s_m: match opt_num(src, n, "low_speed_damping")? {
            Some(v) => Some(non_negative(src, n, "low_speed_damping", v)?),
            None => None,
        },
        mirror,
        spin_inertia_kg_m2: spin_inertia,
    };
    validate::unique(
        src,
        n,
        "force element",
        &name,
        model.elements.iter().map(|e| &e.name),
    )?;
    // Body A is the ground (the root, known after validation); the tyre acts on the wheel.
    let at_wheel = Attachment {
        link,
        pose: super::Pose::identity(),
    };
    model.elements.push(ElementSpec {
        name,
        kind: ElementKind::Tyre(Box::new(spec)),
        a: at_wheel,
        b: at_wheel,
        at: src.loc(n),
    });
    Ok(())
}

/// The keys of a leaf spring, in the element's attributes or in its `params` TOML file.
const LEAF_KEYS: &[&str] = &[
    "rate",
    "friction",
    "rate_loading",
    "force_loading",
    "rate_unloading",
    "force_unloading",
    "beta",
    "damping",
    "preload",
    "stiffness",
    "location_damping",
];

/// `<truckdyn:leaf_spring>`: the vertical law as a friction band (`rate` N/m, `friction` N) or
/// two envelopes (`rate_loading`, `force_loading`, `rate_unloading`, `force_unloading`), the decay
/// length `beta` (m), vertical `damping` (N s/m), `preload` (N), and the locating `stiffness` /
/// `location_damping` (five numbers: x, y in N/m or N s/m; roll, wind-up, yaw in N m/rad or
/// N m s/rad). All keys may come from a TOML file `params="leaf.toml"` instead.
fn leaf_spring(src: &Src, n: roxmltree::Node) -> Result<LeafSpringSpec> {
    let mut allowed = vec!["name", "params"];
    allowed.extend_from_slice(LEAF_KEYS);
    only_attrs(src, n, &allowed)?;
    // Values from the TOML file (if any), then the attributes (which override it).
    let mut vals: std::collections::HashMap<String, Vec<f64>> = Default::default();
    if let Some(p) = n.attribute("params") {
        let path = join_clean(&model_dir(src, n), p);
        let text = crate::error::read_file(&path).map_err(|e| err(src, n, e.to_string()))?;
        let table: toml::Table = toml::from_str(&text)
            .map_err(|e| err(src, n, format!("params=\"{p}\": {}", e.message())))?;
        for (k, v) in table {
            if !LEAF_KEYS.contains(&k.as_str()) {
                return Err(err(
                    src,
                    n,
                    format!(
                        "params=\"{p}\": unknown key `{k}` (keys: {})",
                        LEAF_KEYS.join(", ")
                    ),
                ));
            }
            let num = |v: &toml::Value| v.as_float().or_else(|| v.as_integer().map(|i| i as f64));
            let list = match &v {
                toml::Value::Array(a) => a.iter().map(num).collect::<Option<Vec<f64>>>(),
                other => num(other).map(|x| vec![x]),
            }
            .ok_or_else(|| err(src, n, format!("params=\"{p}\": `{k}` must be numbers")))?;
            vals.insert(k, list);
        }
    }
    for k in LEAF_KEYS {
        if let Some(v) = n.attribute(*k) {
            let list = v
                .split_whitespace()
                .map(|x| attr::number(src, n, k, x))
                .collect::<Result<Vec<f64>>>()?;
            vals.insert(k.to_string(), list);
        }
    }
    let one = |k: &str| -> Result<Option<f64>> {
        match vals.get(k) {
            None => Ok(None),
            Some(v) if v.len() == 1 && v[0].is_finite() => Ok(Some(v[0])),
            Some(v) => Err(err(
                src,
                n,
                format!("{k} = {v:?} must be one finite number"),
            )),
        }
    };
    let five = |k: &str| -> Result<[f64; 5]> {
        match vals.get(k) {
            None => Ok([0.0; 5]),
            Some(v) if v.len() == 5 && v.iter().all(|x| x.is_finite() && *x >= 0.0) => {
                Ok([v[0], v[1], v[2], v[3], v[4]])
            }
            Some(v) => Err(err(
                src,
                n,
                format!("{k} = {v:?} must be five non-negative numbers (x, y, roll, wind-up, yaw)"),
            )),
        }
    };
    let band = (one("rate")?, one("friction")?);
    let env = (
        one("rate_loading")?,
        one("force_loading")?,
        one("rate_unloading")?,
        one("force_unloading")?,
    );
    let (loading, unloading) = match (band, env) {
        ((Some(k), f), (None, None, None, None)) => {
            let f = f.unwrap_or(0.0);
            if k < 0.0 || f < 0.0 {
                return Err(err(
                    src,
                    n,
                    format!("rate = {k} and friction = {f} must not be negative"),
                ));
            }
            ((k, f), (k, -f))
        }
        ((None, None), (Some(ku), Some(fu), Some(kd), Some(fd))) => {
            if ku < 0.0 || kd < 0.0 || fu < fd {
                return Err(err(
                    src,
                    n,
                    format!(
                        "rate_loading = {ku}, rate_unloading = {kd} must not be negative and \
                         force_loading = {fu} not below force_unloading = {fd}"
                    ),
                ));
            }
            ((ku, fu), (kd, fd))
        }
        _ => {
            return Err(err(
                src,
                n,
                "give `rate` (and `friction`), or all four of rate_loading, force_loading, \
                 rate_unloading, force_unloading",
            ))
        }
    };
    let beta_m = one("beta")?.unwrap_or(0.005);
    if !(beta_m > 0.0) {
        return Err(err(src, n, format!("beta = {beta_m} must be positive (m)")));
    }
    let damping_z = one("damping")?.unwrap_or(0.0);
    if damping_z < 0.0 {
        return Err(err(
            src,
            n,
            format!("damping = {damping_z} must not be negative"),
        ));
    }
    Ok(LeafSpringSpec {
        loading,
        unloading,
        beta_m,
        damping_z,
        preload_n: one("preload")?.unwrap_or(0.0),
        stiffness: five("stiffness")?,
        damping: five("location_damping")?,
    })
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
        "leaf_spring" => ElementKind::LeafSpring(leaf_spring(src, n)?),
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
    validate::unique(
        src,
        n,
        "force element",
        &name,
        model.elements.iter().map(|e| &e.name),
    )?;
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
