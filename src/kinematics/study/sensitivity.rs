//! Finite-difference sensitivities of the objectives to the model's properties.

use super::Study;
use crate::model::Override;
use rayon::prelude::*;

/// The finite-difference gradients of the objectives with respect to one property.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    /// The property.
    pub property: String,
    /// Its value.
    pub value: f64,
    /// d(objective)/d(property), per objective.
    pub gradient: Vec<f64>,
    /// `ok` or why a perturbed variant failed.
    pub status: String,
}

impl Study {
    /// Finite-difference sensitivities: for each property (name, value) the central
    /// difference (f(x + h) − f(x − h)) / 2h of every objective, in parallel — of the signed
    /// bump, roll and compliance steer (the gradient of their absolute values is undefined
    /// where they vanish, at a good design). A property whose perturbed variants fail gets
    /// NaNs and the reason.
    pub fn sensitivity(&self, params: &[(String, f64)], h: f64) -> Vec<Sensitivity> {
        params
            .par_iter()
            .map(|(name, x)| {
                let at = |v: f64| {
                    self.evaluate_with(
                        &[Override {
                            name: name.clone(),
                            value: format!("{v:?}"),
                        }],
                        true,
                    )
                };
                let r = at(x + h).and_then(|p| Ok((p, at(x - h)?)));
                match r {
                    Ok((p, m)) => Sensitivity {
                        property: name.clone(),
                        value: *x,
                        gradient: p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect(),
                        status: "ok".into(),
                    },
                    Err(e) => Sensitivity {
                        property: name.clone(),
                        value: *x,
                        gradient: vec![f64::NAN; self.objectives.len()],
                        status: e.to_string().replace([',', '\n'], ";"),
                    },
                }
            })
            .collect()
    }
}
