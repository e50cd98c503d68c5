//! `truckdyn:leaf_spring`: the leaf spring's parameters, in the element or in a TOML file.

use super::attr::{self, err, only_attrs};
use super::extensions::{join_clean, model_dir};
use super::load::Src;
use super::LeafSpringSpec;
use crate::error::Result;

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
pub(super) fn leaf_spring(src: &Src, n: roxmltree::Node) -> Result<LeafSpringSpec> {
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
