#pragma once
// What every contact law reads and returns: the parameters of a contact (one set per kind of
// contact: disc-disc, crack faces, tool) and the inputs and results of its parts.
namespace chipdem {

struct ContactParams {
  double normal_stiffness = 0;      // K, N/m
  double tangential_stiffness = 0;  // K_t, N/m
  double damping_ratio = 0;         // alpha
  double friction_coefficient = 0;  // mu
  // Below this overlap the normal spring is soft_normal_stiffness, beyond it normal_stiffness
  // (crack faces: as stiff as the broken bond up to the overlap where it fails in compression,
  // so breaking a compressed bond hands its force and energy on unchanged). 0: linear.
  double knee_overlap = 0;          // m
  double soft_normal_stiffness = 0;  // N/m
};

// The normal part's view of one contact.
struct NormalContact {
  double overlap;       // delta > 0 when interpenetrating, m
  double overlap_rate;  // d(delta)/dt, > 0 while approaching, m/s
  double dashpot;       // the pair's damping coefficient, as the law's dashpot() gives it
  double curvature;     // 1/R* = 1/r_i + 1/r_j (a flat tool face: 1/r), 1/m
};
struct NormalResult {
  double force;          // N, >= 0, repulsive along the normal
  double damping_power;  // W, >= 0
};

struct TangentialInput {
  double slip_rate;     // tangential relative velocity of the contact points, m/s
  double normal_force;  // N
  double dt;            // s
};
struct TangentialResult {
  double force;          // along +t (opposes the spring's extension)
  double spring;         // new history value, m
  double energy;         // J, stored in the spring
  double friction_work;  // J dissipated by sliding in this step, >= 0
};

}  // namespace chipdem
