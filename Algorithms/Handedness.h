// The handedness of two fields on a surface: a per-vertex value that a reflection negates.
//
//   χ = n · (∇f × ∇g)   per triangle (∇ the triangle's constant gradient, n its unit normal), averaged to the
//                        vertices with area weights
//
// χ is intrinsic (the area form applied to the two gradients: bending the surface without stretching leaves it
// unchanged) but a pseudo-scalar: under a reflection x ↦ Rx, n ↦ Rn and the gradients ↦ R∇, so
// χ ↦ det(R) χ = −χ. The robust signature, its context, HKS and WKS do not change under a reflection, so on a
// bilaterally symmetric shape a point and its mirror twin look alike to them; χ of two of the signature's own
// smooth fields tells them apart (Documentation/robustness.md, "Handedness").
#pragma once

#include "Types.h"

namespace lps
{

/// χ at every vertex.
/// Inputs:  positions, triangles  the mesh (consistently oriented: χ follows the triangles' orientation)
///          f, g                  one value per vertex each
/// Output:  n values; 0 at vertices with no non-degenerate triangle
/// Throws std::invalid_argument when f or g has not one value per vertex.
Eigen::VectorXd handedness(
  const Points& positions, const Triangles& triangles, const Eigen::VectorXd& f, const Eigen::VectorXd& g);

} // namespace lps
