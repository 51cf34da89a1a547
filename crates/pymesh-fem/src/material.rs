//! PyMesh's isotropic material (`Material.create_isotropic(dim, density, young, poisson)`):
//! Lamé parameters, plane stress in 2D, and the elasticity tensor in Voigt form.

use crate::FemError;

/// An isotropic linear-elastic material with a density. PyMesh's default material is
/// density 1, Young's modulus 1, Poisson's ratio 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Mass density ρ (scales mass, lumped mass, laplacian and stiffness as in PyMesh).
    pub density: f64,
    /// Young's modulus E.
    pub young: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
}

impl Default for Material {
    fn default() -> Self {
        Self {
            density: 1.0,
            young: 1.0,
            poisson: 0.0,
        }
    }
}

impl Material {
    /// Checks the values: finite, E > 0, −1 < ν < ½ (3D) or −1 < ν < 1 (2D plane stress).
    ///
    /// # Errors
    /// [`FemError::InvalidParameter`] naming the bad value.
    pub fn validate(&self, dim: usize) -> Result<(), FemError> {
        let bad = |w: &str| Err(FemError::InvalidParameter(w.to_string()));
        if !self.density.is_finite() {
            return bad("the density must be finite");
        }
        if !(self.young.is_finite() && self.young > 0.0) {
            return bad("Young's modulus must be positive");
        }
        let hi = if dim == 2 { 1.0 } else { 0.5 };
        if !(self.poisson > -1.0 && self.poisson < hi) {
            return Err(FemError::InvalidParameter(format!(
                "Poisson's ratio must lie in (-1, {hi}) for a {dim}D material"
            )));
        }
        Ok(())
    }

    /// Lamé's (λ, μ): 3D λ = Eν/((1+ν)(1−2ν)); 2D plane stress λ = Eν/((1+ν)(1−ν));
    /// μ = E/(2(1+ν)) in both.
    pub fn lame(&self, dim: usize) -> (f64, f64) {
        let (e, nu) = (self.young, self.poisson);
        let mu = e / (2.0 * (1.0 + nu));
        let lambda = if dim == 2 {
            e * nu / ((1.0 + nu) * (1.0 - nu))
        } else {
            e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))
        };
        (lambda, mu)
    }

    /// The s×s matrix (s = 3 in 2D, 6 in 3D; row-major) mapping the tensor Voigt strain
    /// (ε_xx, ε_yy, [ε_zz, ε_yz, ε_xz,] ε_xy) to the stress in the same order: each shear
    /// entry C_ijij of the tensor appears twice (C_ijij + C_ijji), so the shear diagonal is
    /// 2μ and PyMesh's default material gives the identity.
    pub fn tensor_voigt(&self, dim: usize) -> Vec<f64> {
        let (l, mu) = self.lame(dim);
        let (s, normal) = if dim == 2 { (3, 2) } else { (6, 3) };
        let mut c = vec![0.0; s * s];
        for i in 0..normal {
            for j in 0..normal {
                c[i * s + j] = l;
            }
            c[i * s + i] = l + 2.0 * mu;
        }
        for i in normal..s {
            c[i * s + i] = 2.0 * mu;
        }
        c
    }
}

/// s = d(d+1)/2: the length of a Voigt vector in `dim` dimensions.
pub fn voigt_size(dim: usize) -> usize {
    dim * (dim + 1) / 2
}

/// The (row, column) tensor indices of each Voigt slot, PyMesh's order: 2D (xx, yy, xy),
/// 3D (xx, yy, zz, yz, xz, xy).
pub fn voigt_pairs(dim: usize) -> &'static [(usize, usize)] {
    if dim == 2 {
        &[(0, 0), (1, 1), (0, 1)]
    } else {
        &[(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_material_tensor_is_identity() {
        let m = Material::default();
        for dim in [2, 3] {
            let c = m.tensor_voigt(dim);
            let s = voigt_size(dim);
            for i in 0..s {
                for j in 0..s {
                    assert_eq!(c[i * s + j], f64::from(u8::from(i == j)));
                }
            }
        }
    }

    /// PyMesh's test_material: E = 1000, ν = 0.3, e_xx = 1 gives
    /// σ_xx = E(1−ν)/((1+ν)(1−2ν)), σ_yy = σ_zz = Eν/((1+ν)(1−2ν)), no shear.
    #[test]
    fn isotropic_uniaxial_strain() {
        let m = Material {
            density: 1.0,
            young: 1000.0,
            poisson: 0.3,
        };
        let c = m.tensor_voigt(3);
        let d = 1.3 * 0.4;
        assert!((c[0] - 1000.0 * 0.7 / d).abs() < 1e-9);
        assert!((c[6] - 300.0 / d).abs() < 1e-9);
        assert!((c[12] - 300.0 / d).abs() < 1e-9);
        assert!(c[18..].iter().step_by(6).all(|&v| v == 0.0));
        // Plane stress: σ_xx = E/(1−ν²) ε_xx, σ_yy = Eν/(1−ν²) ε_xx.
        let c2 = m.tensor_voigt(2);
        assert!((c2[0] - 1000.0 / 0.91).abs() < 1e-9);
        assert!((c2[3] - 300.0 / 0.91).abs() < 1e-9);
        assert!((c2[8] - 1000.0 / 1.3).abs() < 1e-9);
    }
}
