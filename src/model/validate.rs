//! Model validation: names, references, mass properties, axes and the tree structure.

use super::attr::err;
use super::load::Src;
use super::{Joint, JointKind, Model};
use crate::error::{Error, Location, Result};
use nalgebra::{SymmetricEigen, Vector3};

/// `name` is new among `existing` names of this `kind`.
pub(super) fn unique<'a>(
    src: &Src,
    node: roxmltree::Node,
    kind: &str,
    name: &str,
    mut existing: impl Iterator<Item = &'a String>,
) -> Result<()> {
    if existing.any(|e| e == name) {
        return Err(err(src, node, format!("duplicate {kind} name \"{name}\"")));
    }
    Ok(())
}

/// [`unique`] among the model's force elements.
pub(super) fn unique_element(
    src: &Src,
    node: roxmltree::Node,
    model: &Model,
    name: &str,
) -> Result<()> {
    unique(
        src,
        node,
        "force element",
        name,
        model.elements.iter().map(|e| &e.name),
    )
}

/// Resolves a link name used by `node`'s attribute `what`.
pub(super) fn link_ref(
    src: &Src,
    model: &Model,
    node: roxmltree::Node,
    name: &str,
    what: &str,
) -> Result<usize> {
    model.link_index(name).ok_or_else(|| {
        err(
            src,
            node,
            format!("{what}=\"{name}\": no link named \"{name}\" in the model"),
        )
    })
}

/// A joint's axis, normalised; zero-length axes are an error for axis-based joints.
pub(super) fn joint_axis(src: &Src, node: roxmltree::Node, j: &Joint) -> Result<Vector3<f64>> {
    let n = j.axis.norm();
    let needs = matches!(
        j.kind,
        JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
    );
    if !n.is_finite() {
        return Err(err(
            src,
            node,
            format!(
                "axis xyz=\"{:?} {:?} {:?}\" is too long to normalise (its length overflows)",
                j.axis.x, j.axis.y, j.axis.z
            ),
        ));
    }
    if n < 1e-12 {
        if needs {
            return Err(err(
                src,
                node,
                format!(
                    "axis xyz=\"{} {} {}\" has zero length",
                    j.axis.x, j.axis.y, j.axis.z
                ),
            ));
        }
        return Ok(Vector3::x());
    }
    Ok(j.axis / n)
}

fn at(model: &Model, line: u32) -> Location {
    Location::new(&model.source, line)
}

