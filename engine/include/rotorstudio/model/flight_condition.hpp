#pragma once
// FlightCondition: the operating point and the vehicle data that propulsive trim needs
// (rotor file `flight`). Angles in radians, lengths by R.

namespace rotorstudio::model {

// Propulsive: vehicle equilibrium (controls, shaft tilt and roll, tail rotor). WindTunnel:
// thrust and zero first-harmonic flapping at the given shaft tilt. None: the controls as given
// (FixedControls), as rotor test data are; nothing is trimmed.
enum class TrimKind { Propulsive, WindTunnel, None };

// The blade pitch with TrimKind::None, rad: theta = theta0 + theta_tw(x) + theta1c cos psi +
// theta1s sin psi, theta0 at the root (as the trim reports it).
struct FixedControls {
  double theta0 = 0.0;
  double theta1c = 0.0;
  double theta1s = 0.0;
};

struct Fuselage {
  double flat_plate_area_ratio = 0.01;  // f / (pi R^2)
  double cg_below_hub = 0.2;            // hub height above the centre of gravity
  double cg_aft_of_hub = 0.0;           // centre of gravity aft of the shaft
};

struct FlightCondition {
  double advance_ratio = 0.3;   // mu = V / (Omega R)
  double ct_over_sigma = 0.07;  // thrust (propulsive: weight) coefficient over solidity
  TrimKind trim = TrimKind::Propulsive;
  double shaft_tilt = 0.0;  // forward shaft tilt alpha_s (wind-tunnel and no trim)
  FixedControls controls;   // TrimKind::None only
  Fuselage fuselage;
  double tail_rotor_arm = 1.2;  // tail-rotor shaft aft of the main-rotor shaft
};

}  // namespace rotorstudio::model
