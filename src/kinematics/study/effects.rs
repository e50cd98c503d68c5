//! Main effects of a grid study: for each varied property and each of its values, the mean of
//! every objective over the variants at that value (the ok ones). On a full grid this is the
//! design-of-experiments main effect: how an objective moves with one property, the others
//! averaged over their levels.

use super::Variant;

/// One value of one varied property and the objectives' means there.
#[derive(Debug, Clone, PartialEq)]
pub struct LevelMean {
    /// Index of the property (in the study's order).
    pub param: usize,
    /// Its value.
    pub value: f64,
    /// Ok variants at the value.
    pub variants: usize,
    /// Mean of each objective over them (NaN when none).
    pub means: Vec<f64>,
}

/// The level means of `vs` (`n_params` properties), property by property, values ascending.
pub fn level_means(n_params: usize, vs: &[Variant]) -> Vec<LevelMean> {
    let n_obj = vs.first().map(|v| v.objectives.len()).unwrap_or(0);
    let mut out = Vec::new();
    for p in 0..n_params {
        let mut values: Vec<f64> = vs.iter().map(|v| v.params[p]).collect();
        values.sort_by(f64::total_cmp);
        values.dedup();
        for value in values {
            let at: Vec<&Variant> = vs
                .iter()
                .filter(|v| v.params[p] == value && v.status == "ok")
                .collect();
            let means = (0..n_obj)
                .map(|k| at.iter().map(|v| v.objectives[k]).sum::<f64>() / at.len() as f64)
                .collect();
            out.push(LevelMean {
                param: p,
                value,
                variants: at.len(),
                means,
            });
        }
    }
    out
}

/// The level means as CSV: `property, value, variants`, then one column per objective.
pub fn effects_csv(names: &[String], objectives: &[String], means: &[LevelMean]) -> String {
    let mut s = String::from("property,value,variants");
    for o in objectives {
        s.push(',');
        s.push_str(o);
    }
    s.push('\n');
    for m in means {
        s.push_str(&format!(
            "{},{:.9e},{}",
            names[m.param], m.value, m.variants
        ));
        for x in &m.means {
            s.push_str(&format!(",{x:.9e}"));
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On the full 3 × 2 grid of f = a + 10 b, the mean at a = a_i is a_i + 10 mean(b) and at
    /// b = b_j it is mean(a) + 10 b_j; a failed variant is left out of its levels.
    #[test]
    fn the_level_means_of_an_additive_objective_are_its_terms() {
        let (a, b) = ([1.0, 2.0, 4.0], [0.5, 1.5]);
        let mut vs = Vec::new();
        for (i, &x) in a.iter().enumerate() {
            for (j, &y) in b.iter().enumerate() {
                vs.push(Variant {
                    index: i * 2 + j,
                    params: vec![x, y],
                    objectives: vec![x + 10.0 * y],
                    status: "ok".into(),
                    pareto: false,
                });
            }
        }
        let m = level_means(2, &vs);
        assert_eq!(m.len(), 5);
        for (k, &x) in a.iter().enumerate() {
            assert_eq!((m[k].param, m[k].value, m[k].variants), (0, x, 2));
            assert!((m[k].means[0] - (x + 10.0)).abs() < 1e-12);
        }
        for (k, &y) in b.iter().enumerate() {
            assert_eq!((m[3 + k].param, m[3 + k].value), (1, y));
            assert!((m[3 + k].means[0] - (7.0 / 3.0 + 10.0 * y)).abs() < 1e-12);
        }
        vs[0].status = "diverged".into();
        vs[0].objectives = vec![f64::NAN];
        let m = level_means(2, &vs);
        assert_eq!(m[0].variants, 1);
        assert!((m[0].means[0] - 16.0).abs() < 1e-12);
        let csv = effects_csv(&["a".into(), "b".into()], &["f".into()], &m);
        assert!(csv.starts_with("property,value,variants,f\na,1.000000000e0,1,1.6"));
    }
}
