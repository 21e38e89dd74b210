#pragma once
/// @file
/// The one-sided Dryden and von Karman spectra of MIL-F-8785C and MIL-HDBK-1797, as each document
/// writes them, and the MIL shaping filters H(s) (normalised for noise of intensity pi) with the von
/// Karman rational approximations. Omega is the spatial frequency (rad/m), omega = Omega V.

#include <complex>

#include "uavdyn/env/turbulence_scales.hpp"

namespace uavdyn {

// ---- spectra and MIL transfer functions (turbulence_dryden.cpp, turbulence_von_karman.cpp) ------

/// One-sided Dryden spectrum Phi(Omega) of a component, as the chosen document writes it
/// (integral over Omega from 0 to infinity = variance). u, v, w in (m/s)^2 per (rad/m); p, q, r in
/// (rad/s)^2 per (rad/m). MIL-F-8785C (lengths of its convention):
///   Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (L_u Omega)^2)
///   Phi_v = sigma_v^2 (L_v / pi) (1 + 3 (L_v Omega)^2) / (1 + (L_v Omega)^2)^2   (w alike)
///   Phi_p = (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2)
///   Phi_q = Omega^2 / (1 + (4 b Omega / pi)^2) Phi_w,   Phi_r = Omega^2 / (1 + (3 b Omega / pi)^2) Phi_v
/// MIL-HDBK-1797: the same with L_v -> 2 L_v, L_w -> 2 L_w written out:
///   Phi_v = sigma_v^2 (2 L_v / pi) (1 + 12 (L_v Omega)^2) / (1 + 4 (L_v Omega)^2)^2   (w alike)
///   Phi_p = (sigma_w^2 / (2 L_w)) 0.8 (2 pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2).
/// @param Omega spatial frequency (rad/m), >= 0
/// @param wingspan b (m), for p, q, r
double calc_dryden_spectrum(TurbulenceAxis axis, double Omega, const TurbulenceScales& scales, double wingspan,
                            ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

/// One-sided von Karman spectrum Phi(Omega), as the chosen document writes it. MIL-F-8785C:
///   Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (1.339 L_u Omega)^2)^(5/6)
///   Phi_v = sigma_v^2 (L_v / pi) (1 + 8/3 (1.339 L_v Omega)^2) / (1 + (1.339 L_v Omega)^2)^(11/6)
///   Phi_p, Phi_q, Phi_r: the Dryden forms with the von Karman Phi_w, Phi_v.
/// MIL-HDBK-1797: Phi_v = sigma_v^2 (2 L_v / pi) (1 + 8/3 (2.678 L_v Omega)^2)
///   / (1 + (2.678 L_v Omega)^2)^(11/6) (w alike), Phi_p as in calc_dryden_spectrum.
/// 1.339 = sqrt(pi) Gamma(1/3) / (pi Gamma(5/6)) rounded (1.33899) makes the integral sigma^2.
double calc_von_karman_spectrum(TurbulenceAxis axis, double Omega, const TurbulenceScales& scales, double wingspan,
                                ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

/// RMS angular rate sigma_p (rad/s) of the MIL-F-8785C p spectrum (the integral of Phi_p):
///   sigma_p^2 = (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) pi^2 / (8 b)   (8785C L_w).
double calc_sigma_p(double sigma_w, double L_w, double wingspan);

/// The MIL Dryden shaping filter H(s) of a component as MIL-F-8785C / MIL-HDBK-1797 and the
/// MathWorks "Dryden Wind Turbulence Model (Continuous)" write it, with the mean airspeed V:
///   H_u = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u / V) s)
///   H_v = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) (L_v / V) s) / (1 + (L_v / V) s)^2   (8785C; w alike)
///   H_v = sigma_v sqrt(2 L_v / (pi V)) (1 + 2 sqrt(3) (L_v / V) s) / (1 + 2 (L_v / V) s)^2   (1797)
///   H_p = sigma_w sqrt(0.8 / V) (pi / (4 b))^(1/6) / (L_w^(1/3) (1 + (4 b / (pi V)) s))  (1797: (2 L_w)^(1/3))
///   H_q = -(s / V) / (1 + (4 b / (pi V)) s) H_w,   H_r = +(s / V) / (1 + (3 b / (pi V)) s) H_v.
/// NORMALISATION: |H(j omega)|^2 = Phi(omega / V) / V, so these filters give the variance sigma^2
/// when driven by white noise of ONE-SIDED PSD 1 (E[n(t) n(t + tau)] = pi delta(tau)). The
/// TurbulenceModel filters are sqrt(pi) H, for unit-intensity noise. Signs of q and r: see
/// TurbulenceModel::calc_gust.
/// @param s Laplace variable (rad/s)
/// @param V mean airspeed (m/s), > 0
std::complex<double> calc_dryden_transfer_function(
    TurbulenceAxis axis, std::complex<double> s, double V, const TurbulenceScales& scales, double wingspan,
    ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

/// The rational approximations of the von Karman filters of the MathWorks "Von Karman Wind
/// Turbulence Model (Continuous)" (1797 convention as written there; 8785C: 2 L_v -> L_v):
///   H_u = sigma_u sqrt(2 L_u / (pi V)) (1 + 0.25 (L_u / V) s)
///         / (1 + 1.357 (L_u / V) s + 0.1987 (L_u / V)^2 s^2)
///   H_v = sigma_v sqrt(2 L_v / (pi V)) (1 + 2.7478 (2 L_v / V) s + 0.3398 (2 L_v / V)^2 s^2)
///         / (1 + 2.9958 (2 L_v / V) s + 1.9754 (2 L_v / V)^2 s^2 + 0.1539 (2 L_v / V)^3 s^3)
///   H_w alike, H_p as in the Dryden form, H_q and H_r from these H_w, H_v.
/// Same normalisation as calc_dryden_transfer_function. |H|^2 V / Phi_vK is within -3.3 %/+2.8 %
/// (u) and -4.5 %/+1.5 % (v, w) of 1 for L Omega <= 10 (8785C L); the fall-off is Omega^-2 instead
/// of Omega^-5/3 above, so the filter variance is 0.969 sigma_u^2 and 0.962 sigma_v^2.
std::complex<double> calc_von_karman_transfer_function(
    TurbulenceAxis axis, std::complex<double> s, double V, const TurbulenceScales& scales, double wingspan,
    ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

}  // namespace uavdyn
