// The spectral baselines of 3DLPS: the heat kernel signature (Sun, Ovsjanikov, Guibas 2009) and the wave kernel
// signature (Aubry, Schlickewei, Cremers 2011), from the eigenpairs of LaplaceBeltrami.h.
//
//   HKS(x, t) = Σ_k e^{−tλ_k} φ_k(x)² / Σ_k e^{−tλ_k},  T log-spaced times over [4 ln10 / λ_max, 4 ln10 / λ_1]
//   WKS(x, e) = Σ_k φ_k(x)² g_k(e) / Σ_k g_k(e),  g_k(e) = exp(−(e − log λ_k)² / 2s²),
//               E energies evenly spaced over [log λ_1 + 2s, log λ_max − 2s], s = 7 (log λ_max − log λ_1) / 100
//
// λ_1 is the smallest eigenvalue above 1e-8 λ_max (the zero eigenvalue of each component is below it), λ_max the
// largest computed. HKS sums over every computed pair (the constant one too); WKS drops the pairs ≤ 1e-8 λ_max.
#pragma once

#include "LaplaceBeltrami.h"

namespace lps
{

/// HKS, n×T row-major (signature[i*T + j] at time j). Throws std::invalid_argument for T < 1 or a spectrum with no
/// eigenvalue above 1e-8 λ_max.
std::vector<double> heatKernelSignature(const Eigenpairs& pairs, int times, std::vector<double>* timeValues = nullptr);

/// WKS, n×E row-major. Throws std::invalid_argument for E < 1 or fewer than two usable eigenvalues.
std::vector<double> waveKernelSignature(
  const Eigenpairs& pairs, int energies, std::vector<double>* energyValues = nullptr);

} // namespace lps
