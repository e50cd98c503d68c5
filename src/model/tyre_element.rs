//! `truckdyn:tyre`: a tyre element from its .tir property file.

use super::attr::{self, err, only_attrs, opt_num, req};
use super::extensions::{join_clean, model_dir, non_negative};
use super::load::Src;
use super::tyre_params::TyreParams;
use super::xacro::prefix_of;
use super::{validate, Attachment, ElementKind, ElementSpec, Model, TyreContact, TyreSpec};
use crate::error::Result;

/// `<truckdyn:tyre name= link= tir= [contact=] [twin_spacing=] [relaxation_length_x=]
/// [relaxation_length_y=] [low_speed_damping=] [mirror=]>` with an optional
/// `<truckdyn:scaling LMUX=".." .../>` child.
pub(super) fn tyre(src: &Src, model: &mut Model, n: roxmltree::Node) -> Result<()> {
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
    validate::unique_element(src, n, model, &name)?;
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
