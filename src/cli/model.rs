//! `truckdyn model check` and `truckdyn model expand`.

use crate::error::Result;
use crate::model::{self, LoadOptions, Model};
use std::fmt::Write;
use std::path::Path;

pub(super) fn check(file: &Path, opts: &LoadOptions) -> Result<()> {
    let m = model::load(file, opts)?;
    for n in &m.notes {
        eprintln!("note: {n}");
    }
    super::emit(&report(&m), None)
}

pub(super) fn expand(file: &Path, opts: &LoadOptions, out: Option<&Path>) -> Result<()> {
    let ex = model::expand_file(file, opts)?;
    for n in &ex.notes {
        eprintln!("note: {n}");
    }
    super::emit(&ex.text, out)
}

pub(super) fn hardpoints(file: &Path, opts: &LoadOptions, out: Option<&Path>) -> Result<()> {
    let m = model::load(file, opts)?;
    for n in &m.notes {
        eprintln!("note: {n}");
    }
    if m.hardpoints.is_empty() {
        return Err(crate::error::Error::Input(format!(
            "{}: the model declares no <truckdyn:hardpoint> (suspension templates do)",
            m.source
        )));
    }
    super::emit(&crate::kinematics::hardpoints::table_csv(&m), out)
}

fn fmt3(v: &[f64]) -> String {
    format!("{:.4} {:.4} {:.4}", v[0], v[1], v[2])
}

/// The subsystems of a model written over several xacro files: per file (in order of first
/// appearance) the links, their mass and the force elements it writes. Nothing for one file.
fn subsystems(m: &Model, s: &mut String) {
    let mut files: Vec<(&str, Vec<usize>, Vec<usize>)> = Vec::new();
    fn slot<'a>(f: &'a str, files: &mut Vec<(&'a str, Vec<usize>, Vec<usize>)>) -> usize {
        match files.iter().position(|e| e.0 == f) {
            Some(i) => i,
            None => {
                files.push((f, Vec::new(), Vec::new()));
                files.len() - 1
            }
        }
    }
    for (i, l) in m.links.iter().enumerate() {
        let k = slot(&l.at.file, &mut files);
        files[k].1.push(i);
    }
    for (i, e) in m.elements.iter().enumerate() {
        let k = slot(&e.at.file, &mut files);
        files[k].2.push(i);
    }
    if files.len() < 2 {
        return;
    }
    let _ = writeln!(
        s,
        "subsystems (the files that write links and force elements):"
    );
    for (f, links, elems) in &files {
        let mass = links
            .iter()
            .filter_map(|&l| m.links[l].inertial.map(|i| i.mass))
            .fold(0.0, |a, b| a + b);
        let plural = |n: usize, w: &str| format!("{n} {w}{}", if n == 1 { "" } else { "s" });
        let names: Vec<&str> = links.iter().map(|&l| m.links[l].name.as_str()).collect();
        let _ = writeln!(
            s,
            "  {f}: {}, {mass:.3} kg, {}{}{}",
            plural(links.len(), "link"),
            plural(elems.len(), "force element"),
            if names.is_empty() { "" } else { ": " },
            names.join(", ")
        );
    }
}

