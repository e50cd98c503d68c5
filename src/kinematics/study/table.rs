//! The study grid, its Pareto front, its CSV and the merge of shard CSVs.

use super::{Variant, Vary, OBJECTIVES};
use crate::error::{Error, Result};

/// Number of variants in the full grid of `vary`.
pub fn grid_size(vary: &[Vary]) -> usize {
    vary.iter().map(|v| v.values.len()).product()
}

/// Parameter values of grid variant `index` (last property varies fastest).
pub fn grid_params(vary: &[Vary], mut index: usize) -> Vec<f64> {
    let mut out = vec![0.0; vary.len()];
    for (k, v) in vary.iter().enumerate().rev() {
        out[k] = v.values[index % v.values.len()];
        index /= v.values.len();
    }
    out
}

/// Sets `pareto` on the ok variants no other ok variant dominates (all objectives minimised).
pub fn mark_pareto(vs: &mut [Variant]) {
    let ok: Vec<usize> = (0..vs.len()).filter(|&i| vs[i].status == "ok").collect();
    let dominated = |a: &[f64], b: &[f64]| {
        b.iter().zip(a).all(|(x, y)| x <= y) && b.iter().zip(a).any(|(x, y)| x < y)
    };
    let flags: Vec<bool> = ok
        .iter()
        .map(|&i| {
            !ok.iter()
                .any(|&j| j != i && dominated(&vs[i].objectives, &vs[j].objectives))
        })
        .collect();
    for v in vs.iter_mut() {
        v.pareto = false;
    }
    for (k, &i) in ok.iter().enumerate() {
        vs[i].pareto = flags[k];
    }
}

/// CSV of a study: `variant`, the parameters, the objectives, `status`, `pareto`.
pub fn to_csv(names: &[String], objectives: &[String], vs: &[Variant]) -> String {
    let mut s = String::from("variant");
    for n in names.iter().chain(objectives) {
        s.push(',');
        s.push_str(n);
    }
    s.push_str(",status,pareto\n");
    for v in vs {
        s.push_str(&v.index.to_string());
        for x in v.params.iter().chain(&v.objectives) {
            if x.is_finite() {
                s.push_str(&format!(",{x:.9e}"));
            } else {
                s.push(',');
            }
        }
        s.push_str(&format!(",{},{}\n", v.status, if v.pareto { 1 } else { 0 }));
    }
    s
}

/// Reads shard CSVs written by [`to_csv`] and merges them (sorted by variant, Pareto flags
/// recomputed over the union). Returns the parameter and objective names and the variants.
pub fn merge(texts: &[(String, String)]) -> Result<(Vec<String>, Vec<String>, Vec<Variant>)> {
    let mut header: Option<Vec<String>> = None;
    let mut vs = Vec::new();
    for (file, text) in texts {
        let mut lines = text.lines();
        let h: Vec<String> = lines
            .next()
            .unwrap_or("")
            .split(',')
            .map(str::to_string)
            .collect();
        if h.len() < 4
            || h[0] != "variant"
            || h[h.len() - 2] != "status"
            || h[h.len() - 1] != "pareto"
        {
            return Err(Error::Input(format!(
                "{file}: not a study CSV (header `{}`)",
                h.join(",")
            )));
        }
        match &header {
            None => header = Some(h.clone()),
            Some(prev) if *prev != h => {
                return Err(Error::Input(format!(
                    "{file}: columns differ from the first shard's"
                )))
            }
            _ => {}
        }
        for (ln, line) in lines.enumerate() {
            let c: Vec<&str> = line.split(',').collect();
            if c.len() != h.len() {
                return Err(Error::Input(format!(
                    "{file}: line {}: {} fields, expected {}",
                    ln + 2,
                    c.len(),
                    h.len()
                )));
            }
            let num = |x: &str| {
                if x.is_empty() {
                    Ok(f64::NAN)
                } else {
                    x.parse::<f64>()
                }
            };
            let values: std::result::Result<Vec<f64>, _> =
                c[1..c.len() - 2].iter().map(|x| num(x)).collect();
            let values = values
                .map_err(|_| Error::Input(format!("{file}: line {}: not a number", ln + 2)))?;
            let index: usize = c[0].parse().map_err(|_| {
                Error::Input(format!("{file}: line {}: variant `{}`", ln + 2, c[0]))
            })?;
            vs.push((index, values, c[c.len() - 2].to_string()));
        }
    }
    let h = header.ok_or_else(|| Error::Input("no shard files".into()))?;
    split_columns(&h, vs)
}

/// Splits the value columns into parameters and objectives (the objectives are the names in
/// [`OBJECTIVES`] or, for scene studies, `[scene/]column:figure` — a property name has no
/// colon) and rebuilds the variants.
fn split_columns(
    h: &[String],
    vs: Vec<(usize, Vec<f64>, String)>,
) -> Result<(Vec<String>, Vec<String>, Vec<Variant>)> {
    let cols = &h[1..h.len() - 2];
    let first_obj = cols
        .iter()
        .position(|c| OBJECTIVES.iter().any(|(n, _)| n == c) || c.contains(':'))
        .ok_or_else(|| Error::Input("no objective columns in the shard files".into()))?;
    let (params, objectives) = (cols[..first_obj].to_vec(), cols[first_obj..].to_vec());
    let mut out: Vec<Variant> = vs
        .into_iter()
        .map(|(index, values, status)| Variant {
            index,
            params: values[..first_obj].to_vec(),
            objectives: values[first_obj..].to_vec(),
            status,
            pareto: false,
        })
        .collect();
    out.sort_by_key(|v| v.index);
    out.dedup_by_key(|v| v.index);
    mark_pareto(&mut out);
    Ok((params, objectives, out))
}
