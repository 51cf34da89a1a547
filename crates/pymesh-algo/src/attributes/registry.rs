//! The names of the predefined attributes, their domain and meaning, and the lookup
//! of a name (with a "did you mean" for typos).

use pymesh_core::Domain;

use crate::AlgoError;

/// One predefined attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttributeInfo {
    /// PyMesh's name.
    pub name: &'static str,
    /// Which elements its rows belong to (per-corner attributes are per face).
    pub domain: Domain,
    /// One line: shape and definition.
    pub meaning: &'static str,
}

const fn info(name: &'static str, domain: Domain, meaning: &'static str) -> AttributeInfo {
    AttributeInfo {
        name,
        domain,
        meaning,
    }
}

use Domain::{Face, Vertex, Voxel};

static ATTRIBUTES: &[AttributeInfo] = &[
    info("vertex_index", Vertex, "#V: 0..#V-1"),
    info(
        "vertex_normal",
        Vertex,
        "#V x dim: 3D area-weighted face normals, normalised; 2D outward boundary normals",
    ),
    info(
        "vertex_area",
        Vertex,
        "#V: sum of face_area / vertex_per_face over incident faces",
    ),
    info(
        "vertex_voronoi_area",
        Vertex,
        "#V: sum of the incident corners' mixed Voronoi areas (triangles)",
    ),
    info(
        "vertex_laplacian",
        Vertex,
        "#V x dim: cotangent Laplacian vector, sum of cot(opposite)/2 (vi - vj) (triangles)",
    ),
    info(
        "vertex_mean_curvature",
        Vertex,
        "#V: |laplacian| / (2 voronoi area), negative where laplacian . normal < 0 (triangles)",
    ),
    info(
        "vertex_gaussian_curvature",
        Vertex,
        "#V: angle defect (2 pi - sum of corner angles) / voronoi area (triangles)",
    ),
    info(
        "vertex_valance",
        Vertex,
        "#V: number of distinct edges at the vertex (face, tet or hex edges)",
    ),
    info(
        "vertex_dihedral_angle",
        Vertex,
        "#V: max edge_dihedral_angle over the edges at the vertex, radians (3D)",
    ),
    info(
        "vertex_volume",
        Vertex,
        "#V: sum of voxel_volume / vertex_per_voxel over incident voxels",
    ),
    info(
        "edge_squared_length",
        Face,
        "#F x vertex_per_face: squared length of edge (i, i+1) of each face",
    ),
    info(
        "edge_length",
        Face,
        "#F x vertex_per_face: length of edge (i, i+1) of each face",
    ),
    info(
        "edge_dihedral_angle",
        Face,
        "#F x vertex_per_face: angle between the normals of the faces at edge (i, i+1); \
         0 on boundary edges, max pairwise on non-manifold edges, radians (3D)",
    ),
    info("face_index", Face, "#F: 0..#F-1"),
    info(
        "face_area",
        Face,
        "#F: area; signed (counter-clockwise positive) in 2D; quads fanned from the centroid",
    ),
    info(
        "face_normal",
        Face,
        "#F x 3: unit normal; quads by the diagonals' cross product; 2D +-z",
    ),
    info("face_centroid", Face, "#F x dim: vertex average"),
    info(
        "face_circumcenter",
        Face,
        "#F x dim: centre of the circumcircle (triangles)",
    ),
    info(
        "face_circumradius",
        Face,
        "#F: abc / (4 area), infinite when degenerate (triangles)",
    ),
    info(
        "face_incircle_center",
        Face,
        "#F x dim: incentre, vertices weighted by opposite edge lengths (triangles)",
    ),
    info(
        "face_incircle_radius",
        Face,
        "#F: area / semi-perimeter (triangles)",
    ),
    info(
        "face_aspect_ratio",
        Face,
        "#F: triangles R / 2r = abc / (8(s-a)(s-b)(s-c)), 1 when equilateral; quads max/min edge",
    ),
    info("face_edge_ratio", Face, "#F: longest / shortest edge"),
    info(
        "face_radius_edge_ratio",
        Face,
        "#F: circumradius / shortest edge (triangles)",
    ),
    info(
        "face_voronoi_area",
        Face,
        "#F x 3: mixed Voronoi area of each corner (Meyer et al. 2003), summing to the face area",
    ),
    info(
        "face_frame",
        Face,
        "#F x 6 (3D): unit longest edge, normal x that; #F x 4 (2D): identity",
    ),
    info("face_min_angle", Face, "#F: smallest corner angle, radians"),
    info("face_max_angle", Face, "#F: largest corner angle, radians"),
    info(
        "face_radius_ratio",
        Face,
        "#F: 2 inradius / circumradius, 1 when equilateral, 0 when flat (triangles)",
    ),
    info(
        "face_amips",
        Face,
        "#F: conformal AMIPS tr(J^T J) / |det J| of the map from the equilateral triangle, \
         2 when equilateral (triangles)",
    ),
    info(
        "face_symmetric_dirichlet",
        Face,
        "#F: |J|^2 + |J^-1|^2 of the map from the equilateral triangle of the same area, \
         4 when equilateral (triangles)",
    ),
    info("voxel_index", Voxel, "#C: 0..#C-1"),
    info(
        "voxel_volume",
        Voxel,
        "#C: tets signed det / 6; hexes sum of 24 unsigned tets (centroid, face centre, edge)",
    ),
    info("voxel_centroid", Voxel, "#C x 3: vertex average"),
    info(
        "voxel_circumcenter",
        Voxel,
        "#C x 3: centre of the circumsphere (tets)",
    ),
    info(
        "voxel_circumradius",
        Voxel,
        "#C: radius of the circumsphere, infinite when flat (tets)",
    ),
    info(
        "voxel_incenter",
        Voxel,
        "#C x 3: vertices weighted by opposite face areas (tets)",
    ),
    info(
        "voxel_inradius",
        Voxel,
        "#C: 3 |volume| / total face area (tets)",
    ),
    info(
        "voxel_dihedral_angle",
        Voxel,
        "#C x 6: interior dihedral angles at edges (0,1) (1,2) (0,2) (0,3) (2,3) (1,3), radians (tets)",
    ),
    info(
        "voxel_edge_ratio",
        Voxel,
        "#C: shortest / longest edge (tets; hexes over their 12 edges)",
    ),
    info(
        "voxel_radius_edge_ratio",
        Voxel,
        "#C: circumradius / shortest edge (tets)",
    ),
    info(
        "voxel_face_index",
        Voxel,
        "#C x 4: index of the face opposite local vertex k, -1 when that face is not in faces (tets)",
    ),
    info(
        "voxel_min_dihedral_angle",
        Voxel,
        "#C: smallest voxel_dihedral_angle, radians (tets)",
    ),
    info(
        "voxel_max_dihedral_angle",
        Voxel,
        "#C: largest voxel_dihedral_angle, radians (tets)",
    ),
    info(
        "voxel_radius_ratio",
        Voxel,
        "#C: 3 inradius / circumradius, 1 for the regular tet, 0 when flat (tets)",
    ),
    info(
        "voxel_amips",
        Voxel,
        "#C: conformal AMIPS tr(J^T J) / |det J|^(2/3) of the map from the regular tet, \
         3 when regular (tets)",
    ),
    info(
        "voxel_symmetric_dirichlet",
        Voxel,
        "#C: |J|^2 + |J^-1|^2 of the map from the regular tet of the same volume, \
         6 when regular (tets)",
    ),
];