/// Whole-model checks after all parts are read.
pub(super) fn validate(src: &Src, model: &mut Model) -> Result<()> {
    let _ = src;
    // Joint names (standard and Drake joints share one name space).
    let mut seen = std::collections::HashSet::new();
    for j in &model.joints {
        if !seen.insert(j.name.as_str()) {
            return Err(Error::model(
                j.at.clone(),
                format!("joint \"{}\"", j.name),
                format!("duplicate joint name \"{}\"", j.name),
            ));
        }
    }
    // Drake's convention: with a `world` link, every other link without a parent joint is a
    // free body (an implicit floating joint from the world at the identity pose).
    if let Some(world) = model.link_index("world") {
        let mut has_parent = vec![false; model.links.len()];
        for j in &model.joints {
            has_parent[j.child] = true;
        }
        if !has_parent[world] {
            let free: Vec<usize> = (0..model.links.len())
                .filter(|&l| l != world && !has_parent[l])
                .collect();
            for &l in &free {
                let name = format!("{}_floating", model.links[l].name);
                model.joints.push(Joint {
                    name,
                    kind: JointKind::Floating,
                    parent: world,
                    child: l,
                    origin: super::Pose::identity(),
                    axis: Vector3::x(),
                    limits: None,
                    mimic: None,
                    at: model.links[l].at.clone(),
                });
            }
            if !free.is_empty() {
                let names: Vec<String> = free
                    .iter()
                    .map(|&l| format!("\"{}\"", model.links[l].name))
                    .collect();
                model.notes.push(format!(
                    "{}: link(s) {} have no parent joint: free bodies on implicit floating joints from \"world\", as in Drake",
                    model.source,
                    names.join(", ")
                ));
            }
        }
    }
    // Tree structure: one parent per link, one root, no cycle.
    let n = model.links.len();
    let mut parent_of: Vec<Option<usize>> = vec![None; n];
    for (ji, j) in model.joints.iter().enumerate() {
        if j.parent == j.child {
            return Err(Error::model(
                j.at.clone(),
                format!("joint \"{}\"", j.name),
                format!(
                    "parent and child are the same link \"{}\" (a cycle)",
                    model.links[j.child].name
                ),
            ));
        }
        if let Some(other) = parent_of[j.child] {
            return Err(Error::model(
                j.at.clone(),
                format!("joint \"{}\"", j.name),
                format!(
                    "link \"{}\" is already the child of joint \"{}\": a link has one parent; \
                     close the loop with a <drake:ball_constraint> instead",
                    model.links[j.child].name, model.joints[other].name
                ),
            ));
        }
        parent_of[j.child] = Some(ji);
    }
    if n == 0 {
        return Err(Error::model(
            at(model, 0),
            "<robot>",
            "the model has no links",
        ));
    }
    let roots: Vec<usize> = (0..n).filter(|&l| parent_of[l].is_none()).collect();
    match roots.len() {
        1 => model.root = roots[0],
        0 => {
            let j = &model.joints[0];
            return Err(Error::model(
                j.at.clone(),
                format!("joint \"{}\"", j.name),
                "the joints form a cycle: every link has a parent, so there is no root",
            ));
        }
        _ => {
            let names: Vec<_> = roots
                .iter()
                .map(|&r| format!("\"{}\"", model.links[r].name))
                .collect();
            return Err(Error::model(
                model.links[roots[1]].at.clone(),
                format!("link \"{}\"", model.links[roots[1]].name),
                format!(
                    "the model has more than one root link ({}): connect them with joints \
                     (a floating joint for a free body)",
                    names.join(", ")
                ),
            ));
        }
    }
    // Tree order by a breadth-first walk from the root (linear in the model size); every link
    // must be reached, the unreached ones sit on a cycle.
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for j in &model.joints {
        children[j.parent].push(j.child);
    }
    let mut order = Vec::with_capacity(n);
    let mut reached = vec![false; n];
    order.push(model.root);
    reached[model.root] = true;
    let mut i = 0;
    while i < order.len() {
        for &c in &children[order[i]] {
            if !reached[c] {
                reached[c] = true;
                order.push(c);
            }
        }
        i += 1;
    }
    if let Some(l) = (0..n).find(|&l| !reached[l]) {
        let j = &model.joints[parent_of[l].unwrap_or(0)];
        return Err(Error::model(
            j.at.clone(),
            format!("joint \"{}\"", j.name),
            format!(
                "link \"{}\" lies on a cycle of joints: close loops with <drake:ball_constraint>",
                model.links[l].name
            ),
        ));
    }
    model.order = order;
    model.parent = parent_of.clone();
    // Mass properties. A link welded to its parent (or the root) may be a point mass or
    // massless, as Drake accepts: its mass lumps into the body it is welded to.
    let mut mass_notes = Vec::new();
    for (li, l) in model.links.iter().enumerate() {
        let Some(i) = &l.inertial else { continue };
        let el = format!("link \"{}\"", l.name);
        let welded = li == model.root
            || parent_of[li].is_some_and(|j| model.joints[j].kind == JointKind::Fixed);
        let finite = i.mass.is_finite()
            && i.inertia.iter().all(|x| x.is_finite())
            && i.origin.translation.vector.iter().all(|x| x.is_finite());
        if !finite {
            return Err(Error::model(
                l.at.clone(),
                el,
                "mass, inertia or centre of mass is not finite",
            ));
        }
        let mass_ok = i.mass > 0.0 || (welded && i.mass == 0.0);
        if !mass_ok {
            return Err(Error::model(
                l.at.clone(),
                el,
                format!(
                    "mass value=\"{}\" must be positive{}",
                    i.mass,
                    if welded {
                        " (or zero on a fixed joint)"
                    } else {
                        ""
                    }
                ),
            ));
        }
        let eig = SymmetricEigen::new(i.inertia).eigenvalues;
        let (mut e, tol) = ([eig[0], eig[1], eig[2]], 1e-9 * eig.abs().max().max(1e-300));
        e.sort_by(f64::total_cmp);
        let point_mass = welded && e.iter().all(|x| x.abs() <= tol.max(1e-12));
        if point_mass {
            continue;
        }
        let invalid = e[0] <= 0.0 || e[0] + e[1] < e[2] - tol;
        if invalid && welded {
            mass_notes.push(format!(
                "{}: link \"{}\": inertia (principal moments {:.3e}, {:.3e}, {:.3e} kg m²) is not physically valid; it is welded and lumps into the body it is fixed to",
                l.at, l.name, e[0], e[1], e[2]
            ));
            continue;
        }
        if e[0] <= 0.0 {
            return Err(Error::model(
                l.at.clone(),
                el,
                format!(
                    "inertia is not positive definite (principal moments {:.6e}, {:.6e}, {:.6e} kg m²){}",
                    e[0], e[1], e[2],
                    if welded { "; a link on a fixed joint may also have zero inertia (a point mass)" } else { "" }
                ),
            ));
        }
        if e[0] + e[1] < e[2] - tol {
            return Err(Error::model(
                l.at.clone(),
                el,
                format!(
                    "inertia violates the triangle inequality: principal moments {:.6e} + {:.6e} < {:.6e} kg m²",
                    e[0], e[1], e[2]
                ),
            ));
        }
    }
    model.notes.extend(mass_notes);
    if !model.total_mass().is_finite() {
        return Err(Error::model(
            at(model, 0),
            "<robot>",
            format!("the total mass overflows ({} kg)", model.total_mass()),
        ));
    }
    // Moving links without mass are fine for kinematics (K&C, sweeps), as urdfdom reads them;
    // a dynamic run refuses them (`Simulation` names the link).
    let mut massless = Vec::new();
    for (l, link) in model.links.iter().enumerate() {
        if link.inertial.is_some() || l == model.root {
            continue;
        }
        if let Some(ji) = parent_of[l] {
            if model.joints[ji].kind != JointKind::Fixed {
                massless.push(format!("\"{}\"", link.name));
            }
        }
    }
    if !massless.is_empty() {
        let n = massless.len();
        massless.truncate(8);
        model.notes.push(format!(
            "{}: {n} moving link(s) without <inertial> ({}{}): kinematics only; a dynamic run needs their mass and inertia",
            model.source,
            massless.join(", "),
            if n > 8 { ", ..." } else { "" }
        ));
    }
    // Tyres act between the ground (the root) and their wheel, whose frame's y axis (the spin
    // axis) must point to the vehicle's left at the design pose (ISO 8855).
    let poses = model.design_poses();
    for (l, p) in poses.iter().enumerate() {
        let ok = p.translation.vector.iter().all(|x| x.is_finite())
            && p.rotation.coords.iter().all(|x| x.is_finite());
        if !ok {
            let link = &model.links[l];
            return Err(Error::model(
                link.at.clone(),
                format!("link \"{}\"", link.name),
                "its design pose is not finite (joint origins too large: the sum of the offsets overflows)",
            ));
        }
    }
    let root = model.root;
    for e in &mut model.elements {
        if matches!(e.kind, super::ElementKind::Tyre(_)) {
            let link = e.b.link;
            if link == root
                || model.parent[link].is_some_and(|j| {
                    model.joints[j].kind == JointKind::Fixed && model.joints[j].parent == root
                })
            {
                return Err(Error::model(
                    e.at.clone(),
                    format!("tyre \"{}\"", e.name),
                    format!(
                        "link \"{}\" is fixed to the ground: a tyre needs a wheel that moves",
                        model.links[link].name
                    ),
                ));
            }
            let a = poses[link].rotation * Vector3::y();
            if a.y < 0.5 {
                return Err(Error::model(
                    e.at.clone(),
                    format!("tyre \"{}\"", e.name),
                    format!(
                        "the spin axis of link \"{}\" (its frame's y axis) points ({:.3}, {:.3}, {:.3}) at the design pose; it must point to the vehicle's left (+y, ISO 8855): rotate the wheel frame, not the tyre",
                        model.links[link].name, a.x, a.y, a.z
                    ),
                ));
            }
            e.a.link = root;
        }
    }
    // Closures should be assembled at the design pose.
    for c in &model.closures {
        let pa = poses[c.body_a] * c.p_a;
        let pb = poses[c.body_b] * c.p_b;
        let gap = (pa - pb).norm();
        if !gap.is_finite() {
            return Err(Error::model(
                c.at.clone(),
                format!("ball constraint \"{}\"", c.name),
                "its points are not finite at the design pose (p_AP or p_BQ too large)",
            ));
        }
        if gap > 1e-6 {
            model.notes.push(format!(
                "{}: ball constraint \"{}\" is open by {:.3e} m at the design pose",
                c.at.clone(),
                c.name,
                gap
            ));
        }
    }
    Ok(())
}
