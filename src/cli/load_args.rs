//! The flags every command that reads a model file shares: xacro properties and arguments,
//! package folders and the loader's limits.

use crate::model::{Arg, Limits, LoadOptions, Override};
use clap::Args;
use std::path::PathBuf;

/// How a model file is read.
#[derive(Debug, Clone, Args)]
pub struct ModelArgs {
    /// Override a top-level xacro property: --set name=value (repeatable; SI units).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<Override>,
    /// A hardpoint table (CSV with columns name, x_m, y_m, z_m; m): each row sets the xacro
    /// properties NAME_x, NAME_y, NAME_z (applied before --set). `truckdyn model hardpoints`
    /// writes one.
    #[arg(long, value_name = "FILE.csv")]
    pub hardpoints: Option<PathBuf>,
    /// A xacro argument, as ROS's name:=value: --arg name:=value (repeatable; text).
    #[arg(long = "arg", value_name = "NAME:=VALUE")]
    pub arg: Vec<Arg>,
    /// A folder searched for ROS packages by $(find pkg) and package:// (repeatable; searched
    /// before ROS_PACKAGE_PATH; a package is a folder holding a package.xml).
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_path: Vec<PathBuf>,
    /// Deepest nesting of elements, macro calls, includes and property references (levels).
    #[arg(long, value_name = "LEVELS", default_value_t = Limits::default().max_depth)]
    pub max_depth: usize,
    /// Deepest nesting inside one ${...} expression (levels).
    #[arg(long, value_name = "LEVELS", default_value_t = Limits::default().max_expression_depth)]
    pub max_expression_depth: usize,
    /// Most macro calls, block insertions and includes in one expansion (count).
    #[arg(long, value_name = "N", default_value_t = Limits::default().max_expansions)]
    pub max_expansions: usize,
    /// Largest expanded document, and largest string or list built on the way (bytes).
    #[arg(long, value_name = "BYTES", default_value_t = Limits::default().max_output_bytes)]
    pub max_output_bytes: usize,
    /// Largest input file (bytes).
    #[arg(long, value_name = "BYTES", default_value_t = Limits::default().max_file_bytes)]
    pub max_file_bytes: usize,
}

impl ModelArgs {
    /// The load options these flags give (reads the --hardpoints table).
    pub fn options(&self) -> crate::error::Result<LoadOptions> {
        Ok(LoadOptions {
            overrides: overrides(self.hardpoints.as_deref(), &self.set)?,
            args: self.arg.clone(),
            package_paths: self.package_path.clone(),
            limits: Limits {
                max_depth: self.max_depth,
                max_expression_depth: self.max_expression_depth,
                max_expansions: self.max_expansions,
                max_output_bytes: self.max_output_bytes,
                max_file_bytes: self.max_file_bytes,
            },
        })
    }
}

/// The overrides of a hardpoint table (if any) followed by the --set ones (which win).
pub fn overrides(
    hardpoints: Option<&std::path::Path>,
    set: &[Override],
) -> crate::error::Result<Vec<Override>> {
    let mut o = match hardpoints {
        Some(p) => crate::kinematics::hardpoints::read_overrides(p)?,
        None => Vec::new(),
    };
    o.retain(|h| !set.iter().any(|s| s.name == h.name));
    o.extend(set.iter().cloned());
    Ok(o)
}