/// The human-readable tree printed by `model check`.
pub fn report(m: &Model) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "robot \"{}\" ({})", m.name, m.source);
    let _ = writeln!(
        s,
        "links: {}  joints: {}  closures: {}  force elements: {}",
        m.links.len(),
        m.joints.len(),
        m.closures.len(),
        m.elements.len()
    );
    let _ = writeln!(s, "total mass: {:.3} kg", m.total_mass());
    let mob = crate::kinematics::mobility::mobility(m);
    let _ = writeln!(
        s,
        "degrees of freedom: {} (tree), {} (after closures: closure Jacobian of rank {}{}, {} redundant constraint equations), {} (Grübler count)",
        mob.tree,
        mob.mobility,
        mob.rank,
        if mob.assembled {
            ""
        } else {
            " at the design pose, which does not assemble: the figure may be wrong"
        },
        mob.redundant,
        mob.grubler
    );
    subsystems(m, &mut s);
    let _ = writeln!(s, "tree:");
    let root_mass = m.links[m.root]
        .inertial
        .map(|i| format!("{:.3} kg", i.mass))
        .unwrap_or_else(|| "massless".into());
    let _ = writeln!(
        s,
        "  {} ({root_mass}, fixed to ground)",
        m.links[m.root].name
    );
    // Children lists once, then an explicit-stack walk: linear in the model, any depth. Deep
    // chains are indented up to a cap so that the text stays linear in size too.
    const MAX_INDENT: usize = 40;
    let mut kids: Vec<Vec<usize>> = vec![Vec::new(); m.links.len()];
    for (ji, j) in m.joints.iter().enumerate() {
        kids[j.parent].push(ji);
    }
    // (joint, depth, is last child, prefix length to keep)
    let mut prefix = String::from("  ");
    let mut stack: Vec<(usize, usize, bool)> = Vec::new();
    for (k, &ji) in kids[m.root].iter().enumerate().rev() {
        stack.push((ji, 1, k + 1 == kids[m.root].len()));
    }
    let mut bars: Vec<bool> = Vec::new();
    while let Some((ji, depth, last)) = stack.pop() {
        bars.truncate(depth - 1);
        prefix.clear();
        prefix.push_str("  ");
        let shown = bars.len().min(MAX_INDENT);
        if bars.len() > MAX_INDENT {
            let _ = write!(prefix, "[+{}] ", bars.len() - MAX_INDENT);
        }
        for &b in &bars[bars.len() - shown..] {
            prefix.push_str(if b { "│  " } else { "   " });
        }
        let j = &m.joints[ji];
        let mass = m.links[j.child]
            .inertial
            .map(|i| format!("{:.3} kg", i.mass))
            .unwrap_or_else(|| "massless".into());
        let axis = match j.kind.dofs() {
            1 => format!(" axis {}", fmt3(j.axis.as_slice())),
            _ => String::new(),
        };
        let mimic = j
            .mimic
            .map(|mm| {
                format!(
                    " mimics \"{}\" (x{} + {}; enforced by the kinematic solver, not by the Rapier world)",
                    m.joints[mm.joint].name, mm.multiplier, mm.offset
                )
            })
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "{prefix}{} {} ({mass})  <- {} \"{}\"{axis}{mimic}",
            if last { "└─" } else { "├─" },
            m.links[j.child].name,
            j.kind.as_str(),
            j.name
        );
        bars.push(!last);
        let c = &kids[j.child];
        for (k, &cj) in c.iter().enumerate().rev() {
            stack.push((cj, depth + 1, k + 1 == c.len()));
        }
    }
    if !m.closures.is_empty() {
        let _ = writeln!(s, "closures (ball constraints):");
        for c in &m.closures {
            let _ = writeln!(
                s,
                "  {}: {} @ ({}) = {} @ ({})",
                c.name,
                m.links[c.body_a].name,
                fmt3(c.p_a.coords.as_slice()),
                m.links[c.body_b].name,
                fmt3(c.p_b.coords.as_slice())
            );
        }
    }
    if !m.elements.is_empty() {
        let _ = writeln!(s, "force elements:");
        for e in &m.elements {
            if let crate::model::ElementKind::Tyre(t) = &e.kind {
                let c = &t.params.c;
                let _ = writeln!(
                    s,
                    "  {} [tyre]: {}, {} ({}, FNOMIN {} N, R0 {} m, {} contact{})",
                    e.name,
                    m.links[e.b.link].name,
                    t.params.file,
                    t.params.format,
                    c.fnomin,
                    c.unloaded_radius,
                    match t.contact {
                        crate::model::TyreContact::Point => "point",
                        crate::model::TyreContact::TandemCam => "tandem-cam",
                    },
                    if t.twin_spacing_m > 0.0 {
                        format!(", twin {} m apart", t.twin_spacing_m)
                    } else {
                        String::new()
                    }
                );
                continue;
            }
            if let crate::model::ElementKind::JointCoupling {
                input,
                output,
                ratio,
                stiffness,
                assist,
                output_prismatic,
                ..
            } = &e.kind
            {
                let _ =
                    writeln!(
                    s,
                    "  {} [{}]: joint {} -> joint {}, ratio {} {}, stiffness {} N m/rad, assist {}",
                    e.name,
                    e.kind.tag(),
                    m.joints[*input].name,
                    m.joints[*output].name,
                    ratio,
                    if *output_prismatic { "m/rad" } else { "rad/rad" },
                    stiffness,
                    assist
                );
                continue;
            }
            let _ = writeln!(
                s,
                "  {} [{}]: {} @ ({}) -- {} @ ({})",
                e.name,
                e.kind.tag(),
                m.links[e.a.link].name,
                fmt3(e.a.pose.translation.vector.as_slice()),
                m.links[e.b.link].name,
                fmt3(e.b.pose.translation.vector.as_slice())
            );
        }
    }
    if !m.frames.is_empty() {
        let _ = writeln!(s, "frames:");
        for f in &m.frames {
            let _ = writeln!(
                s,
                "  {} on {} @ ({})",
                f.name,
                m.links[f.link].name,
                fmt3(f.pose.translation.vector.as_slice())
            );
        }
    }
    s
}
