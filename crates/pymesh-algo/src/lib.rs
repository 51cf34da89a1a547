//! `pymesh-algo`: pymesh's algorithms over [`pymesh_core::Mesh`], one module per
//! algorithm, functions named after PyMesh's Python API.
//!
//! Each function takes the mesh and plain parameters (or an options struct with
//! `Default`) and returns a typed error on bad parameters; nothing here prints.

pub mod attributes;
pub mod carry;
pub mod cleanup;
pub mod generate;
pub mod highlight;
pub mod hull;
pub mod meshstat;
pub mod remesh;
pub mod spatial;

/// Why an algorithm refused its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AlgoError {
    /// A parameter is out of its domain.
    #[error("invalid parameter {name}: {why}")]
    InvalidParameter {
        /// Parameter name, PyMesh's spelling.
        name: &'static str,
        /// What is wrong with it.
        why: String,
    },
    /// No predefined attribute has this name.
    #[error("unknown attribute '{name}'; did you mean '{closest}'?")]
    UnknownAttribute {
        /// The name asked for.
        name: String,
        /// The closest valid name.
        closest: String,
    },
    /// The attribute exists but is not defined on this kind of mesh.
    #[error("attribute '{name}' is not defined on this mesh: {why}")]
    Undefined {
        /// The attribute.
        name: String,
        /// What the mesh lacks.
        why: String,
    },
    /// The mesh holds no attribute of this name.
    #[error("the mesh has no attribute '{name}'")]
    MissingAttribute {
        /// The name asked for.
        name: String,
    },
    /// A formula does not parse or refers to something that does not exist.
    #[error("formula:{column}: {why}")]
    Formula {
        /// 1-based character column.
        column: usize,
        /// What was expected or is wrong.
        why: String,
    },
    /// The mesh's arrays are inconsistent (strides, indices, non-finite coordinates).
    #[error("invalid mesh: {0}")]
    InvalidMesh(String),
}

pub(crate) fn invalid(name: &'static str, why: impl Into<String>) -> AlgoError {
    AlgoError::InvalidParameter {
        name,
        why: why.into(),
    }
}
