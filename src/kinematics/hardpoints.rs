//! Hardpoint tables: the named design points of a suspension template
//! (`<truckdyn:hardpoint>`), written as CSV (`truckdyn model hardpoints`) and read back as the
//! xacro property overrides that place them (`--hardpoints FILE.csv`).
//!
//! Convention of the templates (urdf/subsystems/double_wishbone.xacro): hardpoint `NAME` is
//! the three top-level properties `NAME_x`, `NAME_y`, `NAME_z` (m, left side, in the frame of
//! the link named by the hardpoint). A table row `lbj,chassis,0,0.87,0.32` therefore becomes
//! `--set lbj_x=0 --set lbj_y=0.87 --set lbj_z=0.32`; the loader refuses a row whose
//! properties the file does not define.

use crate::error::{Error, Result};
use crate::model::{Model, Override};
use std::path::Path;

/// The columns of a hardpoint table.
pub const COLUMNS: &[&str] = &["name", "link", "x_m", "y_m", "z_m"];

/// Largest hardpoint file read (bytes).
const MAX_BYTES: u64 = 1 << 20;

/// The model's hardpoint table as CSV (header [`COLUMNS`], full precision).
pub fn table_csv(model: &Model) -> String {
    let mut s = COLUMNS.join(",");
    s.push('\n');
    for h in &model.hardpoints {
        s.push_str(&format!(
            "{},{},{},{},{}\n",
            h.name, model.links[h.link].name, h.point.x, h.point.y, h.point.z
        ));
    }
    s
}

/// The property overrides a hardpoint table sets: for each row `NAME_x`, `NAME_y`, `NAME_z`.
/// Columns are found by name (`name`, `x_m`, `y_m`, `z_m`; `link` and others are ignored);
/// errors name the file, the line and the value.
pub fn read_overrides(path: &Path) -> Result<Vec<Override>> {
    let shown = path.display();
    let meta = std::fs::metadata(path)
        .map_err(|e| Error::Input(format!("{shown}: cannot read the hardpoint table: {e}")))?;
    if meta.len() > MAX_BYTES {
        return Err(Error::Input(format!(
            "{shown}: {} bytes is larger than the {MAX_BYTES}-byte limit of a hardpoint table",
            meta.len()
        )));
    }
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::Input(format!("{shown}: cannot read the hardpoint table: {e}")))?;
    parse_overrides(&text, &shown.to_string())
}

/// [`read_overrides`] on text; `file` names it in errors.
pub fn parse_overrides(text: &str, file: &str) -> Result<Vec<Override>> {
    let mut rd = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let header = rd
        .headers()
        .map_err(|e| Error::Input(format!("{file}: {e}")))?
        .clone();
    let col = |n: &str| {
        header.iter().position(|h| h == n).ok_or_else(|| {
            Error::Input(format!(
                "{file}: line 1: the hardpoint table has no column `{n}` (columns: {})",
                COLUMNS.join(", ")
            ))
        })
    };
    let (ni, xi, yi, zi) = (col("name")?, col("x_m")?, col("y_m")?, col("z_m")?);
    let mut out = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for rec in rd.records() {
        let rec = rec.map_err(|e| Error::Input(format!("{file}: {e}")))?;
        let line = rec.position().map(|p| p.line()).unwrap_or(0);
        let name = rec.get(ni).unwrap_or("");
        let ok_name =
            !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ok_name {
            return Err(Error::Input(format!(
                "{file}: line {line}: hardpoint name `{name}` must be letters, digits and _"
            )));
        }
        if !seen.insert(name.to_string()) {
            return Err(Error::Input(format!(
                "{file}: line {line}: hardpoint `{name}` is given twice"
            )));
        }
        for (axis, i) in [("x", xi), ("y", yi), ("z", zi)] {
            let raw = rec.get(i).unwrap_or("");
            let v: f64 = raw.parse().ok().filter(|v: &f64| v.is_finite()).ok_or_else(|| {
                Error::Input(format!(
                    "{file}: line {line}: hardpoint `{name}`: {axis}_m = `{raw}` is not a finite number (m)"
                ))
            })?;
            out.push(Override {
                name: format!("{name}_{axis}"),
                value: format!("{v:?}"),
            });
        }
        if out.len() > 3 * 10_000 {
            return Err(Error::Input(format!("{file}: more than 10000 hardpoints")));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_become_property_overrides_and_bad_values_name_the_line() {
        let o =
            parse_overrides("name,link,x_m,y_m,z_m\nlbj,chassis,0,0.87,0.32\n", "t.csv").unwrap();
        let s: Vec<String> = o
            .iter()
            .map(|o| format!("{}={}", o.name, o.value))
            .collect();
        assert_eq!(s, ["lbj_x=0.0", "lbj_y=0.87", "lbj_z=0.32"]);
        let e = parse_overrides("name,x_m,y_m,z_m\nlbj,0,nan,1\n", "t.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("t.csv: line 2") && e.contains("y_m = `nan`"),
            "{e}"
        );
        let e = parse_overrides("name,x_m,y_m\nlbj,0,1\n", "t.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("no column `z_m`"), "{e}");
        let e = parse_overrides("name,x_m,y_m,z_m\nlbj,0,1,1\nlbj,0,1,1\n", "t.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("twice"), "{e}");
    }
}
