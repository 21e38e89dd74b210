#pragma once
/// @file
/// Continuous atmospheric turbulence: the Dryden and von Karman models of MIL-F-8785C (5 Nov 1980,
/// sec. 3.7) and MIL-HDBK-1797 (19 Dec 1997, and 1797B), as shaping filters driven by white noise.
///
/// An umbrella over the turbulence headers; include the one you need. Contents:
/// - scale lengths and intensities against height: the low-altitude model (W20, h < 1000 ft),
///   the medium/high-altitude model (probability of exceedance, MIL-F-8785C Fig. 7, h > 2000 ft),
///   a linear blend between (an implementation choice), or sigma and L given directly;
/// - the one-sided spectra Phi_u, Phi_v, Phi_w, Phi_p, Phi_q, Phi_r of both forms, written as each
///   document writes them (8785C with L_v, L_w; 1797 with 2 L_v, 2 L_w);
/// - the MIL shaping filters H(s) (as the documents and MathWorks write them, normalised for noise
///   of intensity pi) and the von Karman rational approximations;
/// - `TurbulenceModel`: the filters as a state-space system driven by UNIT-intensity white noise,
///   for the flight model to integrate (allocation-free state derivative and gust output);
/// - `TurbulenceNoise`: the seeded noise source (one stream per run) and `calc_run_seed`.
///
/// Equations, normalisation, sources and the [R] items that were checked: docs/models.md,
/// "Turbulence (Dryden and von Karman)".
///
/// Units: SI inside (m, m/s, rad/m, rad/s). The standards' altitude formulas are in ft; they are
/// evaluated in ft and converted here. Omega is the spatial frequency (rad/m), omega = Omega V the
/// temporal one (rad/s).


#include "uavdyn/env/gust.hpp"
#include "uavdyn/env/turbulence_coefficients.hpp"
#include "uavdyn/env/turbulence_model.hpp"
#include "uavdyn/env/turbulence_noise.hpp"
#include "uavdyn/env/turbulence_scales.hpp"
#include "uavdyn/env/turbulence_spectra.hpp"