/// Every predefined attribute, in a fixed order (vertex, edge, face, voxel).
pub fn attribute_names() -> &'static [AttributeInfo] {
    ATTRIBUTES
}

/// Position of `name` in [`attribute_names`].
pub(crate) fn index_of(name: &str) -> Option<usize> {
    ATTRIBUTES.iter().position(|a| a.name == name)
}

/// Position of `name`, or an error naming the closest valid name.
pub(crate) fn lookup(name: &str) -> Result<usize, AlgoError> {
    index_of(name).ok_or_else(|| AlgoError::UnknownAttribute {
        name: name.to_string(),
        closest: closest(name).to_string(),
    })
}

/// The registered name with the smallest edit distance to `name` (first on ties).
pub(crate) fn closest(name: &str) -> &'static str {
    ATTRIBUTES
        .iter()
        .min_by_key(|a| levenshtein(name, a.name))
        .map_or("", |a| a.name)
}

/// Edit distance (insertions, deletions, substitutions) over chars.
fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let up = row[j + 1];
            row[j + 1] = (diag + usize::from(ca != cb)).min(up + 1).min(row[j] + 1);
            diag = up;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_prefixed() {
        for (i, a) in ATTRIBUTES.iter().enumerate() {
            assert_eq!(index_of(a.name), Some(i), "{} listed twice", a.name);
            let prefix = match a.domain {
                Vertex => "vertex_",
                Face if a.name.starts_with("edge_") => "edge_",
                Face => "face_",
                Voxel => "voxel_",
            };
            assert!(a.name.starts_with(prefix), "{}", a.name);
        }
    }

    #[test]
    fn suggestion() {
        assert_eq!(levenshtein("kitten", "sitting"), 3);
        assert_eq!(closest("face_aera"), "face_area");
        assert_eq!(closest("vertex_valence"), "vertex_valance");
    }
}
