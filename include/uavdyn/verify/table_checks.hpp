#pragma once
/// @file
/// The table checks of `uavdyn verify` besides the NESC cases (uavdyn/verify/nesc.hpp), each
/// against a published reference shipped as a digest in VerifyData::reference_dir, each value to
/// a stated tolerance (the reasons are in the doc comment of each function). A digest that cannot
/// be read (missing, corrupt) is reported in CheckResult::error ("file:line: ..."), not thrown.

#include "uavdyn/verify/check_result.hpp"
#include "uavdyn/verify/verify_data.hpp"

namespace uavdyn {

/// The U.S. Standard Atmosphere 1976 (Us1976Atmosphere) against "A Table of the Standard
/// Atmosphere to 86 km in SI units" (R. L. Carmichael, Public Domain Aeronautical Software),
/// reference/us_standard_atmosphere_1976.csv: -2..84 km every 2 km, every column (T, p, rho, a,
/// mu, nu and the ratios sigma, delta, theta), evaluated at the table's own geopotential altitude
/// (PDAS uses an Earth radius of 6369 km, not the standard's 6356.766 km; the 86 km row lies past
/// the model's end there and is left out). Tolerance: one unit of the last digit printed (the
/// table truncates to 3-5 significant figures, computed in single precision); the distance is
/// reported in those units.
CheckResult check_us1976_atmosphere(const VerifyData& data);

/// WGS-84 geodetic <-> ECEF (calc_p_EoP_E, calc_geodetic) against GeographicLib's CartConvert
/// (C. F. F. Karney), reference/geodesy_wgs84_geographiclib.csv (scripts/make_geodesy_table.py:
/// the poles, the equator, the antimeridian, heights -10 km to 1000 km, random points).
/// Tolerances: 1e-8 m for the ECEF position and the height, 1e-12 deg for latitude and longitude
/// (the accuracy geodetic.hpp promises; the table prints 1e-9 m, both libraries round at ~1e-9 m).
/// The longitude is not compared at the poles, where it is undefined.
CheckResult check_wgs84_geodesy(const VerifyData& data);

/// The Beard & McLain book simulator's published full-model values (mavsim_public commit a514cf1,
/// chap4_check.py; "Small Unmanned Aircraft", R. W. Beard and T. W. McLain, 2012), reproduced by
/// the bundled airframe "aerosonde" in mavsim's flat Earth, constant gravity 9.81 m/s^2 and air
/// 1.2682 kg/m^3, without actuator dynamics: reference/beard_mclain_mavsim_chap4.csv.
/// Case 1 (level, 25 m/s, no wind): propeller thrust and torque, the six forces and moments
/// (gravity added, as mavsim's include it) and the 13 state derivatives, to 1e-10 (N, N m, m/s,
/// m/s^2, rad/s^2, 1/s): the values are printed to 16-17 digits, and 1e-10 is ~7000 ulps of the
/// 108 N gravity term (another compiler's evaluation order and contraction), far below the
/// smallest modelling difference they resolve (the stall blend's 6e-9 N).
/// The wind case (general attitude, rates, a body-axis gust): Va and alpha to 1e-10, the
/// propeller to 1e-10, and fx, fz, My and the derivatives that do not depend on beta to 1e-6:
/// its printed quaternion is 3.85e-10 off unit, which mavsim and uavdyn treat differently (up to
/// 1.6e-7 N, 4e-8 m/s, 7e-10 1/s; tests/reference/test_beard_mclain.cpp corrects for it exactly
/// and compares to 1e-12). The published beta is not asin(v_r / Va) of its own state (the
/// reference's caveat), so fy, Mx, Mz, v_dot, p_dot and r_dot are left out here (the test
/// compares them moved to uavdyn's beta).
CheckResult check_beard_mclain_chap4(const VerifyData& data);

}  // namespace uavdyn
